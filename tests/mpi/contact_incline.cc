// A block sliding down an incline (issue 24): a steel block (2 x 1 mm,
// 8 x 4 Q1 cells) on a clamped steel base (6 x 1 mm, 24 x 4 cells), both
// 2-D plane stress, under gravity g = 9810 mm/s^2 inclined by theta = 30
// degrees (the incline: the body force rho g (sin theta, -cos theta) on
// horizontal meshes), applied at t = 0 (History constant), explicit, no
// Rayleigh or bulk damping, every Contact entry at its default but the
// friction coefficient, as a user would write it; read back from the
// statistics.csv the run writes.
//
// Frictionless, the block slides with a = g sin theta = 4905 mm/s^2; with
// mu = 0.3 with a = g (sin theta - mu cos theta) = 2356.3 mm/s^2.
// Checked for both:
//  - the acceleration, from a least-squares fit x(t) = c0 + c1 t + c2 t^2
//    of the block centre's displacement along the incline over the second
//    half of the run (a = 2 c2), within 0.5 %;
//  - it stays in contact once the start-up transient of the suddenly
//    applied gravity has been damped: every row after the first 10 % of
//    the run has contact points (with the former defaults, Penalty factor
//    3 and no contact damping, the block hopped: with mu = 0.3, no contact
//    point in 3673 of 9080 rows, a = 3486 mm/s^2);
//  - the energy balance (kinetic + internal + contact = work of gravity)
//    closes within 1 % of the work of gravity;
//  - every row of statistics.csv has the header's number of fields.
// With the argument "stiff": the same with Penalty factor = 3 and Normal
// damping ratio = 0 (not in the ctest run; the block hops).
// On 1 and 2 ranks.
#include <cmath>

#include "../contact_blocks.h"
#include "../statistics_file.h"

using namespace plyfrac_tests;

namespace
{
  const double g = 9810., theta = M_PI / 6., rho = 7.85e-9;

  std::string
  incline_text(const double friction, const bool stiff)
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
           "subsection Contact\n  set Surfaces = 31, 41\n" +
           (stiff ? "  set Penalty factor = 3\n  set Normal damping ratio = 0\n"
                  : "") +
           "  set Friction coefficient = " +
           dealii::Utilities::to_string(friction) +
           "\nend\n"
           "subsection Solver\n  set Type = explicit\n  set End time = 2e-4\n"
           "end\n"
           "subsection Output\n  set Probe points = 2, 1.5\nend\n";
  }

  /// Least-squares x(t) = c0 + c1 t + c2 t^2 over the rows after @p t0:
  /// 2 c2.
  double
  fitted_acceleration(const std::vector<double> &time,
                      const std::vector<double> &x_of_t,
                      const double               t0)
  {
    double S[3][3] = {}, b[3] = {};
    for (unsigned int k = 0; k < time.size(); ++k)
      if (time[k] >= t0)
        {
          const double t = time[k], x = x_of_t[k], phi[3] = {1., t, t * t};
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
  slide(const double mu, const bool stiff)
  {
    solver::SolidModel<2> model(model_from_text<2>(incline_text(mu, stiff)),
                                MPI_COMM_WORLD);
    model.setup();
    const StatisticsTable table = run_with_statistics(model);
    if (!root())
      return;
    const auto   time      = table.column("time_s");
    const auto   x         = table.column("probe0_ux_mm");
    const auto   points    = table.column("contact_points");
    const double T         = time.back();
    unsigned int separated = 0;
    for (unsigned int k = 0; k < time.size(); ++k)
      if (time[k] > 0.1 * T && points[k] == 0.)
        ++separated;
    const double reference = g * (std::sin(theta) - mu * std::cos(theta));
    std::cout << "# mu = " << mu << (stiff ? ", stiff undamped penalty" : "")
              << ": " << time.size() << " rows to " << T << " s" << std::endl;
    check_relative("  acceleration along the incline (mm/s^2; g (sin theta "
                   "- mu cos theta))",
                   fitted_acceleration(time, x, 0.5 * T),
                   reference,
                   0.005,
                   4);
    check("  the block stays in contact after the first 10 % of the run ("
          "rows without contact points: " +
            std::to_string(separated) + ")",
          separated == 0);
    check_range("  energy balance error / work of gravity",
                table.column("energy_error_mJ").back() /
                  table.column("external_work_mJ").back(),
                0.,
                0.01,
                2);
    check_statistics_rows(table);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  write_blocks_mesh("incline.msh",
                    {{0., 0., 6., 1., 24, 4, 1, 0, 0, 30, 31},
                     {1., 1., 2., 1., 8, 4, 2, 0, 0, 41, 42}});
  const bool stiff = argc > 1 && std::string(argv[1]) == "stiff";
  slide(0., stiff);
  slide(0.3, stiff);
  return failures();
}
