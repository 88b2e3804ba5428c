// Issue 6, item 1: the stabilisation of fragments that have lost all
// supports (Solver/Static/Stabilisation). Two 1 mm T300/1034-C 0 degree
// plies, 20 mm long (2-D plane stress, width 10 mm, 40 x 2 Q2 DG cells per
// ply), the interface between them delaminated over its whole length
// (Initial crack): the lower ply is clamped at its left end and loaded by
// 1 N downwards at its right end, so it bends away from the upper ply,
// which then touches nothing; the upper ply is pushed along x by 0.01 N
// on its right end, a force nothing balances. Reference: the lower ply
// alone (the same cells, the same DE coupling).
// Checks:
//  - without stabilisation the run stops before writing any result,
//    saying that a part of the model lost its supports and naming the
//    entry (the direct solver's linear residual stays large);
//  - with Stabilisation = 1e-10 it runs: the lower ply's tip deflection
//    equals the single ply's to 1e-5, the free ply is held by the springs
//    alone (it moves along its force, +x, and not across: |u_y| below
//    1e-6 of the tip deflection).
#include <cmath>
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  number(const double x)
  {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  std::string
  text(const bool two_plies, const double stabilisation)
  {
    const std::string geometry = two_plies ? "  set Stacking sequence = 0/0\n"
                                             "  set End faces by ply = true\n"
                                           : "  set Stacking sequence = 0\n";
    const std::string crack    = two_plies
                                   ? "    set Initial crack min = -1, 0.9\n"
                                     "    set Initial crack max = 21, 1.1\n"
                                   : "";
    // 0.01 N along x on the upper ply's right end (10 mm^2).
    const std::string push = two_plies ? "  subsection Boundary traction\n"
                                         "    set Boundary id = 13\n"
                                         "    set Traction = 1e-3; 0\n"
                                         "  end\n"
                                       : "";
    return "set Dimension = 2\nset Plane assumption = plane stress\n"
           "subsection Geometry\n" +
           geometry +
           "  set Ply thicknesses = 1\n  set Cells per ply = 2\n"
           "  set Width = 10\n  subsection Laminate\n    set Length = 20\n"
           "    set Cells along length = 40\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n" +
           crack +
           "  end\nend\n"
           "subsection Boundary conditions\n  set Clamped = " +
           (two_plies ? "10" : "0") +
           "\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = " +
           (two_plies ? "11" : "1") + "\n    set Total force = 0, -1\n  end\n" +
           push +
           "end\n"
           "subsection Output\n  set Probe points = " +
           (two_plies ? "20, 0.5; 20, 1.5" : "20, 0.5") +
           "\nend\n"
           "subsection Solver\n  set Type = static\n"
           "  subsection Static\n    set Load steps = 2\n"
           "    set Linear solver = direct\n    set Max cut-backs = 1\n"
           "    set Stabilisation = " +
           number(stabilisation) + "\n  end\nend\n";
  }

  struct Result
  {
    std::string           stop;
    std::vector<double>   deflection, free_x;
    solver::StaticSummary summary;
  };

  Result
  run(const bool two_plies, const double stabilisation)
  {
    solver::SolidModel<2> model(
      model_from_text<2>(text(two_plies, stabilisation)), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder;
    Result      result;
    try
      {
        result.summary = solver::run_static(model, recorder);
        for (const auto &p : recorder.reports.back().probes)
          {
            result.deflection.push_back(p[1]);
            result.free_x.push_back(p[0]);
          }
      }
    catch (const std::exception &e)
      {
        result.stop = e.what();
      }
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const Result                             single = run(false, 0.);
  const Result                             bare   = run(true, 0.);
  const Result                             held   = run(true, 1e-10);

  check("without stabilisation: stops naming Solver/Static/Stabilisation",
        bare.stop.find("lost all its supports") != std::string::npos &&
          bare.stop.find("Solver/Static/Stabilisation") != std::string::npos);
  check("the single ply and the stabilised pair both finish",
        single.stop.empty() && held.stop.empty() &&
          held.deflection.size() == 2);
  if (!single.stop.empty() || !held.stop.empty() || held.deflection.size() < 2)
    return failures();
  std::cout << std::setprecision(5) << "# tip deflection of the single ply "
            << single.deflection[0] << " mm" << std::endl;
  check_relative("lower ply's tip deflection, stabilised pair (mm)",
                 held.deflection[0],
                 single.deflection[0],
                 1e-5,
                 5);
  check_range("free ply's deflection / tip deflection",
              std::abs(held.deflection[1] / single.deflection[0]),
              0.,
              1e-6,
              2);
  check("... while it moves along its force (+x)", held.free_x[1] > 0.);
  return failures();
}
