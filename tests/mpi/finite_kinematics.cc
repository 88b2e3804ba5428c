// Finite kinematics (issue 21, Kinematics = finite; doc/theory/kinematics.md)
// where users meet it, each check against its own reference:
//
// 1. Rigid rotation by 90 degrees about an oblique axis of a [0/90/0]
//    T300/1034-C laminate (2-D plane stress, Q2) and of a [0/45/90] one
//    (3-D, Q1), FE cells and every cell a discrete element (bonded plies:
//    the DE faces' finite consistency flux), the field u = (R - I) X
//    imposed: an unloaded body in
//    equilibrium, so every internal force and every cell's Cauchy stress
//    must be below 1e-8 E11 (x the reference area for forces). The same
//    field in small strain carries stresses of order E11 (printed as the
//    ratio to E11, for contrast: that is the defect removed).
// 2. Finite-strain patch test: a distorted mesh (interior nodes moved, the
//    sides straight) of an isotropic St Venant-Kirchhoff square (E = 1000
//    MPa, nu = 0.3) under a dead uniaxial load P11 = 150 MPa (about 13 %
//    stretch), symmetry supports on x = 0 and y = 0; 2-D plane strain and
//    3-D, Q1 and Q2. The solution is the homogeneous stretch with
//    E' E11 sqrt(1 + 2 E11) = P11 (E' = E/(1 - nu^2) in plane strain, E in
//    3-D) and E22 = -nu/(1 - nu) E11 (plane strain) or -nu E11 (3-D), so
//    sigma11 = P11 / lambda2 (plane strain) or P11 / lambda2^2 (3-D):
//    every cell's Cauchy stress within 1e-10 of it, sigma22 within 1e-10
//    P11 of 0. Newton from zero in one step: the residual ratios show
//    order >= 1.8 (the geometric tangent term is in the Jacobian).
// 3. The tangent action K(u) du against the central difference
//    (f(u + h du) - f(u - h du)) / 2h at the bent cantilever of 4 (h =
//    1e-6 of the field's size): relative difference below 1e-6.
// 4. The inextensible elastica: a cantilever L = 100 mm, h = b = 1 mm, E =
//    1e5 MPa, nu = 0 (EI = 8333.3 N mm^2), Q2 cells 1 x 0.5 mm, a tip force
//    of fixed direction (a dead patch load on the end face) raised to
//    P L^2 / (EI) = 10 in 40 load steps; tip deflection, shortening and end
//    rotation at P L^2 / EI = 1, 2 and 10 within 1 % of the elastica,
//    computed here by shooting on theta'' = -alpha cos theta, theta(0) = 0,
//    theta'(1) = 0 (RK4, 4000 steps, bisection). 2-D plane stress and 3-D,
//    and 2-D with every cell a discrete element (intact DE faces).
// 5. A free spinning fragment (explicit): a 10 x 10 mm plate (2-D plane
//    strain, and 3-D 1 mm thick; and in 2-D two 5 mm DE plies bonded by the
//    penalty-bond law, with the objective face terms of explicit runs; and
//    in 2-D two plies meshed apart, 4 x 2 and 3 x 2 cells, tied along
//    y = 5 mm, FE or DE with the penalty-bond law on the tie) set
//    spinning at 7850 rad/s about its centre for two revolutions: the energy
//    balance error and the change of angular momentum about the z axis stay
//    below 1e-4 of their initial values (central differences conserve both for
//    an objective internal force), and the plate turns by the angle omega t
//    within 1 %.
// 6. The one-cell Hoffman bar of prm/bar_hoffman.prm (smeared crack) in
//    finite kinematics: peak Yt A within 2 %, dissipated G_Ic A within
//    1 %, and on the softening branch the tangent action against the
//    central difference of the internal force within 1e-6.
// 7. Explicit: a plate expanding fast: with the automatic step the step
//    follows its stretch (the per-step bound of the stable step), with a
//    fixed step the run stops when the stretch makes it unstable; a plate
//    crushed in one step stops naming the inverted cell, or with Inverted
//    cells = erode runs to its end with its cells eroded and the energy
//    balance within 1e-4.
#include "../finite_kinematics.h"

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <sstream>

