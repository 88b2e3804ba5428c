// Two elastic bars colliding (issue 5, contact and
// dynamics): two independently meshed T300/1034-C bars along the fibres
// (E1 = 146.8 GPa, rho = 1.55e-9 t/mm^3, plane stress, 100 x 1 mm each,
// 400 x 1 Q1 cells, width 1 mm), 1 um apart, approach each other at
// v = 1 m/s each (2 m/s closing speed) and touch at t0 = 1 um / (2 v). The
// only coupling is penalty contact between the two end faces (boundary ids
// 21 and 22), paired by the global search. One-dimensional wave theory:
// the contact lasts 2 L / c = 20.55 us (c = sqrt(E1 / rho)) at the stress
// rho c v_rel / 2 = 15.08 MPa, after which the bars fly apart with
// reversed velocities.
// Stiffness-proportional damping beta = 1e-9 s (damping ratio
// beta omega / 2 = 0.09 at the mesh's highest frequency omega = 2 / dt,
// 8e-5 at the bars' fundamental) takes the ringing of the discrete wave
// fronts, which otherwise makes the contact open early while the release
// wave arrives: without it the contact ended 3.3 steps early (10 steps on
// 200 cells per bar).
// Run twice: with the stiff undamped penalty (Penalty factor = 3, Normal
// damping ratio = 0), which follows the wave fronts, and with the Contact
// defaults (factor 0.1, damping ratio 0.2), whose compliance lengthens the
// contact (by 1.4 % here).
// Checked: the contact duration within 2 time steps of 2 L / c (stiff) or
// within 2 % of it (defaults); the mean
// contact force over the middle half of the contact within 2 % of
// rho c v A; both bars' faces carry equal and opposite forces (1e-9); the
// energy balance (kinetic + internal + contact - initial) within 1 % of the
// initial kinetic energy; one search, no late pairs. On 1 and 2 ranks (the
// bars then sit on different ranks).
#include <cmath>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

namespace
{
  /// The collision with the contact settings @p contact (lines of the
  /// Contact subsection); the duration within @p duration_steps time
  /// steps of 2 L / c, or within @p duration_fraction of it.
  void
  collide(const std::string &title,
          const std::string &contact,
          const double       duration_steps,
          const double       duration_fraction)
  {
    const double       L = 100., v = 1000., E = 146800., rho = 1.55e-9;
    const double       c = std::sqrt(E / rho), duration = 2. * L / c;
    const double       gap = 1e-3, t0 = gap / (2. * v);
    const unsigned int cells = 400;
    write_blocks_mesh("bars.msh",
                      {{0., 0., L, 1., cells, 1, 1, 0, 21, 0, 0},
                       {L + gap, 0., L, 1., cells, 1, 2, 22, 0, 0, 0}});
    const std::string text =
      "set Dimension = 2\nset Plane assumption = plane stress\n"
      "subsection Geometry\n  set Type = gmsh\n  set Stacking sequence = "
      "0/0\n"
      "  set Ply thicknesses = 1\n"
      "  set Width = 1\n  subsection Gmsh\n    set Mesh file = bars.msh\n"
      "    set Ply physical groups = 1, 2\n  end\nend\n"
      "subsection Finite elements\n  set Degree = 1\nend\n"
      "subsection Initial conditions\n"
      "  set Velocity = if(x < " +
      dealii::Utilities::to_string(L + 0.5 * gap) +
      ", 1000, -1000); 0\nend\n"
      "subsection Contact\n  set Surfaces = 21, 22\n" +
      contact +
      "end\n"
      "subsection Solver\n  set Type = explicit\n  set End time = " +
      dealii::Utilities::to_string(t0 + 1.25 * duration) +
      "\n  subsection Explicit\n    set Rayleigh beta = " + "1e-9" +
      "\n  end\nend\n";
    solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<2>  recorder(true);
    const auto   summary = solver::run_explicit(model, recorder);
    const double dt      = summary.time_step;

    double first = -1., last = -1., energy_error = 0., balance = 0.;
    double initial = 0.;
    for (const auto &r : recorder.reports)
      {
        if (r.contact_points > 0)
          {
            if (first < 0.)
              first = r.time;
            last = r.time;
          }
        initial       = r.initial_energy;
        energy_error  = std::max(energy_error, r.energy_error());
        const auto &f = r.contact_forces;
        balance       = std::max(balance, (f.at(21) + f.at(22)).norm());
      }
    // Contact from t0 until the separation between the last step in
    // contact and the next one.
    const double measured = last + 0.5 * dt - t0;
    if (root())
      std::cout << "# " << title << "\n2 L / c = " << std::setprecision(4)
                << duration << " s, time step " << dt << " s (" << duration / dt
                << " steps); first step in contact " << std::setprecision(3)
                << first / dt << ", t0 = " << t0 / dt << " steps" << std::endl;
    if (duration_steps > 0.)
      check_range("contact duration - 2 L / c (time steps)",
                  (measured - duration) / dt,
                  -duration_steps,
                  duration_steps,
                  2);
    else
      check_relative(
        "contact duration (s)", measured, duration, duration_fraction, 3);
    double sum = 0.;
    int    n   = 0;
    for (const auto &r : recorder.reports)
      if (r.time > t0 + 0.25 * duration && r.time < t0 + 0.75 * duration)
        {
          sum += r.contact_forces.at(22)[0];
          ++n;
        }
    check_relative("mean contact force over the middle half (N)",
                   sum / n,
                   rho * c * v * 1.,
                   0.02,
                   4);
    check("equal and opposite forces on the two end faces (|F_21 + F_22| < "
          "1e-9 N)",
          balance < 1e-9);
    check_range("energy balance error / initial kinetic energy",
                energy_error / initial,
                0.,
                0.01,
                2);
    const auto &end = recorder.reports.back();
    check("one search, no late pairs",
          end.contact_searches == 1 && end.late_contact_pairs == 0);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  collide("stiff undamped penalty (Penalty factor = 3, Normal damping "
          "ratio = 0)",
          "  set Penalty factor = 3\n  set Normal damping ratio = 0\n",
          2.,
          0.);
  collide("the Contact defaults", "", 0., 0.02);
  return failures();
}
