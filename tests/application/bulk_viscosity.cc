// Bulk viscosity (issue 5, item 3): a shock along the fibres of a
// T300/1034-C strip (2-D plane stress, 200 x 1 mm, 800 x 1 Q1 cells, rho =
// 1.55e-9 t/mm^3): the end x = 0 is pushed in at v0 = 1000 mm/s from t = 0
// (a velocity step), explicit to 1.4e-5 s, probes at x = 50 and 100 mm.
// Closed form (bar theory): the front runs at c = sqrt(E11 / rho) =
// 9.7319e6 mm/s, and behind it the particle velocity is v0.
//  - Without bulk viscosity the lumped-mass central differences ring
//    behind the front: the probe's velocity overshoots v0 (the run's
//    premise, printed and required above 1.1 v0).
//  - With c_1 = 0.06, c_2 = 1.5:
//    - the overshoot above v0 is at most half of that without;
//    - the mean velocity from 2 us after the front to the end is v0 within
//      2 %, and the front speed between the probes (where the velocity
//      first passes v0 / 2) is c within 1 %: the viscosity damps the
//      ringing, not the wave;
//    - the energy balance E_kin + E_int + W_damping = W_ext closes within
//      0.5 % of W_ext, with the viscous work W_damping > 0;
//    - the estimated stable step is that without, times sqrt(1 + c_1^2) -
//      c_1 (the damping ratio c_1 at the highest frequency), to 1e-9.
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  constexpr double v0 = 1000.; // mm/s

  std::string
  strip_text(const double linear, const double quadratic)
  {
    return "set Dimension = 2\nset Plane assumption = plane stress\n"
           "subsection Geometry\n  set Stacking sequence = 0\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
           "  set Width = 1\n"
           "  subsection Laminate\n    set Length = 200\n"
           "    set Cells along length = 800\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Boundary conditions\n"
           "  set Prescribed displacement = 0:x:1000:t\nend\n"
           "subsection Solver\n  set Type = explicit\n"
           "  set End time = 1.4e-5\n"
           "  subsection Explicit\n    set Bulk viscosity linear = " +
           dealii::Utilities::to_string(linear) +
           "\n    set Bulk viscosity quadratic = " +
           dealii::Utilities::to_string(quadratic) +
           "\n  end\nend\n"
           "subsection Output\n  set Probe points = 50, 0.5; 100, 0.5\nend\n";
  }

  struct Run
  {
    double peak_velocity = 0.; // at the first probe (mm/s)
    double mean_velocity = 0.; // there, from 2 us after the front (mm/s)
    double front_speed   = 0.; // between the probes (mm/s)
    double energy_error  = 0.; // relative to W_ext at the end
    double damping_work  = 0.; // mJ
    double stable_step   = 0.; // s
  };

  Run
  run(const double linear, const double quadratic)
  {
    solver::SolidModel<2> model(
      model_from_text<2>(strip_text(linear, quadratic)), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    const auto  summary = solver::run_explicit(model, recorder);
    const auto &r       = recorder.reports;

    // Probe velocities between recorded steps, and the time where each
    // first passes v0 / 2.
    Run    result;
    double front[2] = {0., 0.};
    for (unsigned int p = 0; p < 2; ++p)
      for (unsigned int k = 1; k < r.size() && front[p] == 0.; ++k)
        {
          const double dt = r[k].time - r[k - 1].time;
          const double v  = (r[k].probes[p][0] - r[k - 1].probes[p][0]) / dt;
          if (v >= 0.5 * v0)
            front[p] = 0.5 * (r[k].time + r[k - 1].time);
        }
    double sum = 0., duration = 0.;
    for (unsigned int k = 1; k < r.size(); ++k)
      {
        const double dt      = r[k].time - r[k - 1].time;
        const double v       = (r[k].probes[0][0] - r[k - 1].probes[0][0]) / dt;
        result.peak_velocity = std::max(result.peak_velocity, v);
        if (r[k - 1].time >= front[0] + 2e-6)
          {
            sum += v * dt;
            duration += dt;
          }
      }
    result.mean_velocity = sum / duration;
    result.front_speed   = 50. / (front[1] - front[0]);
    result.energy_error  = r.back().energy_error() / r.back().external_work;
    result.damping_work  = r.back().damping_work;
    result.stable_step   = summary.estimated_critical_time_step;
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                             c1 = 0.06, c2 = 1.5;
  const Run                                plain   = run(0., 0.);
  const Run                                viscous = run(c1, c2);

  check_range("peak velocity behind the front without bulk viscosity / v0",
              plain.peak_velocity / v0,
              1.1,
              10.,
              3);
  check_range("overshoot with bulk viscosity / overshoot without",
              (viscous.peak_velocity - v0) / (plain.peak_velocity - v0),
              0.,
              0.5,
              2);
  check_relative("mean particle velocity behind the front with bulk "
                 "viscosity (mm/s)",
                 viscous.mean_velocity,
                 v0,
                 0.02);
  std::cout << "# front speed without bulk viscosity (mm/s): "
            << std::setprecision(5) << plain.front_speed << std::endl;
  check_relative("front speed with bulk viscosity (mm/s)",
                 viscous.front_speed,
                 9.7319e6,
                 0.01);
  check_range("energy balance error with bulk viscosity / W_ext",
              viscous.energy_error,
              0.,
              0.005,
              1);
  check("the bulk viscosity does work (W_damping > 0)",
        viscous.damping_work > 0.);
  check_relative("stable step with c_1 / without",
                 viscous.stable_step / plain.stable_step,
                 std::sqrt(1. + c1 * c1) - c1,
                 1e-9);
  return failures();
}
