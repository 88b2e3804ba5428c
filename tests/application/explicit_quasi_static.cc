// Issue 6, items 1 and 5: the explicit quasi-static alternative against
// the implicit Newton on the same bend. The coarse 120 degree bend of
// tests.h (24 x 3 Q2 DG cells, the whole bend DE, bilinear interlaminar
// law, Hoffman plies with softening) is driven by its load point to
// 0.65 mm:
//  - implicitly: Path following = load point, 26 steps; its peak load;
//  - explicitly: Solver/Explicit/Quasi-static/Load point displacement over
//    3e-4 s (the first bending period of the bend is about 1.1e-4 s: the
//    load point's velocity ramps up over that time, so the ramp leaves no
//    vibration of the first mode), mass-proportional damping of 5 % of
//    critical in that mode (alpha = 2 zeta omega_1 = 5600 1/s), the load
//    low-pass filtered with a 2e-6 s time constant.
// Checks:
//  - the explicit peak is within 5 % of the implicit one (issue 6);
//  - the explicit run is quasi-static: its kinetic energy at the peak is
//    below 5 % of the internal energy;
//  - its energy balance W_ext = E_int + E_kin + W_damp holds within 1 % of
//    the largest internal energy over the whole run, the fracture
//    included;
//  - both runs lose more than 30 % of the peak load after it (the 90
//    degree plies crack and the 0 degree plies carry on);
//  - Mass scaling = 4 doubles the estimated stable step (1e-9).
#include "../tests.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  double implicit_peak = 0., implicit_after = 0.;
  {
    solver::SolidModel<2> model(
      model_from_text<2>(coarse_bend_text(
        "  set Type = static\n  subsection Static\n"
        "    set Load steps = 26\n    set Linear solver = direct\n"
        "    set Path following = load point\n"
        "    set Load point displacement = 0.65\n  end\n")),
      MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    // Past the peak Newton may give up: the peak is what is compared.
    run_static_until_stop(model, recorder);
    unsigned int peak_index = 0;
    for (unsigned int k = 0; k < recorder.reports.size(); ++k)
      if (-recorder.reports[k].applied_load[1] > implicit_peak)
        {
          implicit_peak = -recorder.reports[k].applied_load[1];
          peak_index    = k;
        }
    implicit_after = implicit_peak;
    for (unsigned int k = peak_index; k < recorder.reports.size(); ++k)
      implicit_after =
        std::min(implicit_after, -recorder.reports[k].applied_load[1]);
  }

  // Mass scaling by 4 doubles the stable step (and every period).
  double stable_step[2];
  for (unsigned int k = 0; k < 2; ++k)
    {
      solver::SolidModel<2> scaled(
        model_from_text<2>(coarse_bend_text(
          std::string("  set Type = explicit\n  set End time = 3e-4\n"
                      "  subsection Explicit\n"
                      "    subsection Quasi-static\n"
                      "      set Mass scaling = ") +
          (k == 0 ? "1" : "4") + "\n    end\n  end\n")),
        MPI_COMM_WORLD);
      scaled.setup();
      stable_step[k] = solver::estimate_critical_time_step(scaled, 60);
    }

  solver::SolidModel<2> model(
    model_from_text<2>(coarse_bend_text(
      "  set Type = explicit\n  set End time = 3e-4\n"
      "  subsection Explicit\n    set Rayleigh alpha = 5600\n"
      "    subsection Quasi-static\n"
      "      set Load point displacement = 0.65\n"
      "      set Ramp time = 1.1e-4\n      set Load filter time = 2e-6\n"
      "    end\n  end\n")),
    MPI_COMM_WORLD);
  model.setup();
  Recorder<2>                   recorder(true);
  const solver::ExplicitSummary s = solver::run_explicit(model, recorder);
  double                        explicit_after = s.peak_load;
  double                        max_error = 0., max_internal = 0.;
  for (const auto &r : recorder.reports)
    {
      if (r.load_point_displacement > s.peak_load_point_displacement)
        explicit_after = std::min(explicit_after, -r.applied_load[1]);
      max_error    = std::max(max_error, std::abs(r.energy_error()));
      max_internal = std::max(max_internal, r.internal_energy);
    }

  std::cout << std::setprecision(4) << "# implicit peak " << implicit_peak
            << " N; explicit peak " << s.peak_load << " N at "
            << s.peak_load_point_displacement << " mm" << std::endl;
  check_relative("stable step with Mass scaling = 4 / without",
                 stable_step[1] / stable_step[0],
                 2.,
                 1e-9,
                 6);
  check("the implicit run loses more than 30 % of its peak after it",
        implicit_after < 0.7 * implicit_peak);
  check_relative("explicit quasi-static peak load (N) against the implicit",
                 s.peak_load,
                 implicit_peak,
                 0.05,
                 3);
  check_range("explicit kinetic / internal energy at the peak",
              s.kinetic_ratio_at_peak,
              0.,
              0.05,
              2);
  check_range("largest energy balance error / largest internal energy",
              max_error / max_internal,
              0.,
              0.01,
              2);
  check("the explicit run loses more than 30 % of its peak after it",
        explicit_after < 0.7 * s.peak_load);
  return failures();
}
