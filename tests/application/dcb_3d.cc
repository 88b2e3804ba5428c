// A 3-D double cantilever beam through delamination growth against
// modified beam theory (issue 20: a 3-D DCB of moderate size that runs
// through propagation with the fast static solver).
//
// The small IM7/8552 DCB of mpi/dcb as a solid: two 1 mm arms (0/0), 30
// mm long, 1 mm wide, one Q2 DG cell per arm through the thickness, 120
// along the length (0.25 mm) and one across the width; a symmetry plane
// at y = 0 (the model is half of a 2 mm wide beam: forces are per 1 mm
// of width); starter crack a0 = 12 mm; the extrinsic bilinear law (G_Ic
// = 0.277 N/mm, N = 62.3 MPa); the arm ends pulled apart along z to 0.9
// mm in 45 load steps under crack-opening path following, with MUMPS,
// Factorisation reuse = 8 and Target Newton iterations = 4.
//
// Modified beam theory (I = b H^3 / 12, chi = 2.0216 from E11, E22, G13,
// H the arm thickness): elastic P = 3 E11 I delta / (2 (a0 + chi H)^3);
// propagation P = sqrt(G_c b E11 I) / (a + chi H), delta = 2 P (a + chi
// H)^3 / (3 E11 I), peak P_c = 4.486 N at a0; the crack length from the
// compliance C = delta / P: a + chi H = (3 E11 I C / 2)^(1/3).
// Checks: the elastic stiffness at about 0.2 mm (4 %: the beam theory's
// accuracy at a0 / H = 12 with the root rotation on one cell through the
// arm; 2.8 % above it here, 1.4 % in the 2-D test with two cells); the
// peak (3 %); the dissipated energy against G_c b times the crack advance
// from the compliance (2 %); the mean load on the propagation branch
// (delta > 0.75 mm) against beam theory at the same opening (5 %); and
// the failed interface area beyond the starter crack against the crack
// advance times the width (within 1.5 mm^2: the process zone, about 1
// mm long, has not failed yet).
#include <cmath>

#include "../dcb_beam_theory.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  const std::string dcb_text =
    "set Dimension = 3\n"
    "subsection Geometry\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 1\n  set Ply materials = IM7-8552\n"
    "  set Cells per ply = 1\n  set Width = 1\n  set Cells along width = 1\n"
    "  set End faces by ply = true\n"
    "  subsection Laminate\n    set Length = 30\n"
    "    set Cells along length = 120\n  end\nend\n" +
    im7_8552_text() +
    "subsection Finite elements\n  set Degree = 2\nend\n"
    "subsection Discrete elements\n  set Region = all\n"
    "  subsection Interlaminar\n    set Law = bilinear\n"
    "    set Initial crack min = 0, -1, 0.9\n"
    "    set Initial crack max = 12, 2, 1.1\n  end\nend\n"
    // Thickness along z in 3-D; boundary 2 is y = 0.
    "subsection Boundary conditions\n  set Symmetry = 11:x, 13:x, 2:y\n"
    "  set Prescribed displacement = 10:z:-1:t; 12:z:1:t\nend\n"
    "subsection Solver\n  set Type = static\n  set End time = 0.45\n"
    "  subsection Static\n    set Load steps = 45\n"
    "    set Max Newton iterations = 30\n"
    "    set Linear solver = direct\n"
    "    set Direct solver package = Amesos_Mumps\n"
    "    set Factorisation reuse = 8\n"
    "    set Target Newton iterations = 4\n"
    "    set Path following = crack opening\n  end\nend\n";
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  solver::SolidModel<3> model(model_from_text<3>(dcb_text), MPI_COMM_WORLD);
  model.setup();
  Recorder<3> recorder(true);
  const auto  summary = solver::run_static(model, recorder);

  using namespace dcb_beam_theory;
  const auto c = reduce<3>(
    recorder.reports,
    // Each arm end moves by 1 mm along z at t = 1 s.
    [](const solver::StepReport<3> &r) { return 2. * r.time; },
    [](const solver::StepReport<3> &r) { return r.reactions.at(12)[2]; });
  const auto &last = recorder.reports.back();

  if (plyfrac_tests::root())
    std::cout << "# 3-D DCB, IM7/8552, 1 mm arms, a0 = 12 mm: " << summary.steps
              << " load steps" << std::endl;
  check_curve(c, last.dissipated_energy, 0.04, 3);
  check_range("failed area beyond the starter crack less advance x width "
              "(mm^2)",
              last.delaminated_area - a0 * b - c.advance * b,
              -1.5,
              1.5,
              2);
  return failures();
}
