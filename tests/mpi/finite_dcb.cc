// A double cantilever beam opened to large rotations with finite
// kinematics (issue 21): load against opening on the propagation branch
// against large-displacement beam theory, and mode I stays mode I.
//
// Model: two isotropic arms (E = 1e4 MPa, nu = 0, h = 1 mm, width b = 1
// mm, plane strain; EI = E b h^3 / 12 = 833.33 N mm^2), 50 mm long, a
// starter crack of 15 mm, Q2 DG cells of 0.25 x 1 mm (one through each
// arm; 0.5 x 0.5 mm cells made the crack advance in jumps of a cell with
// loads +-5 % about the curve), the bilinear law
// (N = 5 MPa, S = 10 MPa, G_Ic = 1 N/mm, G_IIc = 2 N/mm). The upper arm's
// end face carries a dead patch load P (fixed direction +y) under
// load-point control to an opening of 30 mm in 120 steps; the lower arm's
// end is pinned in y at its mid-height (a hinge); the far end is held in
// x. The arms turn by up to about 40 degrees.
//
// Reference (derived in doc/theory/kinematics.md, "DCB at large
// rotation"): each arm is an inextensible elastica of length a under a
// tip force P of fixed direction (alpha = P a^2 / EI; tip deflection
// v = a vbar(alpha), shortening u = a ubar(alpha)); the crack grows when
// the J-integral taken at the crack tip, where the arms are still
// straight, reaches G_Ic: J = M^2 / (b EI) with the root moment
// M = P a (1 - ubar(alpha)) (both arms). On the propagation branch, for
// an effective crack length a (which also takes up the root rotation and
// the process zone), alpha (1 - ubar(alpha)) = a sqrt(G_Ic b / EI), P =
// alpha EI / a^2 and the opening is 2 a vbar(alpha): a curve P(opening)
// that does not depend on where the crack is. Small-strain beam theory
// gives P^2 opening = (2/3) (G_Ic b)^(3/2) EI^(1/2) instead.
//
// Checks: the run reaches 30 mm; on the propagation branch (opening from
// 1.5 times the peak's opening to the end) every load within 3 % of the
// large-displacement reference and their mean within 1 %, while the
// small-strain formula is off by more than 5 % at the end (printed); every
// interlaminar point that started softening has mode mixity B below 0.01; the
// crack has grown by more than 15 mm.
#include <cmath>

