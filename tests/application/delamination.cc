// One interlaminar interface in the FE/DE model (issue 4, items 4 and 5,
// partial): two 0.25 mm plies, both DE (FE_DGQ, interior penalty), the
// interface between them with the extrinsic bilinear law (IM7/8552: N =
// 62.3 MPa, G_Ic = 0.277 N/mm), pulled apart in mode I under displacement
// control, unloaded to a small opening and reloaded (2-D plane strain,
// static Newton with GMRES).
//
// Checks: the peak reaction is N * area within 1 % (the law starts from
// the traction of the load step at which the quadratic criterion holds, so
// the peak overshoots N by up to one load increment); the interface
// separates completely (reaction below 1e-8 N) and does not re-bond on
// reloading; the energy dissipated by the interface equals the work of the
// support, and both equal G_c * area (benchmarks.md, 0.5 %).
#include "../tests.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        text =
    "set Dimension = 2\nset Plane assumption = plane strain\n"
    "subsection Geometry\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
    "  set Width = 1\n  subsection Laminate\n    set Length = 1\n"
    "    set Cells along length = 1\n  end\nend\n"
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Discrete elements\n  set Region = all\n"
    "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
    "subsection Boundary conditions\n  set Clamped = 2\n"
    "  set Prescribed displacement = 3:y:0.02:if(t<0.5, 2*t, if(t<0.75, "
    "1-(t-0.5)*3.6, 0.1+(t-0.75)*3.6))\nend\n"
    "subsection Solver\n  set Type = static\n"
    "  subsection Static\n    set Load steps = 400\n"
    "    set Max Newton iterations = 30\n  end\nend\n";
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();
  Recorder<2> recorder(true);
  const auto  summary = solver::run_static(model, recorder);

  double peak = 0., after_failure = 0., after_reload = 0.;
  for (const auto &r : recorder.reports)
    {
      const double R = r.reactions.at(3)[1];
      peak           = std::max(peak, R);
      if (r.time > 0.3 && r.time <= 0.5)
        after_failure = std::max(after_failure, std::abs(R));
      if (r.time > 0.75)
        after_reload = std::max(after_reload, std::abs(R));
    }
  const auto  &last = recorder.reports.back();
  const double N = 62.3, Gc = 0.277;
  std::cout << "# Mode I, one interlaminar interface: " << summary.steps
            << " load steps, " << summary.linear_solver << std::endl;
  check_relative("peak reaction = N * area (N)", peak, N, 0.01, 4);
  check_range("reaction after separation (N)", after_failure, 0., 1e-8, 1);
  check_range(
    "reaction on reloading: no re-bonding (N)", after_reload, 0., 1e-8, 1);
  check_relative("dissipated energy = work of the support (mJ)",
                 last.dissipated_energy,
                 last.external_work,
                 0.005,
                 4);
  check_relative("dissipated energy = G_c * area (mJ)",
                 last.dissipated_energy,
                 Gc,
                 0.005,
                 4);

  // Closing the separated faces into contact and opening them again: the
  // step that first closes the gap fails (contact switches on) and is cut
  // back, then the run recovers; contact pushes back (compressive
  // reaction), the faces never pull, and the contact work is given back
  // on reopening, so the work of the support returns to G_c * area.
  std::string closing = text;
  closing.replace(closing.find("0.1+(t-0.75)*3.6"), 16, "-0.5+(t-0.75)*3");
  closing.replace(closing.find("1-(t-0.5)*3.6"), 13, "1-(t-0.5)*6");
  solver::SolidModel<2> model2(model_from_text<2>(closing), MPI_COMM_WORLD);
  model2.setup();
  Recorder<2> recorder2(true);
  const auto  summary2         = solver::run_static(model2, recorder2);
  double      most_compressive = 0., most_tensile_after = 0.;
  for (const auto &r : recorder2.reports)
    {
      const double R = r.reactions.at(3)[1];
      if (r.time > 0.3)
        {
          most_compressive   = std::min(most_compressive, R);
          most_tensile_after = std::max(most_tensile_after, R);
        }
    }
  std::cout << "# Closing into contact and reopening" << std::endl;
  check("load increments cut back and recovered (run completed)",
        summary2.cutbacks > 0 && summary2.steps == 400);
  check("contact pushes back while closed (compressive reaction)",
        most_compressive < -1.);
  check_range("no tension across the failed interface (N)",
              most_tensile_after,
              0.,
              1e-8,
              1);
  check_relative("work of the support after reopening = G_c * area (mJ)",
                 recorder2.reports.back().external_work,
                 Gc,
                 0.005,
                 4);
  return failures();
}
