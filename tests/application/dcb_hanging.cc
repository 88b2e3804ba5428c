// DCB with its two arms one refinement level apart (issue 4, items 4 and
// 10): the small IM7/8552 DCB of mpi/dcb (1 mm arms, 30 mm long, a0 = 12
// mm, Q2 DG cells of 0.25 x 0.5 mm, bilinear law, crack-opening path
// following), once with matching arms and once with the lower arm's cells
// split once more (Finite elements/Refined plies = 0: 0.125 x 0.25 mm).
// The interlaminar faces are then hanging faces: each coarse face of the
// upper arm meets two fine faces of the lower one, and the law's points
// sit on the fine side. Both runs are opened to 0.7 mm, past the peak
// (beam theory: P_c = 4.486 N at 0.58 mm).
// Check: the peak load of the refined run within 2 % of the matching one
// (issue 4, item 10); both within 3 % of beam theory's P_c.
#include <cmath>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  double
  peak_load(const std::string &refined_plies)
  {
    const std::string     text = small_dcb_text(0.35, 35, refined_plies);
    solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    solver::run_static(model, recorder);
    double peak = 0.;
    for (const auto &r : recorder.reports)
      peak = std::max(peak, r.reactions.at(12)[1]);
    return peak;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double E11 = 171420., H = 1., b = 1., a0 = 12., Gc = 0.277;
  const double EI = E11 * b * H * H * H / 12., chiH = 2.0216 * H;
  const double P_c      = std::sqrt(Gc * b * EI) / (a0 + chiH);
  const double matching = peak_load("");
  const double refined  = peak_load("0");
  check_relative(
    "matching arms: peak (N) vs beam theory", matching, P_c, 0.03, 3);
  check_relative("arms one level apart: peak (N) vs matching arms",
                 refined,
                 matching,
                 0.02,
                 3);
  check_relative(
    "arms one level apart: peak (N) vs beam theory", refined, P_c, 0.03, 3);
  return failures();
}
