// Issue 6, item 5: the bend on 1 and 2 ranks (the same output). The
// coarse 120 degree bend of tests.h (24 x 3 Q2 DG cells, the whole bend
// DE, bilinear interlaminar law, Hoffman plies with softening) under
// load-point control to 0.9 mm in 45 steps: through the peak, where the
// 90 degree ply cracks next to the base, into the snap-back. On 2 ranks
// the material corrections of the DE face fluxes of ghost cells come from
// their owners. The peak is printed with four digits and the set of
// damaged interfaces with six, so the two outputs agree only if the ranks
// do; the last increment ends near 0.9 mm a little differently on 1 and 2
// ranks (round-off along the snap-backs), so the end state has three.
//
// The set of interlaminar points past onset at the end (their number and
// the sum of their polar angles) is printed too.
//
// Checks: the peak lies within 5 % of application/explicit_quasi_static's
// implicit peak of this model (407 N); after the peak the load falls below
// 70 % of it; 99 % of the crack area (softening points weighted by their
// fracture indicator) lies in the 90 degree ply.
#include <cmath>

#include "../tests.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  solver::SolidModel<2>                    model(
    model_from_text<2>(coarse_bend_text(
      "  set Type = static\n  subsection Static\n"
                         "    set Load steps = 45\n    set Linear solver = direct\n"
                         "    set Path following = load point\n"
                         "    set Load point displacement = 0.9\n  end\n")),
    MPI_COMM_WORLD);
  model.setup();
  Recorder<2>       recorder(true);
  const std::string stop       = run_static_until_stop(model, recorder);
  double            peak       = 0.;
  unsigned int      peak_index = 0;
  for (unsigned int k = 0; k < recorder.reports.size(); ++k)
    if (-recorder.reports[k].applied_load[1] > peak)
      {
        peak       = -recorder.reports[k].applied_load[1];
        peak_index = k;
      }
  const auto &last = recorder.reports.back();

  // Fracture points of all ranks: crack area weighted by the fracture
  // indicator, and the part in the 90 degree ply.
  double total = 0., located = 0.;
  for (const auto &p : model.fracture_points())
    {
      total += p.area * p.fracture_indicator;
      if (p.ply == 1)
        located += p.area * p.fracture_indicator;
    }
  total   = dealii::Utilities::MPI::sum(total, MPI_COMM_WORLD);
  located = dealii::Utilities::MPI::sum(located, MPI_COMM_WORLD);

  // The damaged interlaminar faces: how many points passed onset
  // (softening or failed) and where (the sum of their polar angles,
  // degrees, as a fingerprint of the set).
  double failed = 0., angles = 0.;
  for (const auto &p : model.interface_points())
    if (p.state.status != interface::InterfaceStatus::bonded)
      {
        failed += 1.;
        angles += std::atan2(p.location[1], p.location[0]) * 180. / M_PI;
      }
  failed = dealii::Utilities::MPI::sum(failed, MPI_COMM_WORLD);
  angles = dealii::Utilities::MPI::sum(angles, MPI_COMM_WORLD);

  if (root())
    std::cout << std::setprecision(4) << "# coarse bend: peak " << peak
              << " N at "
              << recorder.reports[peak_index].load_point_displacement << " mm"
              << std::endl
              // The last increment ends near 0.9 mm, a little differently
              // on 1 and 2 ranks (round-off along the snap-backs): three
              // digits.
              << std::setprecision(3) << "# at about 0.9 mm the load is "
              << -last.applied_load[1] << " N, dissipated "
              << last.dissipated_energy << " mJ, crack area " << total
              << " mm^2" << std::endl;
  if (root())
    std::cout
      << std::setprecision(6) << "# " << failed
      << " interlaminar points past onset, the sum of their polar angles "
      << angles << " deg" << std::endl;
  check("the run reaches its last step", stop.empty());
  check("some interlaminar points passed onset", failed > 0.);
  check_relative("peak load (N)", peak, 407., 0.05, 3);
  check("after the peak the load falls below 70 % of it",
        -last.applied_load[1] < 0.7 * peak);
  check_range("crack area x indicator in the 90 deg ply / all",
              located / total,
              0.99,
              1.,
              3);
  return failures();
}
