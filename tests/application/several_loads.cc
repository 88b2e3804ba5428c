// Lists of loads (issue 24): any number of point loads, patch loads,
// tractions and body forces, each with its own history, on the [0/90/0]
// cantilever of application/cantilever (plies 1 mm, b = 10 mm, L = 100 mm,
// plane stress, Q2, 100 x 6 cells, clamped at x = 0).
//
// Loads (forces in N over the width):
//  - Patch load: the tip face (boundary 1), P = -10 N along y, history t;
//  - Patch load 2: the top face (boundary 3) over 49 < x < 51 mm,
//    Q = -20 N along y, history t^2;
//  - Body force 2: w / (b h) = -0.01 N/mm^3 along y (w = -0.3 N/mm of
//    length), history t (Body force, the first, is left at zero);
//  - Point load 3: 5 N along x at the tip's mid-plane node, history
//    constant (a force along the beam: no deflection in linear theory).
//
// Checks:
//  - the superposition: the tip deflection of all loads together equals the
//    sum of the runs with one load each, to 1e-8 relative (linear
//    elasticity, the same mesh);
//  - each load keeps its own history: the statistics' applied load at t =
//    0.5 and 1 equals sum_k h_k(t) F_k to 1e-12, and the support's
//    reaction balances it to 1e-7 (Newton's tolerance);
//  - the tip deflection at t = 1 against layered beam theory: tip load
//    P L^3 / (3 EI), load Q at a = 50 mm Q a^2 (3 L - a) / (6 EI), uniform
//    load w L^4 / (8 EI), each with its Timoshenko shear deflection
//    (c_s P L, c_s Q a, c_s w L^2 / 2, c_s the layered shear compliance
//    per unit load and length of application/cantilever), 1 %;
//  - input: "subsection Point load 1" is refused, naming the line and
//    the numbering.
#include <cmath>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  const std::string base =
    "set Dimension = 2\n"
    "set Plane assumption = plane stress\n"
    "subsection Geometry\n"
    "  set Stacking sequence = 0/90/0\n"
    "  set Ply thicknesses = 1\n"
    "  set Cells per ply = 2\n"
    "  set Width = 10\n"
    "  subsection Laminate\n"
    "    set Length = 100\n"
    "    set Cells along length = 100\n"
    "  end\n"
    "end\n"
    "subsection Finite elements\n  set Degree = 2\nend\n"
    "subsection Boundary conditions\n  set Clamped = 0\nend\n"
    "subsection Solver\n  set Type = static\n"
    "  subsection Static\n    set Load steps = 2\n  end\nend\n"
    "subsection Output\n  set Probe points = 100, 1.5\nend\n";

  const std::string tip_load = "  subsection Patch load\n"
                               "    set Boundary id = 1\n"
                               "    set Total force = 0, -10\n"
                               "    set History = t\n"
                               "  end\n";
  const std::string mid_load = "  subsection Patch load 2\n"
                               "    set Boundary id = 3\n"
                               "    set Patch center = 50, 3\n"
                               "    set Patch size = 2, 1\n"
                               "    set Total force = 0, -20\n"
                               "    set History = t*t\n"
                               "  end\n";
  const std::string weight   = "  subsection Body force 2 # the second\n"
                               "    set Force density = 0, -0.01\n"
                               "    set History = t\n"
                               "  end\n";
  const std::string axial    = "  subsection Point load 3\n"
                               "    set Position = 100, 1.5\n"
                               "    set Force = 5, 0\n"
                               "  end\n";

  std::string
  with_loads(const std::string &loads)
  {
    return base + "subsection Loads\n" + loads + "end\n";
  }

  struct Run
  {
    std::vector<solver::StepReport<2>> reports;
  };

  Run
  run(const std::string &loads)
  {
    solver::SolidModel<2> model(model_from_text<2>(with_loads(loads)),
                                MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    solver::run_static(model, recorder);
    return {recorder.reports};
  }

  double
  tip_deflection(const Run &r)
  {
    return r.reports.back().probes.at(0)[1];
  }

} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const Run all   = run(tip_load + mid_load + weight + axial);
  const Run tip   = run(tip_load);
  const Run mid   = run(mid_load);
  const Run body  = run(weight);
  const Run along = run(axial);

  const double sum = tip_deflection(tip) + tip_deflection(mid) +
                     tip_deflection(body) + tip_deflection(along);
  check_relative("tip deflection of all loads = sum of the single-load runs "
                 "(mm)",
                 tip_deflection(all),
                 sum,
                 1e-8);

  // Applied load and reaction at t = 0.5 and 1.
  const double volume = 100. * 3. * 10.;
  for (const auto &r : all.reports)
    {
      const double t = r.time;
      if (t == 0.)
        continue;
      const double expected_x = 5.;
      const double expected_y = -10. * t - 20. * t * t - 0.01 * volume * t;
      std::ostringstream label;
      label << "t = " << t << " s: applied load";
      check_relative(label.str() + " y (N)",
                     r.applied_load[1],
                     expected_y,
                     1e-12);
      check_relative(label.str() + " x (N)",
                     r.applied_load[0],
                     expected_x,
                     1e-12);
      const auto reaction = r.reactions.at(0);
      // Balanced to the Newton tolerance (1e-9 of the force norm, which
      // includes the internal forces): 1e-7 of the load.
      check(label.str() + " balanced by the support's reaction to 1e-7",
            std::abs(reaction[0] + expected_x) < 1e-7 * std::abs(expected_y) &&
              std::abs(reaction[1] + expected_y) < 1e-7 * std::abs(expected_y));
    }

  // Plane stress: E_x = E1 in the 0 degree layers, E2 in the 90 degree
  // one; G13 and G23.
  const LayeredSection s =
    three_layer_section(146800., 11400., 6184., 4380., 10.);
  const double EI  = s.bending_stiffness;
  const double c_s = s.shear_compliance;
  const double L = 100., a = 50., P = -10., Q = -20., w = -0.01 * 30.;
  const double reference = P * L * L * L / (3. * EI) + c_s * P * L +
                           Q * a * a * (3. * L - a) / (6. * EI) + c_s * Q * a +
                           w * L * L * L * L / (8. * EI) + c_s * w * L * L / 2.;
  check_relative("tip deflection at t = 1 against beam theory (mm)",
                 tip_deflection(all),
                 reference,
                 0.01,
                 5);

  // A hurried user numbers the first load too.
  std::string message;
  try
    {
      model_from_text<2>(with_loads("  subsection Point load 1\n"
                                    "    set Force = 0, 1\n  end\n"));
    }
  catch (const std::exception &e)
    {
      message = e.what();
    }
  std::cout << "error: " << message << std::endl;
  check("'subsection Point load 1' is refused, naming the line and the "
        "numbering",
        message.find("test.prm, line 29") != std::string::npos &&
          message.find("'subsection Point load' (no number)") !=
            std::string::npos);
  return failures();
}
