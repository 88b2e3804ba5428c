// Crack-opening path following of the static solver (issue 6, item 1;
// issue 4, item 7): a snap-back traced under displacement control.
//
// Two 2 mm plies (0/0, plane strain, 1 x 1 mm face, Q1 DG cells) joined by
// the extrinsic bilinear law (IM7/8552 interface: N = 62.3 MPa, G_Ic =
// 0.277 N/mm), pulled apart through the thickness (top displaced along y,
// bottom and left sides on rollers: a uniform stress sigma). The top's
// displacement is
//     u(sigma) = sigma / k + (t0 - sigma) / t0 * 2 G_c / t0
// on the softening branch: the plies' elastic stretch (k, N/mm per mm^2,
// measured on the elastic branch of the same run) plus the law's opening
// from onset (linear softening from the onset traction t0 to zero over 2
// G_c / t0). Since 1 / k = 2 H / E' > 2 G_c / t0^2, u falls while the
// interface softens (a snap-back): from t0 / k = 0.020 mm at the peak to 2
// G_c / t0 = 0.0088 mm at separation.
//
// Checks: without path following Newton cannot follow it (the run stops
// with an error); with it the run completes, the peak is N (1 %), every
// converged state on the softening branch lies on u(sigma) (0.1 % of the
// peak displacement), the displacement at separation is 2 G_c / t0 (1 %),
// and the dissipated energy is G_c * area (0.5 %).
#include "../pulled_plies.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  with_path_following(const std::string &mode)
  {
    return pulled_plies_text("0/0", "  set Region = all\n", mode);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double amplitude = 0.04, Gc = 0.277, N = 62.3;

  // Load control alone.
  bool load_control_failed = false;
  {
    solver::SolidModel<2> model(model_from_text<2>(with_path_following("none")),
                                MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    load_control_failed = !run_static_until_stop(model, recorder).empty();
  }
  std::cout << "# Snap-back of a pulled 2-ply bar" << std::endl;
  check("load control alone stops at the snap-back", load_control_failed);

  solver::SolidModel<2> model(
    model_from_text<2>(with_path_following("crack opening")), MPI_COMM_WORLD);
  model.setup();
  Recorder<2> recorder(true);
  const auto  summary = solver::run_static(model, recorder);
  check("path following completes the 100 load steps", summary.steps == 100);

  // Elastic stiffness (N/mm) from the last state before onset, the peak
  // (onset traction t0, 1 mm^2), and the softening branch after it.
  double       k = 0., t0 = 0., u_peak = 0.;
  unsigned int peak_index = 0;
  for (unsigned int i = 0; i < recorder.reports.size(); ++i)
    {
      const auto  &r = recorder.reports[i];
      const double P = r.reactions.at(3)[1], u = amplitude * r.time;
      if (r.dissipated_energy == 0. && u > 0.)
        k = P / u;
      if (P > t0)
        {
          t0         = P;
          u_peak     = u;
          peak_index = i;
        }
    }
  check_relative("peak = N * area (N)", t0, N, 0.01, 4);

  double       worst = 0., u_separation = -1.;
  unsigned int on_branch = 0;
  for (unsigned int i = peak_index + 1; i < recorder.reports.size(); ++i)
    {
      const auto  &r = recorder.reports[i];
      const double P = r.reactions.at(3)[1], u = amplitude * r.time;
      if (P > 1e-6 * t0)
        {
          const double expected = P / k + (t0 - P) / t0 * 2. * Gc / t0;
          worst = std::max(worst, std::abs(u - expected) / u_peak);
          ++on_branch;
        }
      else if (u_separation < 0.)
        u_separation = u;
    }
  check("at least 10 converged states on the softening branch",
        on_branch >= 10);
  check_range("softening branch: |u - u(sigma)| / u_peak", worst, 0., 1e-3, 1);
  check_relative("displacement at separation = 2 G_c / t0 (mm)",
                 u_separation,
                 2. * Gc / t0,
                 0.01,
                 4);
  check("the displacement fell to less than half of the peak's (snap-back)",
        u_separation < 0.5 * u_peak);
  check_relative("dissipated energy = G_c * area (mJ)",
                 recorder.reports.back().dissipated_energy,
                 Gc,
                 0.005,
                 4);
  return failures();
}
