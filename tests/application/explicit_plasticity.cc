// The explicit solver runs the ply material's return map at every point
// (issue 3, item 5).
//
// Part 1, closed form: a 2 mm bar of a 90-degree ply (2-D plane stress,
// Hoffman, perfect plasticity) stretched slowly (smoothstep over 20 us, 27
// wave transits) to twice its yield strain e_y = Yt / E2: the end reaction
// is Yt * area = 66.5 N and the dissipated energy Yt * e_y * volume =
// 0.7758 mJ, both within 2 % (the bar still rings a little when the load
// stops); the energy balance |E_kin + W_int - W_ext| / W_ext (the internal
// work W_int includes the dissipation) closes within 1e-4.
//
// Part 2, impact with softening: the end of a 10 mm bar pulled at 31.6
// m/s, twice the velocity whose elastic wave reaches Yt, cracks at once;
// the balance closes within 1 % over the run, the dissipated energy is
// positive and below the internal work, and every point stays finite.
#include <iomanip>
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  bar(const double       length,
      const unsigned int cells,
      const std::string &softening,
      const std::string &motion,
      const double       end_time)
  {
    std::ostringstream s;
    s << std::setprecision(17) << "set Dimension = 2\n"
      << "set Plane assumption = plane stress\n"
      << "subsection Geometry\n  set Stacking sequence = 90\n"
      << "  set Ply thicknesses = 1\n  set Cells per ply = 4\n"
      << "  set Width = 1\n  subsection Laminate\n    set Length = " << length
      << "\n    set Cells along length = " << cells << "\n  end\nend\n"
      << "subsection Finite elements\n  set Degree = 1\nend\n"
      << "subsection Materials\n  subsection T300-1034C\n"
      << "    set Model = Hoffman\n    set Softening model = seed\n    set Softening = "
      << softening << "\n  end\nend\n"
      << "subsection Boundary conditions\n  set Symmetry = 0:x, 2:y\n"
      << "  set Prescribed displacement = 1:x:" << motion << "\nend\n"
      << "subsection Solver\n  set Type = explicit\n  set End time = "
      << end_time << "\nend\n";
    return s.str();
  }

  solver::StepReport<2>
  run(const std::string &text)
  {
    solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder;
    solver::run_explicit(model, recorder);
    return recorder.reports.back();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double Yt = 66.5, E2 = 11400., e_y = Yt / E2;

  std::cout << "# Slow explicit stretch, perfect plasticity" << std::endl;
  const double       L = 2.;
  std::ostringstream motion;
  motion << std::setprecision(17) << 2. * e_y * L << ":smoothstep(2e-5)";
  const auto slow = run(bar(L, 8, "false", motion.str(), 2.5e-5));
  check_relative(
    "  end reaction = Yt * area (N)", slow.reactions.at(1)[0], Yt, 0.02, 3);
  check_relative("  dissipated energy = Yt e_y V (mJ)",
                 slow.dissipated_energy,
                 Yt * e_y * L,
                 0.02,
                 3);
  check_range("  energy balance error / external work",
              slow.energy_error() / slow.external_work,
              0.,
              1e-4,
              1);

  std::cout << "# Impact at 31.6 m/s with softening" << std::endl;
  const auto impact = run(bar(10., 40, "true", "31600:t", 2e-6));
  check_range("  energy balance error / external work",
              impact.energy_error() / impact.external_work,
              0.,
              0.01,
              1);
  check("  0 < dissipated energy < internal work, all finite",
        impact.dissipated_energy > 0. &&
          impact.dissipated_energy < impact.internal_energy &&
          std::isfinite(impact.kinetic_energy + impact.internal_energy));
  return failures();
}
