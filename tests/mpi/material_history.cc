// Quadrature-point history survives refinement and repartitioning on 2
// ranks (issue 3, item 5).
//
// Part 1, closed form: a bar of two 90-degree plies in uniaxial tension
// along x (2-D plane stress and 3-D), ply 0 "Weak" (Hoffman, perfect
// plasticity, Yt = 40 MPa, and Xc = Xt + Yt so that its plastic flow has no
// fibre component: in 3-D the fibres lie in the ply interface, where the
// plies must stretch alike), ply 1 "Strong" (Hoffman, Yt = 66.5 MPa); both
// with nu12 = 0, so that the plies' different stresses contract them alike
// along the fibres and the stress stays uniaxial in 3-D as well. The
// bar is stretched to 0.999 of the strong ply's yield strain e1 = 66.5/E2:
// the weak ply flows at 40 MPa, the strong one reaches a failure index of
// 0.9965 and its cells are split (Solver/Refinement, threshold 0.99), which
// moves cells between the ranks; the yielded weak cells are not split. The
// bar is then unloaded to 0.5 e1: elastic unloading gives the weak ply
//   sigma = E2 (0.5 e1 - eps_p) = 40 - 0.499 * 66.5 = 6.8165 MPa,
// a lost history would give 33.25 MPa. Checked in every cell to 1e-6 and
// in the reaction to 1e-6.
//
// Part 2, mapping: a 3-D cantilever bent beyond yield has a non-uniform
// plastic field; after refining a third of the cells, every quadrature
// point of the new mesh (all ranks) holds exactly the state of the nearest
// quadrature point of the old mesh (kappa and plastic strain compared to
// 1e-14).
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <iomanip>
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;
using namespace dealii;

namespace
{
  const double E2 = 11400., Yt_weak = 40., Yt_strong = 66.5;

  std::string
  bar_text(const unsigned int dim)
  {
    const double       e1 = Yt_strong / E2, L = 10.;
    std::ostringstream s;
    s << std::setprecision(17) << "set Dimension = " << dim << "\n"
      << "subsection Geometry\n  set Stacking sequence = 90/90\n"
      << "  set Ply thicknesses = 0.5\n  set Ply materials = Weak, Strong\n"
      << "  set Cells per ply = 2\n  set Width = 1\n"
      << "  set Cells along width = 2\n"
      << "  subsection Laminate\n    set Length = " << L
      << "\n    set Cells along length = 8\n  end\nend\n"
      << "subsection Materials\n  set Names = Weak, Strong\n"
      << "  subsection Weak\n    set Model = Hoffman\n    set Softening model = seed\n    set nu12 = 0\n"
      << "    set Softening = false\n"
      << "    subsection Strengths\n      set Yt = " << Yt_weak
      << "\n      set Zt = " << Yt_weak
      << "\n      set Xc = " << 1730. + Yt_weak << "\n    end\n  end\n"
      << "  subsection Strong\n    set Model = Hoffman\n    set Softening model = seed\n    set nu12 = 0\n"
      << "    set Softening = false\n  end\nend\n"
      << "subsection Finite elements\n  set Degree = 1\nend\n"
      << "subsection Boundary conditions\n"
      << "  set Symmetry = 0:x, " << (dim == 2 ? "2:y" : "2:y, 4:z") << "\n"
      << "  set Prescribed displacement = 1:x:" << e1 * L
      << ":if(t<1, 0.999*t, 0.999-0.499*(t-1))\nend\n"
      << "subsection Solver\n  set Type = static\n  set End time = 2\n"
      << "  subsection Static\n    set Load steps = 2\n"
      << "    set Newton tolerance = 1e-11\n"
      << "    set Max Newton iterations = 20\n  end\n"
      << "  subsection Refinement\n    set Failure index threshold = 0.99\n"
      << "    set Interval = 1\n    set Levels = 1\n  end\nend\n";
    return s.str();
  }

