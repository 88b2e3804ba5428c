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
#include <cmath>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  template <int dim>
  struct History
  {
    std::vector<std::vector<double>> residuals;
    double                           peak = 0., tolerance = 0.;
    solver::StaticSummary            summary;
  };

  template <int dim>
  History<dim>
  run(const std::string &text, const unsigned int load_component)
  {
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<dim> recorder(true);
    History<dim>  history;
    history.summary = solver::run_static(model, recorder);
    for (const auto &r : recorder.reports)
      {
        history.residuals.push_back(r.newton_residuals);
        for (const auto &[id, force] : r.reactions)
          history.peak =
            std::max(history.peak, std::abs(force[load_component]));
      }
    return history;
  }

  /// The 3-D DCB (see the top of the file) with @p package.
  std::string
  dcb_3d_text(const std::string &package)
  {
    return "set Dimension = 3\n"
           "subsection Geometry\n  set Stacking sequence = 0/0\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
           "  set Width = 2\n  set Cells along width = 2\n"
           "  set End faces by ply = true\n"
           "  subsection Laminate\n    set Length = 20\n"
           "    set Cells along length = 40\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n"
           "    set Initial crack min = -1, -1, 0.9\n"
           "    set Initial crack max = 8, 3, 1.1\n  end\nend\n"
           "subsection Boundary conditions\n  set Symmetry = 11:x, 13:x, 2:y\n"
           "  set Prescribed displacement = 10:z:-1:t; 12:z:1:t\nend\n"
           "subsection Solver\n  set Type = static\n  set End time = 0.6\n"
           "  subsection Static\n    set Load steps = 24\n"
           "    set Max Newton iterations = 30\n"
           "    set Linear solver = direct\n"
           "    set Direct solver package = " +
           package + "\n    set Path following = crack opening\n  end\nend\n";
  }

  template <int dim>
  void
  compare(const std::string  &name,
          const History<dim> &klu,
          const History<dim> &mumps,
          const double        tolerance)
  {
    bool         same_counts = klu.residuals.size() == mumps.residuals.size();
    double       worst       = 0.;
    unsigned int iterations  = 0;
    for (unsigned int k = 0; same_counts && k < klu.residuals.size(); ++k)
      {
        same_counts = klu.residuals[k].size() == mumps.residuals[k].size();
        for (unsigned int i = 0; same_counts && i < klu.residuals[k].size();
             ++i)
          {
            const double a = klu.residuals[k][i], b = mumps.residuals[k][i];
            worst = std::max(worst,
                             std::abs(a - b) /
                               std::max(tolerance, 1e-6 * std::abs(a)));
            ++iterations;
          }
      }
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
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    const std::string base = small_dcb_text(0.33, 33);
    const auto        with = [&base](const std::string &package) {
      std::string       text   = base;
      const std::string anchor = "    set Linear solver = direct\n";
      text.replace(text.find(anchor),
                   anchor.size(),
                   anchor + "    set Direct solver package = " + package +
                     "\n");
      return text;
    };
    const auto klu   = run<2>(with("Amesos_Klu"), 1);
    const auto mumps = run<2>(with("Amesos_Mumps"), 1);
    compare<2>("2-D IM7/8552 DCB", klu, mumps, 1e-6);
  }
  {
    const auto klu   = run<3>(dcb_3d_text("Amesos_Klu"), 2);
    const auto mumps = run<3>(dcb_3d_text("Amesos_Mumps"), 2);
    compare<3>("3-D T300/1034-C DCB", klu, mumps, 1e-6);
  }
  return failures();
}
