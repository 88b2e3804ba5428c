// Mixed-mode bending (issue 24): prm/mmb.prm as shipped, the notched
// IM7/8552 beam of tests/notched_beam.h under the MMB lever's two loads in
// their ratio (mid-span F_m = t down, end load F_e = 0.45 F_m up on the
// upper arm), under load-point control, and the same beam under
// crack-opening control in load steps of 0.25 N (with 0.5 N its peak lies
// 0.9 % above the load-point one: the step in which the zone first opens
// is longer); each run stops once 46.5 mm^2 of the interface has failed
// (30 of them the starter crack).
//
// Beam theory (Reeder and Crews, with the crack-tip corrections of Wang
// and Williams; tests/notched_beam.h): an ENF with P_II = F_m and a DCB
// with P_I = F_e - F_m / 4 = 0.2 F_m, G_I = 12 P_I^2 (a + chi h)^2 / (b^2
// E' h^3), G_II = 9 P_II^2 (a + 0.42 chi h)^2 / (16 b^2 E' h^3); the crack
// grows where G_I + G_II reaches the Benzeggagh-Kenane toughness of the
// mixity G_II / G (0.51 at a0). Elastic: the arm end opens by P_I
// C_DCB(a0), C_DCB = 8 (a + chi h)^3 / (E' b h^3); mid-span deflects by
// C_ENF(a0) F_m less P_I C_DCB / 4 (the DCB part turns the beam about the
// far support).
//
// Checks:
//  - the elastic opening of the arm end and the mid-span deflection per
//    unit F_m against beam theory (2 %);
//  - the peak F_m under load-point against crack-opening control (1 %)
//    and against beam theory (3 %);
//  - after the peak, the mean F_m over rows with failed areas within 1.5
//    mm^2 of 34, 38 and 42 mm^2: load-point against crack-opening control
//    (2 %) and against beam theory (5 %: the mixed-mode process zone);
//  - load-point control never reports the same state twice in a row and
//    ends each step less than one step (0.1 mm) past its nominal load
//    point displacement.
#include "../notched_beam.h"

using namespace plyfrac_tests;
using namespace plyfrac_tests::notched_beam;

namespace
{
  /// P_I / F_m of the shipped loads.
  const double opening_ratio = 0.45 - 0.25;

  std::string
  shipped_text()
  {
    return shipped_prm("mmb.prm") + "subsection Output\n"
                                    "  set Probe points = 0, 3; 50, 3\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                             stop_area = 46.5;
  const auto by_load_point = run_until(shipped_text(), stop_area);
  const auto by_opening =
    run_until(shipped_text() +
                "subsection Solver\n  set End time = 30\n"
                "  subsection Static\n    set Load steps = 120\n"
                "    set Path following = crack opening\n  end\nend\n",
              stop_area);

  const double peak = peak_load(by_load_point);
  std::cout << std::setprecision(4) << "# MMB: peak F_m " << peak
            << " N under load-point control, " << peak_load(by_opening)
            << " N under crack-opening control" << std::endl;

  const auto  &first = by_load_point.at(1);
  const double P_I   = opening_ratio * load(first);
  check_relative("elastic opening of the arm end per unit F_m (mm/N)",
                 first.probes.at(0)[1] / load(first),
                 P_I * dcb_compliance(a0) / load(first),
                 0.02,
                 3);
  check_relative("elastic mid-span deflection per unit F_m (mm/N)",
                 -first.probes.at(1)[1] / load(first),
                 enf_compliance(a0) - opening_ratio * dcb_compliance(a0) / 4.,
                 0.02,
                 3);
  check_relative("peak F_m (N), load point against crack-opening control",
                 peak,
                 peak_load(by_opening),
                 0.01,
                 3);
  check_relative("peak F_m (N) against beam theory",
                 peak,
                 growth_load(a0, opening_ratio),
                 0.03,
                 3);
  for (const double area : {34., 38., 42.})
    {
      const std::string at =
        "mean F_m (N) near " + std::to_string(static_cast<int>(area)) + " mm^2";
      const double P = mean_load_near(by_load_point, area);
      check_relative(at + ", load point against crack-opening control",
                     P,
                     mean_load_near(by_opening, area),
                     0.02,
                     3);
      check_relative(at + " against beam theory",
                     P,
                     growth_load(area / b, opening_ratio),
                     0.05,
                     3);
    }
  check_load_point_path(by_load_point, 0.1, false);
  return failures();
}