#include "../finite_kinematics.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  const double E = 1e4, h = 1., b = 1., EI = E * b * h * h * h / 12.;
  const double Gc = 1.;

  std::string
  dcb_text()
  {
    return "set Dimension = 2\nset Kinematics = finite\n"
           "set Plane assumption = plane strain\n"
           "subsection Geometry\n  set Stacking sequence = 0/0\n"
           "  set Ply thicknesses = 1\n  set Ply materials = iso\n"
           "  set Cells per ply = 1\n  set Width = 1\n"
           "  set End faces by ply = true\n"
           "  subsection Laminate\n    set Length = 50\n"
           "    set Cells along length = 200\n  end\nend\n" +
           iso_material(E, 0., 1.5e-9) +
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n"
           "    set Normal strength = 5\n    set Shear strength = 10\n"
           "    set Mode I energy = 1\n    set Mode II energy = 2\n"
           "    set Initial crack min = -1, 0.9\n"
           "    set Initial crack max = 15, 1.1\n  end\nend\n"
           "subsection Boundary conditions\n  set Symmetry = 11:x, 13:x\n"
           "  set Pinned points = 0, 0.5 : y\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 12\n    set Total force = 0, 1\n"
           "    set History = t\n  end\nend\n"
           "subsection Solver\n  set Type = static\n  set End time = 1\n"
           "  subsection Static\n    set Load steps = 120\n"
           "    set Max Newton iterations = 30\n"
           "    set Linear solver = direct\n"
           "    set Path following = load point\n"
           "    set Load point displacement = 30\n  end\nend\n";
  }

  /// The large-displacement propagation curve: (opening, P, the arms'
  /// end rotation in degrees) for increasing alpha, opening increasing.
  std::vector<std::array<double, 3>>
  propagation_curve()
  {
    const double                       k = std::sqrt(Gc * b / EI);
    std::vector<std::array<double, 3>> curve;
    for (double alpha = 0.05; alpha < 3.; alpha += 0.01)
      {
        const auto   e = elastica(alpha);
        const double a = alpha * (1. - e[1]) / k;
        curve.push_back(
          {{2. * a * e[0], alpha * EI / (a * a), e[2] * 180. / M_PI}});
      }
    return curve;
  }

  /// Entry @p k (1: P, 2: end rotation) of @p curve at @p opening
  /// (linear interpolation).
  double
  load_at(const std::vector<std::array<double, 3>> &curve,
          const double                              opening,
          const unsigned int                        k = 1)
  {
    for (unsigned int i = 1; i < curve.size(); ++i)
      if (curve[i][0] >= opening)
        {
          const double w =
            (opening - curve[i - 1][0]) / (curve[i][0] - curve[i - 1][0]);
          return (1. - w) * curve[i - 1][k] + w * curve[i][k];
        }
    return curve.back()[k];
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  solver::SolidModel<2> model(model_from_text<2>(dcb_text()), MPI_COMM_WORLD);
  model.setup();
  Recorder<2>       recorder(true);
  const std::string stop = run_static_until_stop(model, recorder);
  check("the run reaches an opening of 30 mm", stop.empty());
  if (!stop.empty() && root())
    std::cout << stop << std::endl;

  const auto curve = propagation_curve();
  double     peak = 0., peak_opening = 0.;
  for (const auto &r : recorder.reports)
    if (r.applied_load[1] > peak)
      {
        peak         = r.applied_load[1];
        peak_opening = r.load_point_displacement;
      }
  double       worst = 0., mean = 0., last_small = 0.;
  unsigned int n = 0;
  for (const auto &r : recorder.reports)
    {
      const double opening = r.load_point_displacement, P = r.applied_load[1];
      if (r.increment != 0 || opening < 1.5 * peak_opening)
        continue;
      ++n;
      worst = std::max(worst, std::abs(P / load_at(curve, opening) - 1.));
      mean += P / load_at(curve, opening);
      const double small =
        std::sqrt(2. / 3. * std::pow(Gc * b, 1.5) * std::sqrt(EI) / opening);
      last_small = P / small - 1.;
    }
  const auto  &last    = recorder.reports.back();
  const double advance = last.delaminated_area / b - 15.;
  double       mixity  = 0.;
  unsigned int started = 0;
  for (const auto &p : model.interface_points())
    if (p.state.status != interface::InterfaceStatus::bonded &&
        p.state.critical_energy > 0.)
      {
        mixity = std::max(mixity, p.state.mode_mixity);
        ++started;
      }
  mixity  = dealii::Utilities::MPI::max(mixity, MPI_COMM_WORLD);
  started = dealii::Utilities::MPI::sum(started, MPI_COMM_WORLD);
  if (root())
    std::cout << std::setprecision(4) << "# peak " << peak << " N at "
              << peak_opening << " mm; at " << last.load_point_displacement
              << " mm: P = " << last.applied_load[1] << " N (reference "
              << load_at(curve, last.load_point_displacement)
              << " N), small-strain beam theory off by " << std::setprecision(2)
              << 100. * last_small << " %; crack advance " << advance << " mm; "
              << started << " points past onset; the arms' ends turned by "
              << load_at(curve, last.load_point_displacement, 2)
              << " degrees (reference)" << std::endl;
  check("propagation states recorded", n >= 40);
  if (root())
    std::cout << "# propagation branch: largest deviation from "
                 "large-displacement beam theory "
              << std::setprecision(2) << 100. * worst << " %" << std::endl;
  mean /= std::max(1u, n);
  check("propagation branch: every load within 3 % of large-displacement "
        "beam theory",
        worst < 0.03);
  check_relative("propagation branch: mean load / large-displacement beam "
                 "theory",
                 mean,
                 1.,
                 0.01);
  check("small-strain beam theory is off by more than 5 % at the end",
        std::abs(last_small) > 0.05);
  check("every point past onset in mode I (mode mixity below 0.01)",
        started > 0 && mixity < 0.01);
  check("the crack has grown by more than 15 mm", advance > 15.);
  return failures();
}
