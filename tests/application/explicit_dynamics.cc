// Explicit central differences (issue 2):
//  1. Wave speeds along the fibres of T300/1034-C (closed
//     form, rho = 1.55e-9 t/mm^3): bar speed sqrt(E11/rho) = 9.7319e6 mm/s
//     (2-D plane stress strip), sqrt(Q11/rho) = 9.7661e6 mm/s with
//     Q11 = E11 / (1 - nu12 nu21) (2-D plane strain), sqrt(C11/rho) =
//     9.8305e6 mm/s (3-D bar with rollers on the lateral faces: uniaxial
//     strain). A smooth step (smoothstep over 2 us, > 70 cells per rise) is
//     prescribed at x = 0; the arrival of the half-amplitude point at
//     x = 50 and x = 150 mm gives the speed. Tolerance 0.3 %.
//  2. Energy balance of an elastic cantilever under a suddenly applied tip
//     load over > 1000 steps: |E_kin + E_int - W_ext| / max E < 0.5 %.
//  3. The time-step estimate (power iteration, 60 iterations, +10 %
//     margin) lies within 0.8-1.0 of the critical step 2/sqrt(lambda_max)
//     of a converged power iteration (3000 iterations); 0.9 x critical runs
//     stable; 1.1 x critical is detected and reported as unstable.
#include <plyfrac/base/input_error.h>

#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  bar_text(const unsigned int dim, const std::string &assumption)
  {
    return "set Dimension = " + std::to_string(dim) +
           "\nset Plane assumption = " + assumption +
           "\nsubsection Geometry\n  set Stacking sequence = 0\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
           "  set Width = 1\n  set Cells along width = 1\n"
           "  subsection Laminate\n    set Length = 200\n"
           "    set Cells along length = 800\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Boundary conditions\n"
           "  set Prescribed displacement = 0:x:0.01:smoothstep(2e-6)\n" +
           (dim == 3 ? "  set Symmetry = 2:y, 3:y, 4:z, 5:z\n" : "") +
           "end\nsubsection Solver\n  set Type = explicit\n"
           "  set End time = 1.8e-5\nend\n"
           "subsection Output\n  set Probe points = " +
           (dim == 2 ? "50, 0.5; 150, 0.5" : "50, 0.5, 0.5; 150, 0.5, 0.5") +
           "\nend\n";
  }

  template <int dim>
  void
  wave_speed(const std::string &assumption, const double reference)
  {
    solver::SolidModel<dim> model(
      model_from_text<dim>(bar_text(dim, assumption)), MPI_COMM_WORLD);
    model.setup();
    Recorder<dim> recorder(true);
    solver::run_explicit(model, recorder);
    const double speed = 100. / (arrival(recorder, 1) - arrival(recorder, 0));
    check_relative(std::to_string(dim) + "-D " +
                     (dim == 3 ? std::string("laterally constrained")
                               : assumption) +
                     " wave speed (mm/s)",
                   speed,
                   reference,
                   0.003);
  }

  std::string
  cantilever_text(const std::string &solver_lines)
  {
    return "set Dimension = 2\n"
           "subsection Geometry\n  set Stacking sequence = 0/90/0\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 2\n"
           "  subsection Laminate\n    set Length = 20\n"
           "    set Cells along length = 40\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Boundary conditions\n  set Clamped = 0\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 1\n    set Total force = 0, -100\n"
           "  end\nend\n"
           "subsection Solver\n  set Type = explicit\n" +
           solver_lines + "end\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const double rho = 1.55e-9, E1 = 146800., E2 = 11400., nu12 = 0.3;
  const double nu21 = nu12 * E2 / E1;
  wave_speed<2>("plane stress", std::sqrt(E1 / rho));
  wave_speed<2>("plane strain", std::sqrt(E1 / (1. - nu12 * nu21) / rho));
  // C11 of the transversely isotropic stiffness (nu23 = 0.3, G23 entered).
  const material::Matrix6 C =
    material::OrthotropicElasticConstants::transversely_isotropic(
      E1, E2, 6184., nu12, 0.3, 4380.)
      .stiffness();
  if (root())
    std::cout << "C11 = " << std::setprecision(7) << C(0, 0) << " MPa"
              << std::endl;
  wave_speed<3>("plane stress", std::sqrt(C(0, 0) / rho));

  // Energy balance over > 1000 steps.
  {
    solver::SolidModel<2> model(model_from_text<2>(
                                  cantilever_text("  set End time = 2e-4\n")),
                                MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    const auto  summary = solver::run_explicit(model, recorder);
    check_range("energy balance: steps", summary.steps, 1000, 1e9);
    double max_energy = 0., max_error = 0.;
    for (const auto &r : recorder.reports)
      {
        max_energy = std::max(
          {max_energy, r.kinetic_energy, r.internal_energy, r.external_work});
        max_error = std::max(max_error, r.energy_error());
      }
    check_range(
      "energy balance: relative error", max_error / max_energy, 0., 0.005, 2);
  }

  // Time-step estimate and stability.
  {
    solver::SolidModel<2> model(model_from_text<2>(
                                  cantilever_text("  set End time = 1e-5\n")),
                                MPI_COMM_WORLD);
    model.setup();
    const double critical = 2. / std::sqrt(model.max_eigenvalue_estimate(3000));
    const double estimate = solver::estimate_critical_time_step(model, 60);
    check_range(
      "time-step estimate / critical step", estimate / critical, 0.8, 1.0, 3);

    for (const double factor : {0.9, 1.1})
      {
        auto text = [](const double x) {
          std::ostringstream s;
          s << std::setprecision(12) << x;
          return s.str();
        };
        const std::string lines =
          "  set End time = " + text(1500 * factor * critical) +
          "\n  subsection Explicit\n    set Time step = " +
          text(factor * critical) +
          "\n    set Allow unstable time step = true\n  end\n";
        solver::SolidModel<2> m(model_from_text<2>(cantilever_text(lines)),
                                MPI_COMM_WORLD);
        m.setup();
        Recorder<2> recorder(true);
        bool        unstable = false;
        std::string message;
        try
          {
            solver::run_explicit(m, recorder);
          }
        catch (const RunError &e)
          {
            unstable = true;
            message  = e.what();
          }
        bool finite = true;
        for (const auto &r : recorder.reports)
          finite = finite && std::isfinite(r.kinetic_energy) &&
                   std::isfinite(r.probes.empty() ? 0. : r.probes[0][0]);
        if (factor < 1.)
          check("0.9 x critical step: stable over 1500 steps", !unstable);
        else
          check("1.1 x critical step: reported as unstable ('" +
                  message.substr(0, 48) + "...'), no NaN reported",
                unstable && finite &&
                  message.find("unstable") != std::string::npos);
      }
  }
  return failures();
}
