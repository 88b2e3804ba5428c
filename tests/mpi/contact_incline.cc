// A block sliding down an incline (issue 24): a steel block (2 x 1 mm,
// 8 x 4 Q1 cells) on a clamped steel base (6 x 1 mm, 24 x 4 cells), both
// 2-D plane stress, under gravity g = 9810 mm/s^2 inclined by theta = 30
// degrees (the incline: the body force rho g (sin theta, -cos theta) on
// horizontal meshes), applied at t = 0 (History constant), explicit, no
// Rayleigh or bulk damping, Contact/Normal damping ratio = 0.5 and every
// other Contact entry at its default.
//
// Frictionless, the block slides with a = g sin theta = 4905 mm/s^2.
// Checked:
//  - the acceleration, from a least-squares fit x(t) = c0 + c1 t + c2 t^2
//    of the block centre's displacement along the incline over the second
//    half of the run (a = 2 c2), within 0.5 %;
//  - it stays in contact once the start-up transient of the suddenly
//    applied gravity has been damped: every report after the first 10 %
//    of the run has contact points (undamped, the block bounces on the
//    penalty springs: 1017 of 9080 reports without contact);
//  - the energy balance (kinetic + internal + contact = work of gravity)
//    closes within 1 % of the work of gravity.
// With the argument "friction": mu = 0.3, against a = g (sin theta - mu
// cos theta) = 2356.3 mm/s^2 (not in the ctest run; it fails: see
// doc/user_guide.md, "Contact between bodies"); "friction-beta": the same
// with Rayleigh beta = 3e-8 s.
// On 1 and 2 ranks.
#include <cmath>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

namespace
{
  const double g = 9810., theta = M_PI / 6., rho = 7.85e-9;

  std::string
  incline_text(const double friction, const double rayleigh_beta)
  {
    const double fx = rho * g * std::sin(theta),
                 fy = -rho * g * std::cos(theta);
    return "set Dimension = 2\nset Plane assumption = plane stress\n"
           "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = 0/0\n  set Ply thicknesses = 1\n"
           "  set Ply materials = steel\n  set Width = 1\n"
           "  subsection Gmsh\n    set Mesh file = incline.msh\n"
           "    set Ply physical groups = 1, 2\n  end\nend\n" +
           steel_material_text() +
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Boundary conditions\n  set Clamped = 30\nend\n"
           "subsection Loads\n  subsection Body force\n"
           "    set Force density = " +
           dealii::Utilities::to_string(fx, 12) + ", " +
           dealii::Utilities::to_string(fy, 12) +
           "\n  end\nend\n"
           "subsection Contact\n  set Surfaces = 31, 41\n"
           "  set Normal damping ratio = 0.5\n"
           "  set Friction coefficient = " +
           dealii::Utilities::to_string(friction) +
           "\nend\n"
           "subsection Solver\n  set Type = explicit\n  set End time = 2e-4\n"
           "  subsection Explicit\n    set Rayleigh beta = " +
           dealii::Utilities::to_string(rayleigh_beta) +
           "\n  end\n"
           "end\n"
           "subsection Output\n  set Probe points = 2, 1.5\nend\n";
  }

  /// Least-squares x(t) = c0 + c1 t + c2 t^2 over the reports after @p t0:
  /// 2 c2.
  double
  fitted_acceleration(const std::vector<solver::StepReport<2>> &reports,
                      const double                              t0)
  {
    double S[3][3] = {}, b[3] = {};
    for (const auto &r : reports)
      if (r.time >= t0)
        {
          const double t = r.time, x = r.probes[0][0], phi[3] = {1., t, t * t};
          for (unsigned int i = 0; i < 3; ++i)
            {
              b[i] += phi[i] * x;
              for (unsigned int j = 0; j < 3; ++j)
                S[i][j] += phi[i] * phi[j];
            }
        }
    for (unsigned int k = 0; k < 3; ++k)
      for (unsigned int i = k + 1; i < 3; ++i)
        {
          const double f = S[i][k] / S[k][k];
          for (unsigned int j = k; j < 3; ++j)
            S[i][j] -= f * S[k][j];
          b[i] -= f * b[k];
        }
    double c[3];
    for (int i = 2; i >= 0; --i)
      {
        c[i] = b[i];
        for (unsigned int j = i + 1; j < 3; ++j)
          c[i] -= S[i][j] * c[j];
        c[i] /= S[i][i];
      }
    return 2. * c[2];
  }

  void
  slide(const double mu, const double rayleigh_beta)
  {
    solver::SolidModel<2> model(
      model_from_text<2>(incline_text(mu, rayleigh_beta)), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    solver::run_explicit(model, recorder);
    const double T         = recorder.reports.back().time;
    unsigned int separated = 0;
    for (const auto &r : recorder.reports)
      if (r.time > 0.1 * T && r.contact_points == 0)
        ++separated;
    const double reference = g * (std::sin(theta) - mu * std::cos(theta));
    if (root())
      std::cout << "# mu = " << mu << ": " << recorder.reports.size()
                << " steps to " << T << " s" << std::endl;
    check_relative("  acceleration along the incline (mm/s^2; g (sin theta "
                   "- mu cos theta))",
                   fitted_acceleration(recorder.reports, 0.5 * T),
                   reference,
                   0.005,
                   4);
    check("  the block stays in contact after the first 10 % of the run ("
          "reports without contact points: " +
            std::to_string(separated) + ")",
          separated == 0);
    const auto &end = recorder.reports.back();
    check_range("  energy balance error / work of gravity",
                end.energy_error() / end.external_work,
                0.,
                0.01,
                2);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  write_blocks_mesh("incline.msh",
                    {{0., 0., 6., 1., 24, 4, 1, 0, 0, 30, 31},
                     {1., 1., 2., 1., 8, 4, 2, 0, 0, 41, 42}});
  const std::string argument = argc > 1 ? argv[1] : "";
  if (argument == "friction")
    slide(0.3, 0.);
  else if (argument == "friction-beta")
    slide(0.3, 3e-8);
  else
    slide(0., 0.);
  return failures();
}
