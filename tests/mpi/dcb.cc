// Double cantilever beam under displacement control with crack-opening path
// following (issue 4, items 7 and 10; issue 6, items 1 and 5): a small
// IM7/8552 DCB against modified beam theory, on 1 and
// 2 ranks (the same output).
//
// Two 1 mm arms (0/0, plane strain, width 1 mm), 30 mm long, starter
// crack a0 = 12 mm, Q2 DG cells of 0.25 x 0.5 mm, the extrinsic bilinear
// law (G_Ic = 0.277 N/mm, N = 62.3 MPa), the arm ends pulled apart to 0.9
// mm in total in 45 load steps (sparse direct solver). Modified beam theory,
// with I = b H^3 / 12, chi = 2.0216 (from E11, E22, G13) and H the arm
// thickness:
//  - elastic branch: P = 3 E11 I delta / (2 (a0 + chi H)^3);
//  - propagation: P = sqrt(G_c b E11 I) / (a + chi H) and delta =
//    2 P (a + chi H)^3 / (3 E11 I), which peaks at P_c = sqrt(G_c b E11 I)
//    / (a0 + chi H) = 4.486 N;
//  - crack length from the compliance C = delta / P: a + chi H =
//    (3 E11 I C / 2)^(1/3).
// Checks: elastic stiffness at about 0.2 mm (2 %, the beam theory's own
// accuracy at a0 / H = 12); peak P_c (3 %); the dissipated energy equals G_c b
// times the crack advance from the compliance (2 %); the load on the
// propagation branch (delta > 0.75 mm), averaged over the converged
// states, equals the beam theory's at the same opening (5 %; the load
// saws by a few per cent as each quadrature point of the 0.25 mm faces
// lets go).
// The same checks for the run with the fast settings of the static solver
// (issue 20): Solver/Static/Target Newton iterations = 4 (the increments
// of a snap-back grow while Newton converges in fewer iterations) and
// Factorisation reuse = 8 with MUMPS. It must take fewer increments than
// the default run.
#include <cmath>

#include "../dcb_beam_theory.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// Run @p text and check it against beam theory; @p name heads the
  /// output.
  solver::StaticSummary
  check_dcb(const std::string &name, const std::string &text)
  {
    solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    const auto  summary = solver::run_static(model, recorder);

    using namespace dcb_beam_theory;
    const auto c = reduce<2>(
      recorder.reports,
      // The two arm ends move by 1 mm each at t = 1 s.
      [](const solver::StepReport<2> &r) { return 2. * r.time; },
      [](const solver::StepReport<2> &r) { return r.reactions.at(12)[1]; });
    const auto &last = recorder.reports.back();

    if (plyfrac_tests::root())
      std::cout << "# DCB, IM7/8552, 1 mm arms, a0 = 12 mm, " << name << ": "
                << summary.steps << " load steps in " << summary.increments
                << " increments, " << summary.newton_iterations
                << " Newton iterations" << std::endl;
    check_curve(c, last.dissipated_energy, 0.02, 4);
    return summary;
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        text = small_dcb_text(0.45, 45);
  const auto        plain  = check_dcb("default solver settings", text);
  std::string       fast   = text;
  const std::string anchor = "    set Linear solver = direct\n";
  fast.replace(fast.find(anchor),
               anchor.size(),
               anchor + "    set Direct solver package = Amesos_Mumps\n"
                        "    set Factorisation reuse = 8\n"
                        "    set Target Newton iterations = 4\n");
  const auto quick = check_dcb("Target Newton iterations = 4, Factorisation "
                               "reuse = 8",
                               fast);
  check("the fast settings take fewer increments",
        quick.increments < plain.increments);
  return failures();
}
