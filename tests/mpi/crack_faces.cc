// 1 and 2 ranks open the same faces (issue 4, item 10): the 45 degree
// flawed plate of application/crack_faces (tests/crack_plate.h), an
// asymmetric case (fibres at 45 degrees, one crack band from the flaw,
// explicit dynamics with softening, crack faces opening and brittle
// interlaminar faces around the flaw). Printed, and compared between the
// two rank counts by the expected output: the number of opened crack
// faces, a checksum of their positions (the sum over them of i + 1000 j
// for the centre at (i, j) half-cells), the number of failed interlaminar
// points, and the peak grip force (N, 4 digits).
#include "../crack_plate.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  write_plate_mesh("plate.msh");
  solver::SolidModel<3> model(model_from_text<3>(plate_text("45")),
                              MPI_COMM_WORLD);
  const double          peak = run_plate(model);

  // Local sums over the locally owned faces, then over the ranks.
  std::map<std::pair<unsigned int, unsigned int>, dealii::Point<3>> centres;
  std::map<std::pair<unsigned int, unsigned int>, double>           areas;
  double failed_interlaminar = 0.;
  for (const auto &p : model.interface_points())
    if (p.crack)
      {
        centres[{p.cell, p.face}] += p.area * p.location;
        areas[{p.cell, p.face}] += p.area;
      }
    else if (p.state.failed())
      failed_interlaminar += 1.;
  double opened = 0., checksum = 0.;
  for (const auto &c : centres)
    {
      const dealii::Point<3> x = c.second / areas[c.first];
      opened += 1.;
      checksum += std::lround(x[0] * 2. * n_cells / 10.) +
                  1000. * std::lround(x[1] * 2. * n_cells / 10.);
    }
  opened   = dealii::Utilities::MPI::sum(opened, MPI_COMM_WORLD);
  checksum = dealii::Utilities::MPI::sum(checksum, MPI_COMM_WORLD);
  failed_interlaminar =
    dealii::Utilities::MPI::sum(failed_interlaminar, MPI_COMM_WORLD);
  if (plyfrac_tests::root())
    std::cout << std::setprecision(4) << "opened crack faces: " << opened
              << "\nchecksum of their positions: " << std::setprecision(12)
              << checksum
              << "\nfailed interlaminar points: " << failed_interlaminar
              << "\npeak grip force (N): " << std::setprecision(4) << peak
              << std::endl;
  check("some crack faces opened", opened > 0.);
  return failures();
}
