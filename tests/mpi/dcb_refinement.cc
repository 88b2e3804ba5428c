// Face histories through refinement (issue 4, item 1), on 1 and 2 ranks
// (p4est repartitions after each refinement, so faces and their cells move
// between the ranks; the same cells are split on both, and the last states
// differ in the third digit, where path following lands the last
// increments of the saw-toothed propagation): the small IM7/8552
// DCB of mpi/dcb (two 1 mm arms, a0 = 12 mm, Q2 DG cells of 0.25 x 0.5 mm,
// bilinear law, crack-opening path following to 0.9 mm of opening in 45
// steps), its arms now Hoffman plies with the T300/1034-C strengths, so
// that the cells whose failure index passes 0.1 are split, every 2 steps,
// once: the arms' cells at the crack tip, where the interlaminar faces are
// softening, failed or precracked. The faces' states move with
// FaceHistoryTransfer (the nearest old point of the face plane).
// Checks:
//  - the mesh was refined while the crack grew (more cells at the end);
//  - the delaminated area never decreases from one converged state to the
//    next, refinements included (no state lost or healed; to 1e-9 mm^2);
//  - the peak load is within 2 % of the same DCB refined once everywhere
//    from the start (1920 cells, Finite elements/Refined plies = 0, 1:
//    4.648 N, measured with build/plyfrac; the unrefined mesh peaks at 4.51
//    N, modified beam theory gives 4.49 N);
//  - the dissipated energy equals G_c b times the crack advance from the
//    compliance within 2 % (as in mpi/dcb).
#include <cmath>

#include "../tests.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        text =
    small_dcb_text(0.45, 45) +
    "subsection Materials\n  subsection IM7-8552\n"
    "    set Model = Hoffman\n    set Softening model = seed\n  end\nend\n"
    "subsection Solver\n  subsection Refinement\n"
    "    set Failure index threshold = 0.1\n    set Interval = 2\n"
    "    set Levels = 1\n  end\nend\n";
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();
  const unsigned int initial_cells =
    model.triangulation.n_global_active_cells();
  Recorder<2> recorder(true);
  const auto  summary = solver::run_static(model, recorder);

  const double E11 = 171420., H = 1., b = 1., a0 = 12., Gc = 0.277;
  const double EI = E11 * b * H * H * H / 12., chiH = 2.0216 * H;
  double       peak = 0., largest_drop = 0., area = 0.;
  for (const auto &r : recorder.reports)
    {
      peak         = std::max(peak, r.reactions.at(12)[1]);
      largest_drop = std::max(largest_drop, area - r.delaminated_area);
      area         = r.delaminated_area;
    }
  const auto  &last    = recorder.reports.back();
  const double C       = 2. * last.time / last.reactions.at(12)[1];
  const double advance = std::cbrt(1.5 * EI * C) - chiH - a0;

  if (plyfrac_tests::root())
    std::cout << "# DCB with refinement at the crack tip: " << summary.steps
              << " load steps, " << initial_cells << " -> "
              << model.triangulation.n_global_active_cells() << " cells"
              << std::endl;
  check("cells were split during the run",
        model.triangulation.n_global_active_cells() > initial_cells);
  check_range("largest decrease of the delaminated area between two "
              "converged states (mm^2)",
              largest_drop,
              0.,
              1e-9,
              2);
  check_relative(
    "peak load against the uniformly refined mesh (N)", peak, 4.648, 0.02, 3);
  check_relative("dissipated energy = G_c b x crack advance (mJ)",
                 last.dissipated_energy,
                 Gc * b * advance,
                 0.02,
                 3);
  return failures();
}
