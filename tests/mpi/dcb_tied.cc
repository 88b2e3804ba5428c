// Independently meshed DCB arms tied by the search (issue 5, item 2): the
// small IM7/8552 DCB of mpi/dcb with its two arms given as two meshes that
// share no nodes. The lower arm has 120 x 2 Q2 cells (0.25 mm along the
// arm), the upper one 69 x 2 (0.435 mm, 1.74 times longer); along the
// interface their vertices meet only at x = 0, 10, 20 and 30 mm. The
// lower arm's top (the finer surface) is tied to the upper arm's bottom
// (Contact/Tied surfaces = 21:22) and carries the interlaminar law there
// exactly like the shared faces of the single mesh (starter crack 12 mm).
//
// Both models run to 0.66 mm of opening (past the peak at about 0.58 mm)
// with crack-opening path following, as mpi/dcb. Checked:
//  - every Gauss point of the lower arm's top is tied (120 faces x 3);
//  - the elastic stiffness of the tied model equals the single mesh's
//    within 1 % (the tie transmits the shear of the bonded part);
//  - the peak load of the tied model equals the single mesh's within 3 %
//    (the tolerance), and both the beam theory's P_c within 3 %;
//  - the tied model dissipates energy once the crack grows (> 0).
// On 1 and 2 ranks (on 2 ranks the arms' partners lie on the other rank).
#include <cmath>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

namespace
{
  struct DcbResult
  {
    double        stiffness = 0., peak = 0., dissipated = 0.;
    std::uint64_t tied = 0, remote = 0;
  };

  DcbResult
  run(const std::string &text)
  {
    solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    DcbResult   result;
    result.remote = model.n_remote_tied_points();
    solver::run_static(model, recorder);
    double delta_elastic = 0.;
    for (const auto &r : recorder.reports)
      {
        const double delta = 2. * r.time, P = r.reactions.at(12)[1];
        if (delta <= 0.2 + 1e-9 && delta > delta_elastic)
          {
            delta_elastic    = delta;
            result.stiffness = P / delta;
          }
        result.peak = std::max(result.peak, P);
      }
    result.dissipated = recorder.reports.back().dissipated_energy;
    result.tied       = recorder.reports.back().tied_points;
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                             end_time = 0.33;
  const unsigned int                       steps    = 33;
  const DcbResult shared = run(small_dcb_text(end_time, steps));

  write_blocks_mesh("dcb_tied.msh",
                    {{0., 0., 30., 1., 120, 2, 1, 10, 11, 0, 21},
                     {0., 1., 30., 1., 69, 2, 2, 12, 13, 22, 0}});
  const std::string geometry =
    "subsection Geometry\n  set Type = gmsh\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 1\n  set Ply materials = IM7-8552\n"
    "  set Width = 1\n"
    "  subsection Gmsh\n    set Mesh file = dcb_tied.msh\n"
    "    set Ply physical groups = 1, 2\n  end\nend\n"
    "subsection Contact\n  set Tied surfaces = 21:22\nend\n";
  const DcbResult tied = run(small_dcb_text(end_time, steps, "", geometry));

  const double E11 = 171420., H = 1., b = 1., a0 = 12., Gc = 0.277;
  const double EI = E11 * b * H * H * H / 12., chiH = 2.0216 * H;
  const double Pc = std::sqrt(Gc * b * EI) / (a0 + chiH);
  check("every Gauss point of the finer arm's top tied (" +
          std::to_string(tied.tied) + ")",
        tied.tied == 120 * 3);
  // On 2 ranks the partner halves mostly lie on the other rank (the lower
  // arm's cells come first in the partition).
  const bool one_rank =
    dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1;
  check(std::string("tied points with the partner cell on another rank: ") +
          (one_rank ? "none on 1 rank" : "some on 2 ranks"),
        one_rank == (tied.remote == 0));
  check_relative("tied elastic stiffness (N/mm; reference: the single mesh)",
                 tied.stiffness,
                 shared.stiffness,
                 0.01,
                 4);
  check_relative("tied peak load (N; reference: the single mesh)",
                 tied.peak,
                 shared.peak,
                 0.03,
                 4);
  check_relative("single-mesh peak load (N; reference: beam theory P_c)",
                 shared.peak,
                 Pc,
                 0.03,
                 4);
  check_relative(
    "tied peak load (N; reference: beam theory P_c)", tied.peak, Pc, 0.03, 4);
  check_range(
    "tied model: dissipated energy (mJ)", tied.dissipated, 1e-3, 1., 2);
  return failures();
}
