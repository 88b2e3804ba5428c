// The rigid impactor on the laminated plate (issue 24, item 5), run as
// shipped: prm/plate_impactor.prm (a quarter of the 100 x 100 x 2 mm
// [0/90]s T300/1034-C plate, a steel sphere of radius 5 mm at 20 m/s
// carrying a quarter of its mass, 1.0275e-6 t, 10 us of explicit
// dynamics) with every Contact entry at its default, read back from the
// statistics.csv the run writes (fields off).
// Checked:
//  - the contact force is smooth: from the first step in contact to the
//    end of the run (the sphere is still pressed in, moving down) it never
//    drops to zero (with the former defaults, Penalty factor 3 and no
//    contact damping, it was zero in 234 of the 331 rows after the first
//    contact);
//  - the impulse on the sphere (trapezoidal rule over the rows of
//    impactor_force_z_N up to the last row but one) equals its momentum
//    change m (v_end - v_0) there, v_end by central differences of its
//    positions (impactor_z_mm), within 1 %;
//  - the energy balance error stays below 1 % of the sphere's initial
//    kinetic energy;
//  - every row of statistics.csv has the header's number of fields.
#include <algorithm>
#include <cmath>

#include "../shipped_prm.h"
#include "../statistics_file.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double          mass = 1.0275e-6, v0 = -20000.; // t, mm/s: the prm's
  solver::SolidModel<3> model(
    model_from_text<3>(shipped_prm("plate_impactor.prm")), MPI_COMM_WORLD);
  model.setup();
  const StatisticsTable table = run_with_statistics(model);
  if (!root())
    return failures();

  const auto   t     = table.column("time_s");
  const auto   F     = table.column("impactor_force_z_N");
  const auto   z     = table.column("impactor_z_mm");
  const auto   n     = t.size();
  unsigned int first = 0;
  while (first < n && !(F[first] > 0.))
    ++first;
  unsigned int zero_rows = 0;
  double       peak = 0., smallest = 1e300, largest_jump = 0., impulse = 0.;
  for (unsigned int k = first; k < n; ++k)
    {
      if (!(F[k] > 0.))
        ++zero_rows;
      peak     = std::max(peak, F[k]);
      smallest = std::min(smallest, F[k]);
      if (k > first)
        largest_jump = std::max(largest_jump, std::abs(F[k] - F[k - 1]));
    }
  // Up to the last row but one, where the positions around it give the
  // velocity by central differences.
  for (unsigned int k = 0; k + 2 < n; ++k)
    impulse += 0.5 * (F[k] + F[k + 1]) * (t[k + 1] - t[k]);
  const double v_end          = (z[n - 1] - z[n - 3]) / (t[n - 1] - t[n - 3]);
  const double initial_energy = 0.5 * mass * v0 * v0;
  double       energy_error   = 0.;
  for (const double e : table.column("energy_error_mJ"))
    energy_error = std::max(energy_error, std::abs(e));

  std::cout << "# prm/plate_impactor.prm as shipped: " << n << " rows to "
            << t.back() << " s, first contact in row " << first
            << "; force after it from " << std::setprecision(3) << smallest
            << " to " << peak << " N, largest change between rows "
            << largest_jump << " N; sphere at " << v_end << " mm/s at the end"
            << std::endl;
  check("the run reaches contact and ends with the sphere moving down",
        first < n && v_end < 0.);
  check("the contact force never drops to zero after the first contact "
        "(rows at zero: " +
          std::to_string(zero_rows) + ")",
        zero_rows == 0);
  check_relative("impulse on the sphere (N s; m (v_end - v_0))",
                 impulse,
                 mass * (v_end - v0),
                 0.01,
                 4);
  check_range("largest |energy balance error| / initial kinetic energy",
              energy_error / initial_energy,
              0.,
              0.01,
              2);
  check_statistics_rows(table);
  return failures();
}
