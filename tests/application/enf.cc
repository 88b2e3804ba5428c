// End-notched flexure (ENF) through crack propagation (issue 24, item 1):
// the beam of doc/cases/enf_check.sh (2-D plane strain, span 2L = 100 mm,
// four 0.75 mm IM7/8552 0 degree plies, so arms of h = 1.5 mm, width
// b = 1 mm, a starter crack on the mid plane up to a0 = 30 mm, 0.5 mm Q2
// cells, the two mid plies DE with the bilinear law at its IM7/8552
// defaults, simply supported at the bottom corners, a point load on top at
// mid-span), once under load-point control (0.1 mm per step) and once under
// crack-opening control, each until 48.5 mm^2 of the interface has failed
// (the crack 3.5 mm short of the load point).
//
// Beam theory (Euler-Bernoulli arms, Timoshenko shear with the factor 6/5,
// the crack-tip rotation correction of Wang and Williams, a_e = a + 0.42
// chi h with chi = sqrt(E11 / (11 G13) (3 - 2 (Gamma / (1 + Gamma))^2)),
// Gamma = 1.18 sqrt(E11 E22) / G13):
//   compliance C = (3 a_e^3 + 2 L^3) / (8 E' b h^3) + 3 L / (10 G13 b h),
//   G_II = 9 P^2 a_e^2 / (16 E' b^2 h^3), so once the crack grows
//   P(a) = 4 b / (3 a_e) sqrt(E' h^3 G_IIc),
// with E' = E11 / (1 - nu12^2 E22 / E11) the plane strain modulus along
// the fibres and a the failed length (failed area / b); the beam and its
// theory are in tests/notched_beam.h. With a0 / L = 0.6
// < 0.7 the growth is unstable under displacement control: the curve snaps
// back.
//
// Checks:
//  - the elastic stiffness of the load point against C (2 %);
//  - the peak under load-point control against the one under crack-opening
//    control (1 %) and against P(a0) (3 %: the process zone);
//  - after the peak, the mean load over rows with failed areas within
//    1.5 mm^2 of 34, 38, 42 and 46 mm^2: load-point against crack-opening
//    control (2 %) and against P(a) (3 %);
//  - load-point control follows the snap-back (the load point moves back
//    after the peak), never reports the same state twice in a row, ends
//    each step less than one step past its nominal load point
//    displacement, and its load point displacement is the probe's
//    deflection at the load (1e-9 mm).
#include "../notched_beam.h"

using namespace plyfrac_tests;
using namespace plyfrac_tests::notched_beam;

namespace
{
  std::string
  enf_text(const std::string &solver)
  {
    return R"(set Dimension        = 2
set Plane assumption = plane strain
subsection Geometry
  set Type              = laminate
  set Stacking sequence = 0/0/0/0
  set Ply thicknesses   = 0.75
  set Ply materials     = IM7-8552
  set Cells per ply     = 1
  set Width             = 1
  set End faces by ply  = true
  subsection Laminate
    set Length             = 100
    set Cells along length = 200
  end
end
subsection Materials
  set Names = IM7-8552
  subsection IM7-8552
    set E11 = 171420
    set E22 = 9080
    set E33 = 9080
    set G12 = 5290
    set G13 = 5290
    set G23 = 2977
    set nu12 = 0.32
    set nu13 = 0.32
    set nu23 = 0.525
    set Density = 1.57e-9
  end
end
subsection Finite elements
  set Degree = 2
end
subsection Discrete elements
  set Region = plies
  set Plies  = 1, 2
  subsection Interlaminar
    set Law               = bilinear
    set Initial crack min = 0, 1.4
    set Initial crack max = 30, 1.6
  end
end
subsection Boundary conditions
  set Pinned points = 0, 0 : y; 100, 0 : xy
end
subsection Loads
  subsection Point load
    set Position = 50, 3
    set Force    = 0, -1
    set History  = t
  end
end
subsection Output
  set Probe points = 50, 3
end
subsection Solver
  set Type = static
)" + solver +
           "end\n";
  }

} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Each run stops at 48.5 mm^2 failed, 3.5 mm short of the load point.
  const auto by_load_point =
    run_until(enf_text("  subsection Static\n    set Load steps = 40\n"
                       "    set Max Newton iterations = 30\n"
                       "    set Linear solver = direct\n"
                       "    set Path following = load point\n"
                       "    set Load point displacement = 4\n  end\n"),
              48.5);
  const auto by_opening =
    run_until(enf_text(
                "  set End time = 40\n  subsection Static\n"
                "    set Load steps = 80\n    set Max Newton iterations = 30\n"
                "    set Linear solver = direct\n"
                "    set Path following = crack opening\n  end\n"),
              48.5);

  const double peak = peak_load(by_load_point);
  std::cout << std::setprecision(4) << "# ENF: peak " << peak
            << " N under load-point control, " << peak_load(by_opening)
            << " N under crack-opening control" << std::endl;

  const auto &first = by_load_point.at(1);
  check_relative("elastic stiffness of the load point (N/mm)",
                 load(first) / first.load_point_displacement,
                 1. / enf_compliance(a0),
                 0.02,
                 3);
  check_relative("peak (N), load point against crack-opening control",
                 peak,
                 peak_load(by_opening),
                 0.01,
                 3);
  check_relative(
    "peak (N) against beam theory", peak, growth_load(a0, 0.), 0.03, 3);
  for (const double area : {34., 38., 42., 46.})
    {
      const std::string at = "mean load (N) near " +
                             std::to_string(static_cast<int>(area)) + " mm^2";
      const double P = mean_load_near(by_load_point, area);
      check_relative(at + ", load point against crack-opening control",
                     P,
                     mean_load_near(by_opening, area),
                     0.02,
                     3);
      check_relative(
        at + " against beam theory", P, growth_load(area / b, 0.), 0.03, 3);
    }

  check_load_point_path(by_load_point, 0.1, true);
  double worst_probe = 0.;
  for (const auto &r : by_load_point)
    worst_probe =
      std::max(worst_probe,
               std::abs(r.load_point_displacement + r.probes.at(0)[1]));
  check("load-point control: the load point displacement is the deflection "
        "under the load (1e-9 mm)",
        worst_probe < 1e-9);
  return failures();
}