  template <int dim>
  void
  bar_unloading()
  {
    solver::SolidModel<dim> model(model_from_text<dim>(bar_text(dim)),
                                  MPI_COMM_WORLD);
    model.setup();
    const auto    cells_before = model.triangulation.n_global_active_cells();
    Recorder<dim> recorder(true);
    const auto    summary = solver::run_static(model, recorder);
    if (root())
      std::cout << dim << "-D bar: " << cells_before << " cells, "
                << model.triangulation.n_global_active_cells()
                << " after refinement" << std::endl;
    check("  one refinement batch, only the strong ply split",
          summary.refinements == 1 &&
            model.triangulation.n_global_active_cells() ==
              cells_before / 2 * (1 + (1 << dim)));

    // Every cell of each ply carries the closed-form stress.
    const double sigma_weak =
      Yt_weak - 0.499 * Yt_strong; // E2 (0.5 e1 - (0.999 e1 - Yt_weak/E2))
    const double       sigma_strong = 0.5 * Yt_strong;
    solver::VectorType u;
    model.initialize_vector(u); // the fields use the committed states only
    const auto fields = model.cell_fields(u);
    double     error  = 0.;
    for (const auto &cell : model.triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double expected =
            cell->material_id() == 0 ? sigma_weak : sigma_strong;
          error =
            std::max(error,
                     std::abs(fields.stress[cell->active_cell_index()][0] -
                              expected) /
                       expected);
        }
    error = Utilities::MPI::max(error, MPI_COMM_WORLD);
    // The error itself is round-off (1e-15 to 1e-13, it depends on the
    // linear solver's last digits): only its bound is printed.
    check("  largest relative error of sigma_xx over the cells "
          "(weak ply 6.8165 MPa, strong 33.25 MPa) below 1e-6",
          error < 1e-6);
    const double force = (sigma_weak + sigma_strong) * 0.5 * 1.;
    check_relative("  reaction on x = 0 (N)",
                   -recorder.reports.back().reactions.at(0)[0],
                   force,
                   1e-6);
  }

  /// Position, kappa and plastic strain of every owned point, all ranks.
  template <int dim>
  std::vector<std::array<double, dim + 7>>
  gather_points(const solver::SolidModel<dim> &model)
  {
    FEValues<dim>                            values(model.space->mapping[0],
                         model.space->fe[0],
                         model.space->quadrature[0],
                         update_quadrature_points);
    std::vector<std::array<double, dim + 7>> mine;
    for (const auto &cell : model.space->dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
            {
              std::array<double, dim + 7> p;
              for (unsigned int d = 0; d < dim; ++d)
                p[d] = values.quadrature_point(q)[d];
              const auto &state = model.material_state(cell, q);
              p[dim]            = state.kappa;
              for (unsigned int k = 0; k < 6; ++k)
                p[dim + 1 + k] = state.plastic_strain[k];
              mine.push_back(p);
            }
        }
    std::vector<std::array<double, dim + 7>> all;
    for (const auto &part : Utilities::MPI::all_gather(MPI_COMM_WORLD, mine))
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }

  void
  mapping_after_refinement()
  {
    const std::string text =
      "set Dimension = 3\n"
      "subsection Geometry\n  set Stacking sequence = 0/90\n"
      "  set Ply thicknesses = 0.5\n  set Cells per ply = 2\n"
      "  set Width = 2\n  set Cells along width = 2\n"
      "  subsection Laminate\n    set Length = 10\n"
      "    set Cells along length = 10\n  end\nend\n"
      "subsection Materials\n  subsection T300-1034C\n"
      "    set Model = Hoffman\n    set Softening = false\n  end\nend\n"
      "subsection Boundary conditions\n  set Clamped = 0\n"
      "  set Prescribed displacement = 1:z:-0.4:ramp(1)\nend\n"
      "subsection Solver\n  set Type = static\n"
      "  subsection Static\n    set Load steps = 4\n"
      "    set Max Newton iterations = 20\n  end\nend\n";
    solver::SolidModel<3> model(model_from_text<3>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<3> recorder;
    solver::run_static(model, recorder);
    const auto   before    = gather_points(model);
    unsigned int n_plastic = 0;
    for (const auto &p : before)
      n_plastic += (p[3] > 0.);
    if (root())
      std::cout << "3-D cantilever: " << n_plastic << " of " << before.size()
                << " points plastic" << std::endl;
    check("  a non-uniform plastic field (some but not all points plastic)",
          n_plastic > 0 && n_plastic < before.size());

    for (const auto &cell : model.triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] < 3.4)
        cell->set_refine_flag();
    solver::VectorType u;
    model.initialize_vector(u);
    model.refine_and_transfer({&u});
    const auto after = gather_points(model);

    double mismatch = 0.;
    for (const auto &p : after)
      {
        unsigned int best   = 0;
        double       best_d = 1e300;
        for (unsigned int i = 0; i < before.size(); ++i)
          {
            double d = 0.;
            for (unsigned int k = 0; k < 3; ++k)
              d += std::pow(p[k] - before[i][k], 2);
            if (d < best_d)
              {
                best_d = d;
                best   = i;
              }
          }
        for (unsigned int k = 3; k < 10; ++k)
          mismatch = std::max(mismatch, std::abs(p[k] - before[best][k]));
      }
    if (root())
      std::cout << "  " << after.size() << " points after refinement (were "
                << before.size() << ")" << std::endl;
    check("  every point holds the state of the nearest old point (1e-14)",
          mismatch <= 1e-14 && after.size() > before.size());
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (root())
    std::cout << "# Bar: load into plasticity, refine, unload on "
              << Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) << " ranks"
              << std::endl;
  bar_unloading<2>();
  bar_unloading<3>();
  if (root())
    std::cout << "# History follows its cells" << std::endl;
  mapping_after_refinement();
  return failures();
}
