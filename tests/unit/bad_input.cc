// Bad input (issue 2): each case must stop with one message that names the
// entry (and the file and line where known), a non-zero exit code, and no
// output folder. The message is printed so that a change of wording is
// noticed; the check is that it names the entry.
#include <plyfrac/base/stream_capture.h>
#include <plyfrac/io/application.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  const std::string good = "set Dimension = 2\n"
                           "subsection Geometry\n"
                           "  set Stacking sequence = 0/90/0\n"
                           "  subsection Laminate\n"
                           "    set Length = 20\n"
                           "    set Cells along length = 10\n"
                           "  end\n"
                           "end\n"
                           "subsection Boundary conditions\n"
                           "  set Clamped = 0\n"
                           "end\n"
                           "subsection Output\n"
                           "  set Directory = bad_input_output\n"
                           "  set Print timing = false\n"
                           "end\n";

  // @p machine_dependent: print the message only up to its first number
  // that depends on the machine (the memory of the size check).
  void
  expect_error(const std::string &description,
               const std::string &text,
               const std::string &must_contain,
               const std::string &machine_dependent = "")
  {
    std::filesystem::remove_all("bad_input_output");
    std::ostringstream out, err;
    const int          code =
      io::run_case_text(text, "case.prm", MPI_COMM_WORLD, out, err);
    std::string message = err.str();
    if (!message.empty() && message.back() == '\n')
      message.pop_back();
    std::cout << description << ":\n  "
              << (machine_dependent.empty()
                    ? message
                    : message.substr(0, message.find(machine_dependent)) +
                        machine_dependent + " ...")
              << std::endl;
    check("  exit code non-zero, message names '" + must_contain +
            "', no output written",
          code != 0 && message.find(must_contain) != std::string::npos &&
            !std::filesystem::exists("bad_input_output"));
  }

  // A legal but suspicious input: the run goes ahead (exit 0) and its
  // output holds the warning @p warning exactly when @p warned.
  void
  expect_warning(const std::string &description,
                 const std::string &text,
                 const std::string &warning,
                 const bool         warned)
  {
    std::filesystem::remove_all("bad_input_output");
    std::ostringstream out, err;
    const int          code =
      io::run_case_text(text, "case.prm", MPI_COMM_WORLD, out, err);
    const bool found = out.str().find(warning) != std::string::npos;
    std::cout << description << ": exit code " << code << ", "
              << (found ? "warned" : "no warning") << std::endl;
    check(std::string("  runs, ") + (warned ? "with" : "without") +
            " the warning",
          code == 0 && found == warned);
  }

  std::string
  replace(std::string text, const std::string &from, const std::string &to)
  {
    text.replace(text.find(from), from.size(), to);
    return text;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  {
    std::filesystem::remove_all("bad_input_output");
    std::ostringstream out, err;
    const int          code =
      io::run_case_text(good, "case.prm", MPI_COMM_WORLD, out, err);
    check("the good case runs and writes its folder",
          code == 0 &&
            std::filesystem::exists("bad_input_output/"
                                    "parameters.prm") &&
            std::filesystem::exists("bad_input_output/original.prm") &&
            std::filesystem::exists("bad_input_output/solution.pvd"));
  }

  expect_error("unknown entry",
               replace(good, "set Length = 20", "set Lenght = 20"),
               "Lenght");
  expect_error("wrong type",
               replace(good, "set Length = 20", "set Length = twenty"),
               "Length");
  expect_error("value out of range",
               replace(good,
                       "set Dimension = 2",
                       "set Dimension = 2\nsubsection Finite elements\n"
                       "  set Degree = 5\nend"),
               "Degree");
  expect_error("missing mesh file",
               replace(good,
                       "set Stacking sequence = 0/90/0",
                       "set Stacking sequence = 0/90/0\n  set Type = gmsh\n"
                       "  subsection Gmsh\n    set Mesh file = nowhere.msh\n"
                       "    set Ply physical groups = 1, 2, 3\n  end"),
               "Mesh file");
  expect_error("compliance not positive definite",
               good + "subsection Materials\n  subsection T300-1034C\n"
                      "    set nu23 = 1.2\n  end\nend\n",
               "nu23");
  // Issue 22: inputs that crashed or hung. A Gmsh mesh of triangles (a
  // segfault in p4est), a file that includes itself (endless recursion),
  // a megabyte of entry name (a stack overflow), an output directory that
  // cannot be made (rank 0 failed, the others hung).
  {
    std::ofstream("triangles.msh")
      << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n"
         "2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n$Elements\n2\n"
         "1 2 2 1 1 1 2 3\n2 2 2 1 1 1 3 4\n$EndElements\n";
    expect_error("a Gmsh mesh of triangles",
                 replace(good,
                         "set Stacking sequence = 0/90/0",
                         "set Type = gmsh\n  set Stacking sequence = 0\n"
                         "  subsection Gmsh\n    set Mesh file = "
                         "triangles.msh\n    set Ply physical groups = 1\n"
                         "  end"),
                 "triangles");
    // Issue 22: the size of a Gmsh mesh is estimated from its file too
    // (1000 quadrilaterals refined 8 times: 6.6e7 cells, more than 100 GB).
    {
      std::ofstream msh("many_quads.msh");
      msh << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n"
             "2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n$Elements\n1000\n";
      for (unsigned int k = 1; k <= 1000; ++k)
        msh << k << " 3 2 1 1 1 2 3 4\n";
      msh << "$EndElements\n";
    }
    expect_error("a Gmsh mesh of 1000 quadrilaterals refined 8 times",
                 replace(good,
                         "set Stacking sequence = 0/90/0",
                         "set Type = gmsh\n  set Stacking sequence = 0\n"
                         "  subsection Gmsh\n    set Mesh file = "
                         "many_quads.msh\n    set Ply physical groups = 1\n"
                         "  end") +
                   "subsection Finite elements\n"
                   "  set Global refinements = 8\nend\n",
                 "Global refinements",
                 "needs at least");
    std::ofstream("self_include.prm") << "include self_include.prm\n";
    expect_error("a parameter file that includes itself",
                 good + "include self_include.prm\n",
                 "include cycle");
    expect_error("an entry name of a megabyte",
                 good + "set " + std::string(1000000, 'a') + " = 1\n",
                 "characters");
    expect_error("an output directory that cannot be made",
                 replace(good,
                         "set Directory = bad_input_output",
                         "set Directory = /proc/plyfrac_bad_input"),
                 "Directory");
    std::ofstream("a_file") << "not a directory\n";
    expect_error("an output directory that is a file",
                 replace(good,
                         "set Directory = bad_input_output",
                         "set Directory = a_file"),
                 "Directory");
  }
  // Issue 22: an explicit time step above the stable one ran to the end
  // (kinetic energy 1e22 mJ); now an input error unless allowed.
  expect_error("an explicit time step of 5e-7 s, far above the stable one",
               good + "subsection Solver\n  set Type = explicit\n"
                      "  set End time = 1e-6\n  subsection Explicit\n"
                      "    set Time step = 5e-7\n  end\nend\n",
               "Time step");
  expect_error("a 45 degree ply in a 2-D model",
               replace(good, "0/90/0", "0/45/0"),
               "Stacking sequence");
  expect_error("ply list of the wrong length",
               replace(good,
                       "set Stacking sequence = 0/90/0",
                       "set Stacking sequence = 0/90/0\n"
                       "  set Ply thicknesses = 1, 2"),
               "Ply thicknesses");
  expect_error("bad time history",
               replace(good,
                       "set Clamped = 0",
                       "set Clamped = 0\n"
                       "  set Prescribed displacement = 1:y:0.1:ramp(-1)"),
               "Prescribed displacement");
  expect_error("unknown material",
               replace(good,
                       "set Stacking sequence = 0/90/0",
                       "set Stacking sequence = 0/90/0\n"
                       "  set Ply materials = IM7"),
               "Ply materials");
  expect_error("negative ply strength",
               good + "subsection Materials\n  subsection T300-1034C\n"
                      "    set Model = Hoffman\n"
                      "    subsection Strengths\n      set Yc = -26.8\n"
                      "    end\n  end\nend\n",
               "Yc");
  expect_error("unknown constitutive model",
               good + "subsection Materials\n  subsection T300-1034C\n"
                      "    set Model = Tsai-Wu\n  end\nend\n",
               "Model");
  expect_error("initial crack box with max below min",
               good + "subsection Discrete elements\n  set Region = all\n"
                      "  subsection Interlaminar\n    set Law = bilinear\n"
                      "    set Initial crack min = 5, 0.2\n"
                      "    set Initial crack max = 1, 0.3\n  end\nend\n",
               "Initial crack max");
  expect_error("refined ply that does not exist",
               good + "subsection Finite elements\n"
                      "  set Refined plies = 7\nend\n",
               "Refined plies");
  expect_error("traction expression with an unknown variable",
               good + "subsection Loads\n  subsection Boundary traction\n"
                      "    set Boundary id = 1\n"
                      "    set Traction = 0; 2*q\n  end\nend\n",
               "Traction");
  expect_error("pinned point that is not a mesh node",
               replace(good,
                       "  set Clamped = 0\n",
                       "  set Clamped = 0\n"
                       "  set Pinned points = 1.2345, 0.1 : y\n"),
               "Pinned points");
  expect_error("probe field that is no output field",
               good + "subsection Output\n  set Probe points = 10, 1.5\n"
                      "  set Probe fields = displacement, stres\nend\n",
               "Probe fields");
  expect_error("probe field the model does not have",
               good + "subsection Output\n  set Probe points = 10, 1.5\n"
                      "  set Probe fields = kappa\nend\n",
               "Probe fields");
  const std::string explicit_control =
    "subsection Solver\n  set Type = explicit\n  set End time = 1e-6\n"
    "  subsection Explicit\n    subsection Quasi-static\n"
    "      set Load point displacement = 0.1\n";
  expect_error("explicit load-point control without a load",
               good + explicit_control + "    end\n  end\nend\n",
               "Load point displacement");
  expect_error("explicit load-point ramp not shorter than End time",
               good + explicit_control +
                 "      set Ramp time = 1e-6\n    end\n  end\nend\n",
               "Ramp time");
  expect_error("factorisation reuse with an iterative linear solver",
               good + "subsection Solver\n  subsection Static\n"
                      "    set Linear solver = GMRES\n"
                      "    set Factorisation reuse = 8\n  end\nend\n",
               "Factorisation reuse");
  expect_error("target Newton iterations without crack-opening path "
               "following",
               good + "subsection Solver\n  subsection Static\n"
                      "    set Target Newton iterations = 4\n  end\nend\n",
               "Target Newton iterations");
  expect_error("contact with the static solver",
               good + "subsection Contact\n  set Surfaces = 2, 3\nend\n",
               "Surfaces");
  expect_error("impactor without a mass",
               good + "subsection Contact\n  subsection Impactor\n"
                      "    set Radius = 1\n    set Surfaces = 3\n  end\nend\n",
               "Mass");
  expect_error("tied surfaces that are not a pair",
               good + "subsection Contact\n  set Tied surfaces = 2\nend\n",
               "Tied surfaces");
  expect_error("tied surfaces farther apart than the tie tolerance",
               good + "subsection Contact\n  set Tied surfaces = 2:3\nend\n",
               "Tie tolerance");
  expect_error("a tied surface id without faces",
               good + "subsection Contact\n  set Tied surfaces = 2:7\nend\n",
               "Tied surfaces");
  expect_error("initial velocity of the wrong dimension",
               good + "subsection Initial conditions\n"
                      "  set Velocity = 1000\nend\n",
               "Velocity");
  // Issue 22: a history expression that does not parse gives one line
  // with muParser's reason, and nothing on std::cerr (no muParser dump).
  {
    std::string cerr_text;
    {
      plyfrac::StreamCapture cerr_capture;
      expect_error("a history expression that does not parse",
                   replace(good,
                           "set Clamped = 0",
                           "set Clamped = 0\n"
                           "  set Prescribed displacement = 1:y:0.1:sin(t*"),
                   "Unexpected end of expression");
      cerr_text = cerr_capture.text();
    }
    check("  nothing else printed (no muParser dump)", cerr_text.empty());
  }
  // Issue 22: misleading messages of the issue, now naming the entry.
  expect_error("a zero width",
               replace(good,
                       "set Stacking sequence = 0/90/0",
                       "set Stacking sequence = 0/90/0\n  set Width = 0"),
               "entry 'Geometry/Width': must be > 0");
  expect_error("an arc angle of 0",
               replace(good,
                       "  subsection Laminate\n",
                       "  subsection Bend\n    set Arc angle = 0\n  end\n"
                       "  subsection Laminate\n"),
               "entry 'Geometry/Bend/Arc angle': must be > 0");
  expect_error("an unknown subsection",
               good + "subsection Nonsense\n  set a = 1\nend\n",
               "case.prm, line 16: There is no such subsection");
  // Issue 22: a model far beyond any machine's memory is refused before
  // its mesh is built (10 x 4 x 3 cells, 8 refinements in 3-D: 2e9 cells).
  expect_error("a 3-D model of 2e9 cells",
               replace(good, "set Dimension = 2", "set Dimension = 3") +
                 "subsection Finite elements\n"
                 "  set Global refinements = 8\nend\n",
               "Global refinements",
               "needs at least");
  // Issue 22: conflicting conditions on one DoF name both entries.
  expect_error("a symmetry and a prescribed displacement on one component",
               replace(good,
                       "set Clamped = 0",
                       "set Clamped = 0\n"
                       "  set Symmetry = 1:y\n"
                       "  set Prescribed displacement = 1:y:0.1:ramp(1)"),
               "'Symmetry 1:y' and 'Prescribed displacement 1:y'");
  expect_error("a prescribed displacement on a clamped end",
               replace(good,
                       "set Clamped = 0",
                       "set Clamped = 0\n"
                       "  set Prescribed displacement = 0:x:0.1:ramp(1)"),
               "'Clamped 0' and 'Prescribed displacement 0:x'");
  expect_warning("a symmetry and a prescribed displacement on different "
                 "components of one face",
                 replace(good,
                         "set Clamped = 0",
                         "set Clamped = 0\n"
                         "  set Symmetry = 1:x\n"
                         "  set Prescribed displacement = 1:y:0.1:ramp(1)"),
                 "hold the same displacement component",
                 false);
  expect_warning("a prescribed displacement of amplitude 0 on a clamped end",
                 replace(good,
                         "set Clamped = 0",
                         "set Clamped = 0\n"
                         "  set Prescribed displacement = 0:x:0:ramp(1)"),
                 "hold the same displacement component",
                 false);
  // Issue 24: crack-opening path following with a history that turns
  // inside a load step is refused at setup, naming Load steps (turns on
  // step ends are run: application/dcb_reopen).
  expect_error("crack-opening path following, a prescribed displacement "
               "that turns inside a load step",
               replace(good,
                       "  set Clamped = 0\n",
                       "  set Clamped = 0\n"
                       "  set Prescribed displacement = 1:y:0.1:sin(6*t)\n") +
                 "subsection Solver\n  set Type = static\n"
                 "  subsection Static\n"
                 "    set Path following = crack opening\n  end\nend\n",
               "Load steps");
  expect_error("load-point path following, a second patch load that "
               "reverses",
               good +
                 "subsection Loads\n  subsection Patch load\n"
                 "    set Boundary id = 1\n    set Total force = 0, -1\n"
                 "    set History = t\n  end\n"
                 "  subsection Patch load 2\n    set Boundary id = 1\n"
                 "    set Total force = 1, 0\n"
                 "    set History = triangle(0.5, 1)\n  end\nend\n"
                 "subsection Solver\n  set Type = static\n"
                 "  subsection Static\n    set Path following = load point\n"
                 "    set Load point displacement = 0.1\n  end\nend\n",
               "Loads/Patch load 2/History");
  // Issue 19: explicit DE runs with inelastic plies at less than 4 times
  // the default interior penalty (Q1: 2 p (p + 1) = 4, so 16) are warned
  // of (doc/cases/bend_120.md, "Smeared crack").
  const std::string explicit_de =
    good +
    "subsection Materials\n  subsection T300-1034C\n"
    "    set Model = Hoffman\n  end\nend\n"
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Solver\n  set Type = explicit\n  set End time = 2e-7\nend\n"
    "subsection Discrete elements\n  set Region = all\n";
  const std::string de_warning =
    "Warning: an explicit run with inelastic plies in the DE region";
  expect_warning("explicit, DE region, Hoffman plies, default penalty",
                 explicit_de + "end\n",
                 de_warning,
                 true);
  expect_warning("the same with Penalty factor = 16",
                 explicit_de + "  set Penalty factor = 16\nend\n",
                 de_warning,
                 false);
  // Issue 22: values that are not finite numbers, a force with a z
  // component in 2-D, a point load outside the body, boundary ids that no
  // face has.
  expect_error("a prescribed displacement of nan",
               replace(good,
                       "set Clamped = 0",
                       "set Clamped = 0\n"
                       "  set Prescribed displacement = 1:y:nan:t"),
               "Prescribed displacement");
  expect_error("a probe at nan, nan",
               good + "subsection Output\n  set Probe points = nan, nan\nend\n",
               "Probe points");
  expect_error("a force with three components in 2-D",
               good + "subsection Loads\n  subsection Point load\n"
                      "    set Position = 20, 1.5\n"
                      "    set Force = 0, -1, 5\n  end\nend\n",
               "Point load/Force");
  expect_error("a point load 980 mm outside the body",
               good + "subsection Loads\n  subsection Point load\n"
                      "    set Position = 1000, 1.5\n"
                      "    set Force = 0, -1\n  end\nend\n",
               "Point load/Position");
  expect_error("a symmetry plane on a boundary id no face has",
               replace(good,
                       "set Clamped = 0",
                       "set Clamped = 0\n  set Symmetry = 77:x"),
               "Symmetry");
  expect_error("no supports: Clamped on a boundary id no face has",
               replace(good, "set Clamped = 0", "set Clamped = 42"),
               "Clamped");
  expect_error("contact surfaces on a boundary id no face has",
               good + "subsection Solver\n  set Type = explicit\n"
                      "  set End time = 1e-7\nend\n"
                      "subsection Contact\n  set Surfaces = 2, 55\nend\n",
               "Contact/Surfaces");
  // Issue 22: an empty Base name, a zero safety factor.
  expect_error("an empty Base name",
               good + "subsection Output\n  set Base name =\nend\n",
               "Base name");
  expect_error("Safety factor = 0",
               good + "subsection Solver\n  set Type = explicit\n"
                      "  subsection Explicit\n    set Safety factor = 0\n"
                      "  end\nend\n",
               "Safety factor");
  // Issue 21: what finite kinematics cannot be combined with.
  expect_error("Inverted cells = erode in small strain",
               "set Inverted cells = erode\n" + good,
               "Inverted cells");
  expect_error("Inverted cells = erode in a static run",
               "set Kinematics = finite\nset Inverted cells = erode\n" + good,
               "Inverted cells");
  expect_error("Kinematics = large",
               "set Kinematics = large\n" + good,
               "Kinematics");
  // Issue 22: a directory or a file without entries given as the
  // parameter file, and a step count of 0, are refused (they used to run
  // the default case).
  std::filesystem::remove_all("bad_input_output");
  std::filesystem::create_directory("bad_input_folder");
  std::ofstream("bad_input_comments.prm") << "# only a comment\n\n";
  for (const auto &[file, must_contain] :
       {std::pair<std::string, std::string>{"bad_input_folder",
                                            "is a directory"},
        {"bad_input_comments.prm", "sets no entry"}})
    {
      std::string message;
      try
        {
          io::read_parameters(file);
        }
      catch (const io::InputFileError &e)
        {
          message = e.what();
        }
      std::cout << file << ":\n  " << message << std::endl;
      check("  refused, the message says '" + must_contain + "'",
            message.find(must_contain) != std::string::npos);
    }
  {
    std::string plyfrac = "plyfrac", steps = "--steps", zero = "0",
                file  = "bad_input_comments.prm";
    char *arguments[] = {plyfrac.data(),
                         steps.data(),
                         zero.data(),
                         file.data()};
    check("--steps 0 is refused (exit code 1)",
          io::run_application(4, arguments, MPI_COMM_WORLD) == 1);
  }
  std::filesystem::remove_all("bad_input_folder");
  std::filesystem::remove("bad_input_comments.prm");
  std::filesystem::remove_all("bad_input_output");
  return failures();
}
