// The two-level preconditioner of Solver/Static/Preconditioner = two-level
// (issue 20, item 3): the continuous Q1 space of the mesh as the coarse
// level (its Galerkin operator solved by MUMPS at these sizes), Chebyshev
// smoothing with the tangent's blocks on the columns of cells across the
// plies.
//
// Runs, on 1 and 2 ranks:
//  - a 3-D cantilever of four 0.25 mm [0/90/0/90] T300/1034-C plies, one
//    Q2 DG cell per ply (aspect ratio 10: 2.5 mm cells), 16 x 2 cells,
//    bilinear interlaminar law (intact), clamped at x = 0 and loaded by 1 N
//    across the plies at x = 40 mm, one load step; solved by GMRES with
//    the two-level preconditioner and by KLU. Checked: the strain energy
//    (mJ) of both within 1e-8, and the GMRES iterations at most 30 (22
//    when written, to the default tolerance 1e-12; plain AMG needs 312 to
//    1e-8 on this tangent, see benchmarks/laminate_solvers.sh);
//  - the 3-D DCB of t300_dcb_3d.h (Q1 DG, crack-opening path following
//    past the peak), and the small 2-D IM7/8552 DCB of tests.h (Q2 DG,
//    plane strain) by GMRES with the two-level preconditioner against KLU:
//    the same
//    increments and Newton iterations, every Newton residual the same
//    within the Newton tolerance (or 1e-6 of itself), the peak within
//    1e-8, and at most 60 (3-D) and 100 (2-D) GMRES iterations per Newton
//    iteration on average (41 and 70 on one rank when written; the coarse
//    space stays continuous across the opened crack). GMRES solves to
//    1e-14 of the residual here: at the default 1e-12 the 2-D DCB took 81
//    Newton iterations where KLU takes 79.
#include <cmath>

#include "../newton_history.h"
#include "../t300_dcb_3d.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// The cantilever of the top of the file, solved by @p solver.
  std::string
  cantilever_text(const std::string &solver)
  {
    return "set Dimension = 3\n"
           "subsection Geometry\n  set Stacking sequence = 0/90/0/90\n"
           "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
           "  set Width = 5\n  set Cells along width = 2\n"
           "  subsection Laminate\n    set Length = 40\n"
           "    set Cells along length = 16\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
           "subsection Boundary conditions\n  set Clamped = 0\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 1\n    set Total force = 0, 0, -1\n"
           "  end\nend\n"
           "subsection Solver\n  set Type = static\n"
           "  subsection Static\n    set Load steps = 1\n" +
           solver + "  end\nend\n";
  }

  const std::string two_level = "    set Linear solver = GMRES\n"
                                "    set Preconditioner = two-level\n";

  /// @p text with the direct solver replaced by GMRES, two-level.
  std::string
  with_two_level(std::string text)
  {
    const std::string anchor = "    set Linear solver = direct\n";
    const auto        at     = text.find(anchor);
    if (at == std::string::npos)
      throw std::runtime_error("test input without a direct solver");
    return text.replace(at,
                        anchor.size(),
                        two_level +
                          "    set Linear solver tolerance = 1e-14\n");
  }

  /// The DCB @p text by GMRES with the two-level preconditioner against
  /// KLU (see the top of the file); at most @p bound GMRES iterations per
  /// Newton iteration on average.
  template <int dim>
  void
  compare_dcb(const std::string &name,
              const std::string &text,
              const unsigned int load_component,
              const unsigned int bound)
  {
    const auto direct = run_newton_history<dim>(text, load_component);
    const auto iterative =
      run_newton_history<dim>(with_two_level(text), load_component);
    const auto [same_counts, worst] =
      residual_difference<dim>(direct, iterative, 1e-6);
    if (root())
      std::cout << name << ": " << iterative.summary.increments
                << " increments, " << iterative.summary.newton_iterations
                << " Newton iterations, " << iterative.summary.n_dofs << " DoFs"
                << std::endl;
    check(name + ": two-level GMRES takes the same increments and Newton "
                 "iterations as KLU",
          same_counts &&
            direct.summary.newton_iterations ==
              iterative.summary.newton_iterations &&
            direct.summary.increments == iterative.summary.increments);
    check(name + ": every Newton residual the same within the tolerance",
          same_counts && worst <= 1.);
    check_relative(name + ": peak reaction (N), two-level GMRES against KLU",
                   iterative.peak,
                   direct.peak,
                   1e-8);
    // The count itself is not printed: round-off may move it.
    check(name + ": at most " + std::to_string(bound) +
            " GMRES iterations per Newton iteration on average",
          iterative.summary.linear_iterations <=
            bound * iterative.summary.newton_iterations);
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    const auto direct =
      run_newton_history<3>(cantilever_text("    set Linear solver = direct\n"),
                            2);
    const auto iterative = run_newton_history<3>(cantilever_text(two_level), 2);
    if (root())
      std::cout << "cantilever: " << iterative.summary.n_dofs << " DoFs, "
                << iterative.summary.linear_solver << std::endl;
    check_relative("cantilever: strain energy (mJ), two-level GMRES "
                   "against KLU",
                   iterative.energy,
                   direct.energy,
                   1e-8);
    // The count itself is not printed: round-off may move it by one.
    check("cantilever: at most 30 GMRES iterations (22 when written)",
          iterative.summary.linear_iterations <= 30);
  }
  compare_dcb<3>("3-D DCB", t300_dcb_3d_text(), 2, 60);
  compare_dcb<2>("2-D IM7/8552 DCB", small_dcb_text(0.33, 33), 1, 100);
  return failures();
}
