// The direct solvers of Solver/Static/Direct solver package (issue 20,
// item 2): MUMPS (Amesos_Mumps) against KLU (Amesos_Klu) on the same
// static runs, each kept factorised across the tangents of one sparsity
// pattern (solver::DirectFactorisation: one symbolic factorisation per
// pattern, one numeric per tangent).
//
// Runs:
//  - the small IM7/8552 DCB of tests.h (2-D plane strain, Q2 DG, bilinear
//    law, crack-opening path following) to an opening of 0.66 mm, past
//    the peak;
//  - a 3-D DCB of two 1 mm T300/1034-C plies (20 x 2 mm, Q1, 40 x 2 cells
//    per ply, every cell a DE, bilinear law, starter crack 8 mm) opened by
//    crack-opening path following to 1.2 mm.
// Checked, for each run, on 1 and 2 ranks:
//  - the same Newton history: the same number of load increments and of
//    Newton iterations in every one, and every residual the same within
//    the Newton tolerance of its step (or 1e-6 of itself, whichever is
//    larger): the two factorisations solve the same systems;
//  - the same peak load within 1e-8;
//  - one symbolic factorisation for the whole run (the pattern does not
//    change), and per Newton iteration (also in the increments that path
//    following undoes and redoes, which the summary's Newton count leaves
//    out) a numeric one, or none where the tangent has the values of the
//    last factorisation to the bit (the elastic steps before the crack
//    grows: there must be some), the same numbers for both.
// Factorisation reuse (Solver/Static/Factorisation reuse = 8): MUMPS run
// again keeping its factorisation as the preconditioner of GMRES on the
// later tangents. Checked against the MUMPS run that factorises every
// tangent: the same Newton history (as above) and peak within 1e-8; some
// solves went through GMRES, with fewer numeric factorisations.
#include <cmath>

#include "../newton_history.h"
#include "../t300_dcb_3d.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  template <int dim>
  void
  compare(const std::string        &name,
          const NewtonHistory<dim> &klu,
          const NewtonHistory<dim> &mumps,
          const double              tolerance)
  {
    const auto [same_counts, worst] =
      residual_difference<dim>(klu, mumps, tolerance);
    if (root())
      for (const auto *h : {&klu, &mumps})
        std::cout << name << (h == &klu ? ", KLU: " : ", MUMPS: ")
                  << h->residuals.size() << " reports, "
                  << h->summary.increments << " increments, "
                  << h->summary.newton_iterations << " Newton iterations, "
                  << h->summary.symbolic_factorisations << " symbolic and "
                  << h->summary.numeric_factorisations
                  << " numeric factorisations, "
                  << h->summary.reused_factorisations << " tangents unchanged"
                  << std::endl;
    check(name + ": MUMPS takes the same increments and Newton iterations "
                 "as KLU",
          same_counts &&
            klu.summary.newton_iterations == mumps.summary.newton_iterations &&
            klu.summary.increments == mumps.summary.increments);
    check(name + ": every Newton residual the same within the tolerance",
          same_counts && worst <= 1.);
    check_relative(name + ": peak reaction (N), MUMPS against KLU",
                   mumps.peak,
                   klu.peak,
                   1e-8);
    for (const auto *h : {&klu, &mumps})
      check(name + (h == &klu ? ", KLU" : ", MUMPS") +
              ": one symbolic factorisation for the run; per Newton "
              "iteration (those of undone increments included) a numeric "
              "one, or the last one again where the tangent is unchanged "
              "(the elastic steps before the crack grows)",
            h->summary.symbolic_factorisations == 1 &&
              h->summary.numeric_factorisations +
                  h->summary.reused_factorisations >=
                h->summary.newton_iterations &&
              h->summary.reused_factorisations > 0 &&
              h->summary.newton_iterations > h->summary.steps);
    check(name + ": as many numeric factorisations with MUMPS as with KLU",
          klu.summary.numeric_factorisations ==
              mumps.summary.numeric_factorisations &&
            klu.summary.reused_factorisations ==
              mumps.summary.reused_factorisations);
  }

  /// The MUMPS run @p reused (Factorisation reuse = @p allowance) against
  /// @p exact, the one that factorises every tangent.
  template <int dim>
  void
  compare_reuse(const std::string        &name,
                const NewtonHistory<dim> &exact,
                const NewtonHistory<dim> &reused,
                const unsigned int        allowance,
                const double              tolerance)
  {
    const auto [same_counts, worst] =
      residual_difference<dim>(exact, reused, tolerance);
    const solver::StaticSummary &s = reused.summary;
    // The counts of factorisations and GMRES iterations are not printed:
    // which tangent crosses the allowance first depends on round-off, and
    // it differs between 1 and 2 ranks (in the 3-D DCB, 397 and 396
    // solves through GMRES).
    check(name + ": reusing the factorisation takes the same increments and "
                 "Newton iterations",
          same_counts &&
            exact.summary.newton_iterations == s.newton_iterations &&
            exact.summary.increments == s.increments);
    check(name + ": every Newton residual the same within the tolerance "
                 "with the factorisation reused",
          same_counts && worst <= 1.);
    check_relative(name + ": peak reaction (N), factorisation reused "
                          "against factorised every tangent",
                   reused.peak,
                   exact.peak,
                   1e-8);
    check(name + ": some solves by GMRES on the kept factorisation, and "
                 "fewer numeric factorisations",
          s.preconditioned_solves > 0 &&
            s.numeric_factorisations < exact.summary.numeric_factorisations);
  }

  /// @p text with the direct solver package @p package and Factorisation
  /// reuse = @p reuse.
  std::string
  with_solver(std::string        text,
              const std::string &package,
              const unsigned int reuse)
  {
    const std::string anchor = "    set Linear solver = direct\n";
    const auto        at     = text.find(anchor);
    if (at == std::string::npos)
      throw std::runtime_error("test input without a direct solver");
    text.replace(at,
                 anchor.size(),
                 anchor + "    set Direct solver package = " + package +
                   "\n    set Factorisation reuse = " + std::to_string(reuse) +
                   "\n");
    return text;
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  constexpr unsigned int                   allowance = 8;
  {
    const std::string base = small_dcb_text(0.33, 33);
    const auto        klu =
      run_newton_history<2>(with_solver(base, "Amesos_Klu", 0), 1);
    const auto mumps =
      run_newton_history<2>(with_solver(base, "Amesos_Mumps", 0), 1);
    const auto reused =
      run_newton_history<2>(with_solver(base, "Amesos_Mumps", allowance), 1);
    compare<2>("2-D IM7/8552 DCB", klu, mumps, 1e-6);
    compare_reuse<2>("2-D IM7/8552 DCB", mumps, reused, allowance, 1e-6);
  }
  {
    const std::string base = t300_dcb_3d_text();
    const auto        klu =
      run_newton_history<3>(with_solver(base, "Amesos_Klu", 0), 2);
    const auto mumps =
      run_newton_history<3>(with_solver(base, "Amesos_Mumps", 0), 2);
    const auto reused =
      run_newton_history<3>(with_solver(base, "Amesos_Mumps", allowance), 2);
    compare<3>("3-D T300/1034-C DCB", klu, mumps, 1e-6);
    compare_reuse<3>("3-D T300/1034-C DCB", mumps, reused, allowance, 1e-6);
  }
  return failures();
}
