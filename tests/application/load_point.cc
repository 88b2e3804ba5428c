// Load-point control (Solver/Static/Path following = load point; issue 6,
// item 1): the [0/90/0] cantilever of application/cantilever (plies 1 mm, width
// 10 mm, length 100 mm, plane stress, Q2), its end-face patch load driven by
// the load point's displacement instead of the load.
//
// The load point's displacement is the mean deflection of the end face
// along the load (c . u with c = f / |F|). Checks:
//  - every reported state has the prescribed load point displacement
//    (0.25 mm per step, 1e-9 mm);
//  - the load factor solved for equals the load-controlled solution's
//    stiffness: F(delta) = delta / delta_10N x 10 N with delta_10N the mean
//    end-face deflection of a load-controlled run under 10 N (1e-8
//    relative: the problem is linear, the bordered Newton exact);
//  - against beam theory: 10 N / delta_10N within 1 % of 10 N / (bending
//    + shear) = 10 / (1.04488 + 0.00776) N/mm (cantilever test's closed
//    forms, the shear part by the layered Timoshenko energy form).
// A bad entry: Path following = load point without a load is refused
// before any work, naming the entry.
#include <plyfrac/base/input_error.h>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  case_text(const std::string &control)
  {
    return "set Dimension = 2\nset Plane assumption = plane stress\n"
           "subsection Geometry\n  set Stacking sequence = 0/90/0\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 2\n"
           "  set Width = 10\n  subsection Laminate\n"
           "    set Length = 100\n    set Cells along length = 100\n"
           "  end\nend\n"
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Boundary conditions\n  set Clamped = 0\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 1\n    set Total force = 0, -10\n"
           "    set History = t\n  end\nend\n"
           "subsection Solver\n  set Type = static\n"
           "  subsection Static\n    set Linear solver = direct\n" +
           control + "  end\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  // Load control, 10 N: the mean end-face deflection by Simpson's rule over
  // the six Q2 cells of the end face (exact for their quadratic traces),
  // from probes at its 13 nodes.
  std::string probes = "subsection Output\n  set Probe points = ";
  for (unsigned int k = 0; k <= 12; ++k)
    probes += (k ? "; " : "") + std::string("100, ") + std::to_string(0.25 * k);
  probes += "\nend\n";
  solver::SolidModel<2> loaded(
    model_from_text<2>(case_text("    set Load steps = 1\n") + probes),
    MPI_COMM_WORLD);
  loaded.setup();
  Recorder<2> load_control;
  solver::run_static(loaded, load_control);
  const auto &tip       = load_control.reports.back().probes;
  double      delta_10N = 0.;
  for (unsigned int cell = 0; cell < 6; ++cell)
    delta_10N -=
      (tip[2 * cell][1] + 4. * tip[2 * cell + 1][1] + tip[2 * cell + 2][1]) /
      36.;

  // Load point control to 1 mm in 4 steps.
  solver::SolidModel<2> controlled_model(
    model_from_text<2>(case_text("    set Load steps = 4\n"
                                 "    set Path following = load point\n"
                                 "    set Load point displacement = 1\n")),
    MPI_COMM_WORLD);
  controlled_model.setup();
  Recorder<2> controlled(true);
  solver::run_static(controlled_model, controlled);
  // Reports of steps 0 (the initial state) to 4.
  bool   on_target = controlled.reports.size() == 5;
  double stiffness = 0.;
  for (unsigned int k = 1; k < controlled.reports.size(); ++k)
    {
      const auto &r = controlled.reports[k];
      on_target =
        on_target && std::abs(r.load_point_displacement - 0.25 * k) < 1e-9;
      stiffness = -r.applied_load[1] / r.load_point_displacement;
    }
  check("4 reports, each 0.25 mm further along the load", on_target);
  check_relative("load point control: stiffness (N/mm) vs load control",
                 stiffness,
                 10. / delta_10N,
                 1e-8);
  check_relative("stiffness (N/mm) vs beam theory (bending + shear)",
                 stiffness,
                 10. / (1.04488 + 0.00776),
                 0.01,
                 4);

  // Refused before any work: load point control without a load.
  bool refused = false;
  try
    {
      std::string text = case_text("    set Path following = load point\n"
                                   "    set Load point displacement = 1\n");
      text.replace(text.find("0, -10"), 6, "0, 0");
      solver::SolidModel<2> unloaded(model_from_text<2>(text), MPI_COMM_WORLD);
      unloaded.setup();
      Recorder<2> none;
      solver::run_static(unloaded, none);
    }
  catch (const InputError &e)
    {
      refused = (e.entry == "Path following");
    }
  check("load point control without a load is refused, naming the entry",
        refused);
  return failures();
}
