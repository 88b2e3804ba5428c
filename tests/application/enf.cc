// End-notched flexure (ENF) through crack propagation (issue 24, item 1):
// prm/enf.prm as shipped (2-D plane strain, span 2L = 100 mm, four 0.75
// mm IM7/8552 0 degree plies, so arms of h = 1.5 mm, width b = 1 mm, a
// starter crack on the mid plane up to a0 = 30 mm, 0.5 mm Q2 cells, the
// two mid plies DE with the bilinear law at its IM7/8552 defaults, simply
// supported at the bottom corners, a point load on top at mid-span) under
// load-point control (0.1 mm per step), and the same beam under
// crack-opening control, each until 48.5 mm^2 of the interface has failed
// (the crack 3.5 mm short of the load point).
//
// Beam theory (Euler-Bernoulli arms, Timoshenko shear with the factor 6/5,
// the crack-tip rotation correction of Wang and Williams, a_e = a + 0.42
// chi h with chi = sqrt(E11 / (11 G13) (3 - 2 (Gamma / (1 + Gamma))^2)),
// Gamma = 1.18 sqrt(E11 E22) / G13):
//   compliance C = (3 a_e^3 + 2 L^3) / (8 E' b h^3) + 3 L / (10 G13 b h),
//   G_II = 9 P^2 a_e^2 / (16 E' b^2 h^3), so once the crack grows
//   P(a) = 4 b / (3 a_e) sqrt(E' h^3 G_IIc),
// with E' = E11 / (1 - nu12^2 E22 / E11) the plane strain modulus along
// the fibres and a the failed length (failed area / b); the beam and its
// theory are in tests/notched_beam.h. With a0 / L = 0.6
// < 0.7 the growth is unstable under displacement control: the curve snaps
// back.
//
// Checks:
//  - the elastic stiffness of the load point against C (2 %);
//  - the peak under load-point control against the one under crack-opening
//    control (1 %) and against P(a0) (3 %: the process zone);
//  - after the peak, the mean load over rows with failed areas within
//    1.5 mm^2 of 34, 38, 42 and 46 mm^2: load-point against crack-opening
//    control (2 %) and against P(a) (3 %);
//  - load-point control follows the snap-back (the load point moves back
//    after the peak), never reports the same state twice in a row, ends
//    each step less than one step past its nominal load point
//    displacement, and its load point displacement is the probe's
//    deflection at the load (1e-9 mm).
#include "../notched_beam.h"

using namespace plyfrac_tests;
using namespace plyfrac_tests::notched_beam;

namespace
{
  /// prm/enf.prm with a probe at the load, and @p solver appended.
  std::string
  enf_text(const std::string &solver = "")
  {
    return shipped_prm("enf.prm") +
           "subsection Output\n  set Probe points = 50, 3\nend\n" + solver;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Each run stops at 48.5 mm^2 failed, 3.5 mm short of the load point.
  const auto by_load_point = run_until(enf_text(), 48.5);
  const auto by_opening =
    run_until(enf_text("subsection Solver\n  set End time = 40\n"
                       "  subsection Static\n    set Load steps = 80\n"
                       "    set Path following = crack opening\n  end\n"
                       "end\n"),
              48.5);

  const double peak = peak_load(by_load_point);
  std::cout << std::setprecision(4) << "# ENF: peak " << peak
            << " N under load-point control, " << peak_load(by_opening)
            << " N under crack-opening control" << std::endl;

  const auto &first = by_load_point.at(1);
  check_relative("elastic stiffness of the load point (N/mm)",
                 load(first) / first.load_point_displacement,
                 1. / enf_compliance(a0),
                 0.02,
                 3);
  check_relative("peak (N), load point against crack-opening control",
                 peak,
                 peak_load(by_opening),
                 0.01,
                 3);
  check_relative(
    "peak (N) against beam theory", peak, growth_load(a0, 0.), 0.03, 3);
  for (const double area : {34., 38., 42., 46.})
    {
      const std::string at = "mean load (N) near " +
                             std::to_string(static_cast<int>(area)) + " mm^2";
      const double P = mean_load_near(by_load_point, area);
      check_relative(at + ", load point against crack-opening control",
                     P,
                     mean_load_near(by_opening, area),
                     0.02,
                     3);
      check_relative(
        at + " against beam theory", P, growth_load(area / b, 0.), 0.03, 3);
    }

  check_load_point_path(by_load_point, 0.1, true);
  double worst_probe = 0.;
  for (const auto &r : by_load_point)
    worst_probe =
      std::max(worst_probe,
               std::abs(r.load_point_displacement + r.probes.at(0)[1]));
  check("load-point control: the load point displacement is the deflection "
        "under the load (1e-9 mm)",
        worst_probe < 1e-9);
  return failures();
}
