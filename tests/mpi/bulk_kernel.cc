// The cell and face kernels (issue 18, items 1 and 2) against the
// reference path they replace (an hp::FEValues per cell and the face
// values per face, gather and scatter through the DoF handler and the
// constraints), where users meet them: a curved 2-D bend (120 degrees, Q2,
// a DE box over half of the arc: FE, DE and transition faces; the middle
// ply refined once: hanging nodes) and a 3-D [0/90] Q1 plate with a DE box
// in its centre and its lower ply refined, both with Hoffman plies and the
// bilinear interlaminar law. A bending displacement field grows in ten
// committed steps until points are elastic, softening and cracked; then
// the internal force, the tangent action, the elastic operator and the
// assembled tangent of both paths are compared (bulk plies and DE faces).
// Check: every ply state occurs; the relative difference of each result
// (max norm of the difference over max norm of the result) is at most
// 1e-12 (the kernels read the same data, so it is 0 here).
#include <deal.II/base/function.h>
#include <deal.II/numerics/vector_tools.h>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// A bending field u = a (x y, -x^2 / 2 + y z, -y^2 / 2) (mm); in 2-D the
  /// first two components with z = 0.
  template <int dim>
  class Bending : public dealii::Function<dim>
  {
  public:
    explicit Bending(const double a)
        : dealii::Function<dim>(dim)
        , a(a)
    {}

    double
    value(const dealii::Point<dim> &p, const unsigned int c) const override
    {
      const double z = (dim == 3 ? p[2] : 0.);
      if (c == 0)
        return a * p[0] * p[1];
      if (c == 1)
        return a * (-0.5 * p[0] * p[0] + p[1] * z);
      return -0.5 * a * p[1] * p[1];
    }

  private:
    const double a;
  };

  std::string
  bend() // curved, Q2, DE box over half the arc, middle ply refined
  {
    std::string text = bend_text("[0/90/0]", "1", 12, "  set Type = static\n");
    const std::string region = "  set Region = all\n";
    text.replace(text.find(region),
                 region.size(),
                 "  set Region = box\n  set Box min = 0, -30\n"
                 "  set Box max = 30, 30\n");
    const std::string degree = "  set Degree = 2\n";
    text.replace(text.find(degree),
                 degree.size(),
                 degree + "  set Refined plies = 1\n");
    return text;
  }

  std::string
  plate() // [0/90] Q1, DE box in the centre, lower ply refined
  {
    return "set Dimension = 3\n"
           "subsection Geometry\n  set Stacking sequence = 0/90\n"
           "  set Ply thicknesses = 0.5\n  set Cells per ply = 1\n"
           "  set Width = 4\n  set Cells along width = 4\n"
           "  subsection Laminate\n    set Length = 4\n"
           "    set Cells along length = 4\n  end\nend\n"
           "subsection Materials\n  subsection T300-1034C\n"
           "    set Model = Hoffman\n    set Softening model = seed\n"
           "  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\n"
           "  set Refined plies = 0\nend\n"
           "subsection Discrete elements\n  set Region = box\n"
           "  set Box min = 1, 1, 0\n  set Box max = 3, 3, 1\n"
           "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
           "subsection Boundary conditions\n  set Clamped = 0\nend\n"
           "subsection Solver\n  set Type = static\nend\n";
  }

  double
  relative_difference(const solver::VectorType &a, const solver::VectorType &b)
  {
    solver::VectorType d(a);
    d -= b;
    return d.linfty_norm() / std::max(a.linfty_norm(), 1e-300);
  }

  template <int dim>
  void
  compare(const std::string &name, const std::string &text, const double a_max)
  {
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    unsigned int n_fe = 0, n_de = 0;
    for (const auto &cell : model.space->dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        ++(model.space->discrete(cell) ? n_de : n_fe);
    const unsigned int hanging =
      dealii::Utilities::MPI::sum(model.hanging_constraints.n_constraints(),
                                  MPI_COMM_WORLD);
    check(name + ": FE cells, DE cells and hanging nodes occur",
          dealii::Utilities::MPI::sum(n_fe, MPI_COMM_WORLD) > 0 &&
            dealii::Utilities::MPI::sum(n_de, MPI_COMM_WORLD) > 0 &&
            hanging > 0);
    solver::VectorType u, f, f_reference, du;
    for (auto *v : {&u, &f, &f_reference, &du})
      model.initialize_vector(*v);
    // Load the plies step by step into every state.
    for (unsigned int step = 1; step <= 10; ++step)
      {
        // interpolate() writes the owned values only: no ghosts then.
        u.zero_out_ghost_values();
        dealii::VectorTools::interpolate(model.space->dof_handler,
                                         Bending<dim>(a_max * step / 10.),
                                         u);
        u.update_ghost_values();
        model.internal_force(u, f);
        model.commit_material_state();
      }
    unsigned int elastic = 0, softening = 0, cracked = 0;
    for (const auto &cell : model.triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int q = 0; q < model.space->quadrature[0].size(); ++q)
          {
            const auto &state = model.material_state(cell, q);
            if (state.cracked)
              ++cracked;
            else if (state.failure_mode != 0)
              ++softening;
            else
              ++elastic;
          }
    elastic   = dealii::Utilities::MPI::sum(elastic, MPI_COMM_WORLD);
    softening = dealii::Utilities::MPI::sum(softening, MPI_COMM_WORLD);
    cracked   = dealii::Utilities::MPI::sum(cracked, MPI_COMM_WORLD);
    check(name + ": elastic, softening and cracked points occur",
          elastic > 0 && softening > 0 && cracked > 0);

    dealii::VectorTools::interpolate(model.space->dof_handler,
                                     Bending<dim>(0.1 * a_max),
                                     du);
    du.update_ghost_values();
    const auto evaluate = [&](const bool          reference,
                              solver::VectorType &residual,
                              solver::VectorType &action,
                              solver::VectorType &elastic_operator,
                              dealii::TrilinosWrappers::SparseMatrix &K) {
      model.use_reference_kernels(reference);
      model.internal_force(u, residual);
      model.tangent_action(u, du, action);
      model.elastic_operator(du, elastic_operator, false);
      dealii::AffineConstraints<double> constraints;
      model.make_constraints(0., constraints, true);
      model.assemble_stiffness(u, constraints, K);
      model.reset_material_state();
    };
    solver::VectorType                     action, action_reference;
    solver::VectorType                     elastic_f, elastic_reference;
    dealii::TrilinosWrappers::SparseMatrix K, K_reference;
    for (auto *v : {&action, &action_reference, &elastic_f, &elastic_reference})
      model.initialize_vector(*v);
    evaluate(false, f, action, elastic_f, K);
    evaluate(
      true, f_reference, action_reference, elastic_reference, K_reference);
    model.use_reference_kernels(false);
    const double K_norm = K_reference.frobenius_norm();
    K.add(-1., K_reference);

    const auto report = [&](const std::string &what, const double d) {
      std::ostringstream s;
      s << name << ": " << what << " of the kernel vs the reference, relative "
        << "difference " << std::setprecision(3) << d << " <= 1e-12";
      check(s.str(), d <= 1e-12);
    };
    report("internal force", relative_difference(f_reference, f));
    report("tangent action", relative_difference(action_reference, action));
    report("elastic operator",
           relative_difference(elastic_reference, elastic_f));
    report("tangent matrix (Frobenius)", K.frobenius_norm() / K_norm);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Curvature 0.01 / mm: strains up to about 0.1 in the bend, 0.04 in the
  // plate (elastic, softening and cracked points in both).
  compare<2>("2-D bend", bend(), 1e-2);
  compare<3>("3-D plate", plate(), 1e-2);
  return failures();
}
