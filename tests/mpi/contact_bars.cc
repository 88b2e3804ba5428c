// Two elastic bars colliding (issue 5, benchmarks.md "bar impact"): two
// independently meshed steel bars (E = 200 GPa, nu = 0, rho = 7.85e-9
// t/mm^3, plane stress, 20 x 1 mm each, 80 x 1 Q1 cells, width 1 mm), 1 um
// apart, move towards each other at v = 1 m/s each and touch at
// t0 = 1 um / (2 v). The
// only coupling is penalty contact between the two end faces (boundary ids
// 21 and 22), paired by the global search. One-dimensional wave theory:
// the contact lasts 2 L / c (c = sqrt(E / rho)) and the interface stress is
// rho c v, after which the bars fly apart with reversed velocities.
// Stiffness-proportional damping beta = 5e-9 s (damping ratio beta omega / 2
// = 0.15 at the mesh's highest frequency omega = 2 / dt, below 0.001 at the
// bars' fundamental) takes the ringing of the discrete wave fronts, which
// otherwise makes the contact chatter as the release wave arrives.
// Checked: the contact duration within 2 time steps of 2 L / c; the mean
// contact force over the middle half of the contact within 2 % of
// rho c v A; both bars' faces carry equal and opposite forces (1e-9); the
// energy balance (kinetic + internal + contact - initial) within 1 % of the
// initial kinetic energy; one search, no late pairs. On 1 and 2 ranks (the
// bars then sit on different ranks).
#include <cmath>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const double L = 20., v = 1000., E = 200000., rho = 7.85e-9;
  const double c = std::sqrt(E / rho), duration = 2. * L / c;
  const double gap = 1e-3, t0 = gap / (2. * v);
  write_blocks_mesh(
    "bars.msh",
    {{0., 0., L, 1., (unsigned int)(4 * L), 1, 1, 0, 21, 0, 0},
     {L + gap, 0., L, 1., (unsigned int)(4 * L), 1, 2, 22, 0, 0, 0}});
  const std::string text =
    "set Dimension = 2\nset Plane assumption = plane stress\n"
    "subsection Geometry\n  set Type = gmsh\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 1\n  set Ply materials = steel\n"
    "  set Width = 1\n  subsection Gmsh\n    set Mesh file = bars.msh\n"
    "    set Ply physical groups = 1, 2\n  end\nend\n" +
    steel_material_text() +
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Initial conditions\n"
    "  set Velocity = if(x < " +
    dealii::Utilities::to_string(L + 0.5 * gap) +
    ", 1000, -1000); 0\nend\n"
    "subsection Contact\n  set Surfaces = 21, 22\nend\n"
    "subsection Solver\n  set Type = explicit\n  set End time = " +
    dealii::Utilities::to_string(t0 + 1.25 * duration) +
    "\n  subsection Explicit\n    set Rayleigh beta = " + "5e-9" +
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
  // Contact from t0 until the separation between the last step in contact
  // and the next one.
  const double measured = last + 0.5 * dt - t0;
  if (root())
    std::cout << "2 L / c = " << std::setprecision(4) << duration
              << " s, time step " << dt << " s (" << duration / dt
              << " steps); first step in contact " << std::setprecision(3)
              << first / dt << ", t0 = " << t0 / dt << " steps" << std::endl;
  check_range("contact duration - 2 L / c (time steps)",
              (measured - duration) / dt,
              -2.,
              2.,
              2);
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
  check_range("largest |F_21 + F_22| (N)", balance, 0., 1e-9, 2);
  check_range("energy balance error / initial kinetic energy",
              energy_error / initial,
              0.,
              0.01,
              2);
  const auto &end = recorder.reports.back();
  check("one search, no late pairs",
        end.contact_searches == 1 && end.late_contact_pairs == 0);
  return failures();
}
