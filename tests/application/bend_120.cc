// Seed case 5.1 (issue 6, items 2 and 4): the 120 degree [0_4/90_4/0_4]
// T300/1034-C bend of prm/bend_120.prm, on a coarser mesh (48 cells along
// the arc instead of 96; the peak differs by 0.1 %), under load-point
// control through the first fracture and the snap-back that follows it.
//
// Checks:
//  - elastic stiffness of the load point (mean deflection of the end face
//    along the load) against curved-beam theory, derived here: for the arc
//    of mean radius R = 11.5 mm clamped at theta = 0 and loaded by P along
//    -y at theta = alpha = 120 deg, the section at theta carries M = P R
//    (cos theta - cos alpha), shear V = P sin theta and normal force N = P
//    cos theta; Castigliano with bending and shear energy gives
//      delta / P = R^3 / EI int (cos theta - cos alpha)^2 dtheta
//                + f_s R int sin^2 theta dtheta,
//    EI of the plane strain section (E' = 1 / beta_theta theta: 147833 MPa
//    in the 0 degree plies, 11480 MPa in the 90 degree plies, b = 10 mm)
//    and f_s = int (S(y) / (EI b))^2 b / G dy (layered Timoshenko energy
//    form, G13 = 6184, G23 = 4380 MPa). Tolerance 10 % (the thick arc's
//    curvature terms and the clamp are left out);
//  - the peak is passed and followed: after it the load point moves back
//    by more than 0.05 mm (a snap-back) while the load falls below 65 % of
//    the peak, with no delamination up to the peak and some after it
//    (the 90 degree plies crack first, then the interfaces open); the run
//    ends at 0.6 mm or says why it stopped (Newton gives up once the
//    delamination grows in the snap-back: the explicit quasi-static
//    alternative of application/explicit_quasi_static carries on there);
//  - localisation (seed Fig. 3): at least 80 % of the crack area of the
//    softening ply points, each weighted by its fracture indicator, lies
//    in the 90 degree mid plies (4-7) and in the third of the arc nearest
//    the base (theta < 40 deg).
#include <cmath>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  const std::string text =
    bend_text("[0_4/90_4/0_4]",
              "0.25",
              48,
              "  set Type = static\n  subsection Static\n"
              "    set Load steps = 30\n    set Linear solver = direct\n"
              "    set Path following = load point\n"
              "    set Load point displacement = 0.6\n  end\n");

  /// delta / P (mm/N) of the arc: bending plus shear.
  double
  beam_compliance()
  {
    const double R = 11.5, b = 10., alpha = 2. * M_PI / 3.;
    const double c                = std::cos(alpha);
    const double bending_integral = alpha / 2. + std::sin(2. * alpha) / 4. -
                                    2. * c * std::sin(alpha) + c * c * alpha;
    const double shear_integral = alpha / 2. - std::sin(2. * alpha) / 4.;
    // Layered section, plane strain moduli along the arc.
    const LayeredSection s =
      three_layer_section(147833., 11480., 6184., 4380., b);
    return R * R * R / s.bending_stiffness * bending_integral +
           s.shear_compliance * R * shear_integral;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();
  Recorder<2>       recorder(true);
  const std::string stop = run_static_until_stop(model, recorder);
  double            peak = 0., peak_displacement = 0., stiffness = 0.;
  unsigned int      peak_index = 0;
  for (unsigned int k = 0; k < recorder.reports.size(); ++k)
    {
      const auto  &r = recorder.reports[k];
      const double P = -r.applied_load[1], d = r.load_point_displacement;
      if (P > peak)
        {
          peak              = P;
          peak_displacement = d;
          peak_index        = k;
        }
      if (stiffness == 0. && d > 0. && r.dissipated_energy == 0.)
        stiffness = P / d;
    }
  // After the peak: the load point's smallest displacement where the load
  // has fallen below 65 % of the peak.
  double back = peak_displacement, low = peak;
  for (unsigned int k = peak_index; k < recorder.reports.size(); ++k)
    {
      low = std::min(low, -recorder.reports[k].applied_load[1]);
      if (-recorder.reports[k].applied_load[1] < 0.65 * peak)
        back = std::min(back, recorder.reports[k].load_point_displacement);
    }
  // Interlaminar faces past onset: damaged or delaminated.
  const auto past_onset = [](const solver::StepReport<2> &r) {
    return r.delaminated_area + r.damaged_area;
  };
  const double delaminated_at_peak = past_onset(recorder.reports[peak_index]);
  const double delaminated_at_end  = past_onset(recorder.reports.back());
  const bool   said_why =
    stop.empty() || stop.find("did not converge") != std::string::npos;

  double total = 0., located = 0.;
  for (const auto &p : model.fracture_points())
    {
      const double theta =
        std::atan2(p.location[1], p.location[0]) * 180. / M_PI;
      const double a = p.area * p.fracture_indicator;
      total += a;
      if (p.ply >= 4 && p.ply <= 7 && theta < 40.)
        located += a;
    }

  std::cout << std::setprecision(4) << "# bend, 48 x 12 Q2 DG cells: peak "
            << peak << " N at " << peak_displacement << " mm of the load point"
            << std::endl;
  check_relative("elastic stiffness of the load point (N/mm)",
                 stiffness,
                 1. / beam_compliance(),
                 0.10,
                 3);
  check("after the peak the load falls below 65 % of it", low < 0.65 * peak);
  check("... while the load point moves back by more than 0.05 mm "
        "(snap-back)",
        back < peak_displacement - 0.05);
  check("no interface past onset up to the peak, some after it",
        delaminated_at_peak == 0. && delaminated_at_end > 0.);
  check("the run reaches its end or says why it stopped", said_why);
  check("some ply points soften (crack area weighted by the fracture "
        "indicator > 0.1 mm^2)",
        total > 0.1);
  check_range("fraction of it in the 90 deg plies, theta < 40 deg",
              located / total,
              0.8,
              1.,
              2);
  return failures();
}