#include "../contact_blocks.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  double
  max_abs_cell_stress(const solver::CellFields &fields)
  {
    double m = 0.;
    for (const auto &s : fields.stress)
      for (const double x : s)
        m = std::max(m, std::abs(x));
    return dealii::Utilities::MPI::max(m, MPI_COMM_WORLD);
  }

  /// The whole model discrete elements (FE_DGQ cells, intact faces).
  const std::string de_region =
    "subsection Discrete elements\n  set Region = all\nend\n";

  std::string
  laminate_text(const unsigned int dim,
                const std::string &kinematics,
                const bool         de)
  {
    return "set Dimension = " + std::to_string(dim) +
           "\nset Kinematics = " + kinematics +
           "\nsubsection Geometry\n"
           "  set Stacking sequence = " +
           (dim == 2 ? "0/90/0" : "0/45/90") +
           "\n  set Ply thicknesses = 1\n  set Width = 4\n"
           "  set Cells along width = 2\n"
           "  subsection Laminate\n    set Length = 12\n"
           "    set Cells along length = 6\n  end\nend\n"
           "subsection Finite elements\n  set Degree = " +
           (dim == 2 ? "2" : "1") + "\nend\n" + (de ? de_region : "");
  }

  template <int dim>
  void
  rigid_rotation(const bool de)
  {
    const double         E11 = 146800.;
    dealii::Tensor<1, 3> axis({1., 2., 2.});
    axis /= axis.norm();
    const dealii::Tensor<2, dim> Q = rotation<dim>(M_PI / 2., axis);
    double                       stress[2], force = 0.;
    for (const std::string kinematics : {"small strain", "finite"})
      {
        solver::SolidModel<dim> model(model_from_text<dim>(
                                        laminate_text(dim, kinematics, de)),
                                      MPI_COMM_WORLD);
        model.setup();
        solver::VectorType u, f;
        model.initialize_vector(u);
        model.initialize_vector(f);
        dealii::VectorTools::interpolate(model.space->mapping,
                                         model.space->dof_handler,
                                         RigidMotion<dim>(Q),
                                         u);
        u.update_ghost_values();
        model.internal_force(u, f);
        const bool finite = kinematics == std::string("finite");
        stress[finite]    = max_abs_cell_stress(model.cell_fields(u)) / E11;
        if (finite)
          force = f.linfty_norm() / E11;
      }
    const std::string name = std::to_string(dim) + "-D " +
                             (dim == 2 ? "[0/90/0] Q2" : "[0/45/90] Q1") +
                             (de ? " bonded DE plies" : "") +
                             ", rigid rotation by 90 degrees: ";
    if (root())
      std::cout << name << "small strain: largest stress / E11 = "
                << std::setprecision(2) << stress[0] << std::endl;
    check(name + "finite: largest cell stress below 1e-8 E11",
          stress[1] < 1e-8);
    check(name + "finite: largest internal force below 1e-8 E11 mm^2",
          force < 1e-8);
  }

  /// Records every report and keeps the last displacement.
  template <int dim>
  class DisplacementRecorder : public Recorder<dim>
  {
  public:
    DisplacementRecorder()
        : Recorder<dim>(true)
    {}
    void
    report(const solver::SolidModel<dim> &model,
           const solver::StepReport<dim> &r,
           const solver::VectorType      &u,
           const solver::VectorType      &v) override
    {
      Recorder<dim>::report(model, r, u, v);
      previous     = displacement;
      displacement = u;
    }
    /// The displacement of the last report and of the one before.
    solver::VectorType displacement, previous;
  };

  template <int dim>
  void
  patch_test(const unsigned int degree)
  {
    const double      E = 1000., nu = 0.3, P = 150.;
    const double      width = (dim == 2 ? 1. : 10.), area = 10. * width;
    const std::string text =
      "set Dimension = " + std::to_string(dim) +
      "\nset Kinematics = finite\nset Plane assumption = plane strain\n"
      "subsection Geometry\n  set Stacking sequence = 0\n"
      "  set Ply thicknesses = 10\n  set Ply materials = iso\n"
      "  set Cells per ply = 4\n  set Width = " +
      number(width) +
      "\n  set Cells along width = 3\n"
      "  subsection Laminate\n    set Length = 10\n"
      "    set Cells along length = 4\n    set Distortion = 0.3\n  end\nend\n" +
      iso_material(E, nu, 1.5e-9) +
      "subsection Finite elements\n  set Degree = " + std::to_string(degree) +
      "\nend\nsubsection Boundary conditions\n  set Symmetry = 0:x, 2:y" +
      (dim == 3 ? ", 4:z" : "") +
      "\nend\nsubsection Loads\n  subsection Patch load\n"
      "    set Boundary id = 1\n    set Total force = " +
      number(P * area) + (dim == 2 ? ", 0" : ", 0, 0") +
      "\n  end\nend\n"
      "subsection Solver\n  subsection Static\n"
      "    set Newton tolerance = 1e-12\n    set Max Newton iterations = 20\n"
      "  end\nend\n";
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    DisplacementRecorder<dim> recorder;
    const std::string         stop = run_static_until_stop(model, recorder);
    const std::string         name = std::to_string(dim) + "-D Q" +
                             std::to_string(degree) +
                             " distorted patch, dead load P11 = 150 MPa: ";
    check(name + "the static run converges", stop.empty());
    if (!stop.empty())
      {
        if (root())
          std::cout << stop << std::endl;
        return;
      }
    // Closed form of the homogeneous stretch.
    const double Ep  = (dim == 2 ? E / (1. - nu * nu) : E);
    const double c   = (dim == 2 ? -nu / (1. - nu) : -nu);
    double       E11 = P / Ep;
    for (unsigned int k = 0; k < 50; ++k)
      {
        const double l = std::sqrt(1. + 2. * E11);
        E11 -= (Ep * E11 * l - P) / (Ep * (l + E11 / l));
      }
    const double lambda2 = std::sqrt(1. + 2. * c * E11);
    const double sigma11 = (dim == 2 ? P / lambda2 : P / (lambda2 * lambda2));
    const solver::CellFields fields  = model.cell_fields(recorder.displacement);
    double                   error11 = 0., error_other = 0.;
    for (unsigned int k = 0; k < fields.stress.size(); ++k)
      if (fields.stress[k][0] != 0.)
        {
          error11 =
            std::max(error11, std::abs(fields.stress[k][0] / sigma11 - 1.));
          // In plane strain sigma33 = lambda3^2 S33 / J is not zero.
          for (const unsigned int i : {1u, 2u, 3u, 4u, 5u})
            if (i != 2 || dim == 3)
              error_other =
                std::max(error_other, std::abs(fields.stress[k][i]) / P);
        }
    error11     = dealii::Utilities::MPI::max(error11, MPI_COMM_WORLD);
    error_other = dealii::Utilities::MPI::max(error_other, MPI_COMM_WORLD);
    if (root())
      std::cout << name << "stretch " << std::setprecision(6)
                << std::sqrt(1. + 2. * E11) << ", sigma11 = " << sigma11
                << " MPa (closed form)" << std::endl;
    check(name + "every cell's Cauchy sigma11 within 1e-10 of the closed form",
          error11 < 1e-10);
    check(name + "every cell's other Cauchy components (22, 12, 23, 31; "
                 "33 in 3-D) below 1e-10 P11",
          error_other < 1e-10);
    const double order = newton_order(recorder.reports.back().newton_residuals);
    check(name + "Newton converges with order >= 1.8", order >= 1.8);
  }


  template <int dim>
  void
  cantilever_elastica(const bool de)
  {
    const double      E = 1e5, L = 100., h = 1., EI = E * h * h * h / 12.;
    const double      alpha_max = 10., P = alpha_max * EI / (L * L);
    const std::string text =
      "set Dimension = " + std::to_string(dim) +
      "\nset Kinematics = finite\nset Plane assumption = plane stress\n"
      "subsection Geometry\n  set Stacking sequence = 0\n"
      "  set Ply thicknesses = 1\n  set Ply materials = iso\n"
      "  set Cells per ply = 2\n  set Width = 1\n"
      "  set Cells along width = 1\n"
      "  subsection Laminate\n    set Length = 100\n"
      "    set Cells along length = " +
      (dim == 2 ? "100" : "50") + "\n  end\nend\n" +
      iso_material(E, 0., 1.5e-9) +
      "subsection Finite elements\n  set Degree = 2\nend\n"
      "subsection Boundary conditions\n  set Clamped = 0\nend\n"
      "subsection Loads\n  subsection Patch load\n"
      "    set Boundary id = 1\n    set Total force = " +
      (dim == 2 ? "0, " : "0, 0, ") + number(-P) +
      "\n    set History = t\n  end\nend\n"
      "subsection Solver\n  subsection Static\n    set Load steps = 40\n"
      "    set Linear solver = direct\n"
      "    set Max Newton iterations = 20\n  end\nend\n"
      "subsection Output\n  set Probe points = " +
      (dim == 2 ? "100, 0; 100, 1" : "100, 0.5, 0; 100, 0.5, 1") + "\nend\n" +
      (de ? de_region : "");
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    DisplacementRecorder<dim> recorder;
    const std::string         stop = run_static_until_stop(model, recorder);
    const std::string         name =
      std::to_string(dim) + "-D elastica" + (de ? " (DE cells)" : "") + ", ";
    check(name + "the static run converges", stop.empty());
    if (!stop.empty())
      {
        if (root())
          std::cout << stop << std::endl;
        return;
      }
    for (const double alpha : {1., 2., 10.})
      {
        const std::array<double, 3>    reference = elastica(alpha);
        const solver::StepReport<dim> *at        = nullptr;
        for (const auto &r : recorder.reports)
          if (r.increment == 0 && std::abs(r.time - alpha / alpha_max) < 1e-9)
            at = &r;
        check(name + "P L^2/EI = " + std::to_string(int(alpha)) + " reported",
              at != nullptr);
        if (!at)
          continue;
        const auto  &bottom = at->probes[0], &top = at->probes[1];
        const double v = -0.5 * (bottom[dim - 1] + top[dim - 1]);
        const double u = -0.5 * (bottom[0] + top[0]);
        const double theta =
          std::atan2(top[0] - bottom[0], h + top[dim - 1] - bottom[dim - 1]);
        const std::string a = name + "P L^2/EI = " + std::to_string(int(alpha));
        check_relative(a + ": tip deflection (mm)", v, L * reference[0], 0.01);
        check_relative(a + ": tip shortening (mm)", u, L * reference[1], 0.01);
        check_relative(a + ": end rotation (rad)", theta, reference[2], 0.01);
      }
    check(name + "no rotation warning",
          std::none_of(recorder.messages.begin(),
                       recorder.messages.end(),
                       [](const std::string &m) {
                         return m.find("rotates by") != std::string::npos;
                       }));
    const double error = tangent_error(model, recorder.displacement);
    check(name + "P L^2/EI = 10: the tangent action against the central "
                 "difference of the internal force within 1e-6",
          error < 1e-6);
  }

  /// Angular momentum about z through (5, 5) (N mm s) and the energy
  /// balance of a spinning plate.
  template <int dim>
  class SpinRecorder : public Recorder<dim>
  {
  public:
    SpinRecorder()
        : Recorder<dim>(true)
    {}
    void
    report(const solver::SolidModel<dim> &model,
           const solver::StepReport<dim> &r,
           const solver::VectorType      &u,
           const solver::VectorType      &v) override
    {
      if (support.empty())
        dealii::DoFTools::map_dofs_to_support_points(model.space->mapping,
                                                     model.space->dof_handler,
                                                     support);
      const auto                                  &M = model.lumped_mass();
      double                                       L = 0.;
      std::vector<dealii::types::global_dof_index> dofs;
      for (const auto &cell : model.space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto &fe = cell->get_fe();
            dofs.resize(fe.n_dofs_per_cell());
            cell->get_dof_indices(dofs);
            for (unsigned int a = 0; a < fe.base_element(0).n_dofs_per_cell();
                 ++a)
              {
                const auto ix = dofs[fe.component_to_system_index(0, a)];
                const auto iy = dofs[fe.component_to_system_index(1, a)];
                if (!model.space->locally_owned_dofs.is_element(ix) ||
                    !counted.insert(ix).second)
                  continue;
                const double x = support[ix][0] + u(ix) - 5.,
                             y = support[iy][1] + u(iy) - 5.;
                L += M(ix) * (x * v(iy) - y * v(ix));
              }
          }
      counted.clear();
      L = dealii::Utilities::MPI::sum(L, MPI_COMM_WORLD);
      if (momentum.empty())
        momentum.push_back(L);
      momentum_error =
        std::max(momentum_error,
                 std::abs(L - momentum[0]) / std::abs(momentum[0]));
      energy_error =
        std::max(energy_error, r.energy_error() / r.initial_energy);
      // Angle of the probe (10, 5), unwrapped.
      const double phi = std::atan2(r.probes[0][1], 5. + r.probes[0][0]);
      double       d   = phi - last_phi;
      d -= 2. * M_PI * std::round(d / (2. * M_PI));
      angle += d;
      last_phi = phi;
      time     = r.time;
    }
    std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
    std::set<dealii::types::global_dof_index>                     counted;
    std::vector<double>                                           momentum;
    double momentum_error = 0., energy_error = 0., angle = 0., last_phi = 0.,
           time = 0.;
  };

  /// The 10 x 10 mm plate of spinning_fragment() as two 10 x 5 mm iso
  /// plies meshed independently (4 x 2 and 3 x 2 cells) and tied along
  /// y = 5 mm (Contact/Tied surfaces), FE or (@p bonded) all DE with the
  /// penalty-bond law on the tie; 2-D.
  std::string
  tied_plate_geometry(const bool bonded)
  {
    write_blocks_mesh("spinning_tied.msh",
                      {{0., 0., 10., 5., 4, 2, 1, 0, 0, 0, 21},
                       {0., 5., 10., 5., 3, 2, 2, 0, 0, 22, 0}});
    return "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = 0/0\n  set Ply thicknesses = 5\n"
           "  set Ply materials = iso, iso\n  set Width = 1\n"
           "  subsection Gmsh\n    set Mesh file = spinning_tied.msh\n"
           "    set Ply physical groups = 1, 2\n  end\nend\n"
           "subsection Contact\n  set Tied surfaces = 21:22\nend\n" +
           std::string(bonded ? "subsection Discrete elements\n"
                                "  set Region = all\n"
                                "  subsection Interlaminar\n"
                                "    set Law = penalty bond\n  end\nend\n"
                              : "");
  }

  /// Variants of the spinning plate.
  enum class Spinning
  {
    plate,
    bonded_pair,
    tied_plies,
    tied_bonded_plies
  };

  template <int dim>
  void
  spinning_fragment(const Spinning variant = Spinning::plate)
  {
    const bool bonded_pair = variant == Spinning::bonded_pair;
    const bool tied =
      variant == Spinning::tied_plies || variant == Spinning::tied_bonded_plies;
    const double      omega = 7850., end_time = 4. * M_PI / omega;
    const std::string w = number(omega);
    const std::string geometry =
      tied ? tied_plate_geometry(variant == Spinning::tied_bonded_plies)
           : "subsection Geometry\n  set Stacking sequence = " +
               std::string(bonded_pair ? "0/0" : "0") +
               "\n  set Ply thicknesses = " +
               (bonded_pair ? "5"
                : dim == 2  ? "10"
                            : "2") +
               "\n  set Ply materials = " + (bonded_pair ? "iso, iso" : "iso") +
               "\n  set Cells per ply = " +
               (bonded_pair ? "2"
                : dim == 2  ? "4"
                            : "1") +
               "\n  set Width = " + (dim == 2 ? "1" : "10") +
               "\n  set Cells along width = 4\n"
               "  subsection Laminate\n    set Length = 10\n"
               "    set Cells along length = 4\n  end\nend\n";
    const std::string text =
      "set Dimension = " + std::to_string(dim) +
      "\nset Kinematics = finite\nset Plane assumption = plane strain\n" +
      geometry + iso_material(1e5, 0.3, 1e-9) +
      "subsection Finite elements\n  set Degree = 1\nend\n" +
      (bonded_pair ? "subsection Discrete elements\n  set Region = all\n"
                     "  subsection Interlaminar\n"
                     "    set Law = penalty bond\n  end\nend\n"
                   : "") +
      "subsection Initial conditions\n  set Velocity = " + "-" + w +
      " * (y - 5); " + w + " * (x - 5)" + (dim == 3 ? "; 0" : "") +
      "\nend\n"
      "subsection Solver\n  set Type = explicit\n  set End time = " +
      number(end_time) +
      "\nend\n"
      "subsection Output\n  set Probe points = " +
      (dim == 2 ? "10, 5" : "10, 5, 1") + "\nend\n";
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    SpinRecorder<dim> recorder;
    solver::run_explicit(model, recorder);
    const std::string name =
      std::to_string(dim) + "-D plate" +
      (bonded_pair ? " of two DE plies bonded by the penalty-bond law" : "") +
      (variant == Spinning::tied_plies
         ? " of two FE plies meshed apart and tied"
         : "") +
      (variant == Spinning::tied_bonded_plies
         ? " of two DE plies meshed apart, tied by the penalty-bond law"
         : "") +
      " spinning at 7850 rad/s, two revolutions: ";
    check(name + "energy balance error below 1e-4 of the initial energy",
          recorder.energy_error < 1e-4);
    check(name + "angular momentum conserved within 1e-4",
          recorder.momentum_error < 1e-4);
    check_relative(name + "angle turned (rad)",
                   recorder.angle,
                   omega * recorder.time,
                   0.01);
  }

  /// The one-cell Hoffman bar of prm/bar_hoffman.prm (90-degree
  /// T300/1034-C, 0.5 x 0.25 mm, plane stress, smeared crack, pulled along
  /// x by 0.012 mm t in 120 steps per unit t) with finite kinematics, to
  /// t = @p end_time.
  std::string
  hoffman_bar_text(const double end_time)
  {
    return "set Dimension = 2\nset Kinematics = finite\n"
           "set Plane assumption = plane stress\n"
           "subsection Geometry\n  set Stacking sequence = 90\n"
           "  set Ply thicknesses = 0.25\n  set Cells per ply = 2\n"
           "  set Width = 1\n  subsection Laminate\n    set Length = 0.5\n"
           "    set Cells along length = 1\n  end\nend\n"
           "subsection Materials\n  subsection T300-1034C\n"
           "    set Model = Hoffman\n    set Softening = true\n"
           "    set Softening model = smeared crack\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Boundary conditions\n  set Symmetry = 0:x, 2:y\n"
           "  set Prescribed displacement = 1:x:0.012:t\nend\n"
           "subsection Solver\n  set End time = " +
           number(end_time) + "\n  subsection Static\n    set Load steps = " +
           std::to_string(int(std::round(120 * end_time))) +
           "\n    set Max Newton iterations = 20\n  end\nend\n";
  }

  /// The bar to the end: the peak reaction Yt A = 16.625 N within 2 % and
  /// the dissipated energy G_Ic A = 0.06925 mJ within 1 %; stopped half
  /// way down the softening branch (t = 0.5): the tangent action half a
  /// load step further on against the central difference of the internal
  /// force within 1e-6.
  void
  hoffman_bar()
  {
    const std::string name = "2-D Hoffman bar, smeared crack, finite: ";
    for (const double end_time : {1., 0.5})
      {
        solver::SolidModel<2> model(
          model_from_text<2>(hoffman_bar_text(end_time)), MPI_COMM_WORLD);
        model.setup();
        DisplacementRecorder<2> recorder;
        const std::string       stop = run_static_until_stop(model, recorder);
        check(name + "the static run to t = " + number(end_time) + " converges",
              stop.empty());
        if (!stop.empty())
          {
            if (root())
              std::cout << stop << std::endl;
            return;
          }
        double peak = 0.;
        for (const auto &r : recorder.reports)
          {
            const auto found = r.reactions.find(1);
            if (found != r.reactions.end())
              peak = std::max(peak, std::abs(found->second[0]));
          }
        if (end_time == 1.)
          {
            check_relative(name + "peak reaction (N)", peak, 66.5 * 0.25, 0.02);
            check_relative(name + "dissipated energy (mJ)",
                           recorder.reports.back().dissipated_energy,
                           0.277 * 0.25,
                           0.01);
            continue;
          }
        const double now = std::abs(recorder.reports.back().reactions.at(1)[0]);
        check(name + "at t = 0.5 the reaction has fallen below 90 % of "
                     "its peak",
              now < 0.9 * peak);
        // Half a step further on from the committed state: every point
        // stays on its branch within the difference (at the committed
        // state itself a softening point has a kink: loading one way,
        // unloading the other).
        solver::VectorType ahead(recorder.displacement);
        ahead.add(0.5, recorder.displacement, -0.5, recorder.previous);
        ahead.update_ghost_values();
        check(name + "softening, half a step ahead: the tangent action "
                     "against the central difference of the internal force "
                     "within 1e-6",
              tangent_error(model, ahead) < 1e-6);
      }
  }

  /// An explicit run of a free 10 x 10 mm isotropic plate (2-D plane
  /// strain, 4 x 4 Q1 cells, finite kinematics, E = 1e5 MPa, rho = 1e-9
  /// t/mm^3) from an initial velocity (mm/s) to an end time (s), with
  /// @p extra entries (top level and Solver/Explicit).
  struct PlateRun
  {
    /// The message the run stopped with; empty if it reached its end.
    std::string              stop;
    solver::ExplicitSummary  summary;
    std::vector<std::string> messages;
    solver::StepReport<2>    last;
  };

  PlateRun
  explicit_plate(const std::string &velocity,
                 const double       end_time,
                 const std::string &top_level      = "",
                 const std::string &time_step      = "0",
                 const bool         allow_unstable = false)
  {
    const std::string text =
      "set Dimension = 2\nset Kinematics = finite\n" + top_level +
      "set Plane assumption = plane strain\n"
      "subsection Geometry\n  set Stacking sequence = 0\n"
      "  set Ply thicknesses = 10\n  set Ply materials = iso\n"
      "  set Cells per ply = 4\n"
      "  subsection Laminate\n    set Length = 10\n"
      "    set Cells along length = 4\n  end\nend\n" +
      iso_material(1e5, 0.3, 1e-9) +
      "subsection Finite elements\n  set Degree = 1\nend\n"
      "subsection Initial conditions\n  set Velocity = " +
      velocity +
      "\nend\nsubsection Solver\n  set Type = explicit\n"
      "  set End time = " +
      number(end_time) +
      "\n  subsection Explicit\n    set Time step = " + time_step +
      "\n    set Allow unstable time step = " +
      (allow_unstable ? "true" : "false") + "\n  end\nend\n";
    solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder;
    PlateRun    run;
    try
      {
        run.summary = solver::run_explicit(model, recorder);
      }
    catch (const std::exception &e)
      {
        run.stop = e.what();
      }
    run.messages = recorder.messages;
    if (!recorder.reports.empty())
      run.last = recorder.reports.back();
    return run;
  }

  /// Energy balance error of @p r over the energy put in (the initial
  /// kinetic energy).
  double
  relative_balance_error(const solver::StepReport<2> &r)
  {
    return r.energy_error() / r.initial_energy;
  }

  /// A plate set expanding at 3e5 (x - 5, y - 5) mm/s: its cells stretch
  /// by about 1.3 before it springs back, past the 1 / 0.9 that the
  /// default safety factor leaves. With the automatic step the step
  /// follows the stretch (ending below 0.85 of the start's), and its
  /// largest energy balance error is below that of the start's step kept
  /// fixed (with Allow unstable time step; this violent motion costs the
  /// central difference 19-42 % at 110-133 steps whatever the step, and
  /// the error at the end time is not monotone in the step); with a fixed
  /// step of 0.9 times the undeformed estimate the run stops at the step
  /// the bound (estimated step / largest stretch) falls below it, saying
  /// so, instead of going unstable. A plate crushed in one step (-1e7 x mm/s):
  /// the run stops naming the inverted cell, with no NaN anywhere; with
  /// Inverted cells = erode it runs to the end with its inverted cells eroded
  /// and the energy balance within 1e-4.
  void
  explicit_stops()
  {
    const std::string expanding = "3e5 * (x - 5); 3e5 * (y - 5)";
    const PlateRun    adaptive  = explicit_plate(expanding, 2e-5);
    const double initial = 0.9 * adaptive.summary.estimated_critical_time_step;
    bool         told    = false;
    for (const auto &m : adaptive.messages)
      told = told ||
             m.find("the time step follows the stretch") != std::string::npos;
    check("2-D plate expanding fast, automatic step: the run reaches its "
          "end, saying that the step follows the stretch",
          adaptive.stop.empty() && told);
    check("2-D plate expanding fast, automatic step: the step ends below "
          "0.85 of the undeformed one",
          adaptive.summary.time_step < 0.85 * initial);
    const PlateRun kept_step =
      explicit_plate(expanding, 2e-5, "", number(initial), true);
    const PlateRun final_step =
      explicit_plate(expanding, 2e-5, "", number(adaptive.summary.time_step));
    if (root())
      std::cout << "2-D plate expanding fast: largest energy balance error / "
                << "energy: automatic " << std::setprecision(2)
                << adaptive.summary.max_relative_energy_error << " ("
                << adaptive.summary.steps << " steps), fixed initial "
                << kept_step.summary.max_relative_energy_error << " ("
                << kept_step.summary.steps << "), fixed final "
                << final_step.summary.max_relative_energy_error << " ("
                << final_step.summary.steps << ")" << std::endl;
    check("2-D plate expanding fast, automatic step: its largest energy "
          "balance error below that of the undeformed step kept fixed "
          "(Allow unstable time step = true)",
          adaptive.summary.max_relative_energy_error <
            kept_step.summary.max_relative_energy_error);
    const PlateRun fixed = explicit_plate(expanding, 2e-5, "", number(initial));
    check("2-D plate expanding fast, fixed step: the run stops when the "
          "stretch makes the time step unstable, naming the stretch and "
          "the time step that would do",
          fixed.stop.find("a cell is stretched by") != std::string::npos &&
            fixed.stop.find("Time step (to about") != std::string::npos);
    const PlateRun crushed = explicit_plate("-1e7 * x; 0", 1e-5);
    check("2-D plate crushed in one step: the run stops naming an inverted "
          "cell and det F",
          crushed.stop.find("is inverted: det F = ") != std::string::npos &&
            crushed.stop.find("Minimum Jacobian") != std::string::npos &&
            crushed.stop.find("nan") == std::string::npos);
    const PlateRun eroded =
      explicit_plate("-1e7 * x; 0", 1e-5, "set Inverted cells = erode\n");
    if (root())
      std::cout << "2-D plate crushed, Inverted cells = erode: "
                << eroded.last.eroded_cells << " of 16 cells eroded"
                << std::endl;
    check("2-D plate crushed in one step, Inverted cells = erode: the run "
          "reaches its end with eroded cells",
          eroded.stop.empty() && eroded.last.eroded_cells > 0 &&
            std::isfinite(eroded.last.kinetic_energy));
    check("2-D plate crushed, eroded: energy balance error below 1e-4 of "
          "the energy put in",
          relative_balance_error(eroded.last) < 1e-4);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const bool de : {false, true})
    {
      rigid_rotation<2>(de);
      rigid_rotation<3>(de);
    }
  patch_test<2>(1);
  patch_test<2>(2);
  patch_test<3>(1);
  patch_test<3>(2);
  cantilever_elastica<2>(false);
  cantilever_elastica<3>(false);
  cantilever_elastica<2>(true);
  spinning_fragment<2>();
  spinning_fragment<3>();
  spinning_fragment<2>(Spinning::bonded_pair);
  spinning_fragment<2>(Spinning::tied_plies);
  spinning_fragment<2>(Spinning::tied_bonded_plies);
  hoffman_bar();
  explicit_stops();
  return failures();
}
