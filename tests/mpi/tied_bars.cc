// Independently meshed bodies tied by the search (issue 5, item 2;
// Contact/Tied surfaces): a T300/1034-C bar along the fibres (plane
// stress, 200 x 1 mm, width 1 mm) made of two meshes that share no nodes:
// x < 100 mm with 400 x 2 Q1 cells (0.25 x 0.5 mm), x > 100 mm with
// 235 x 1 cells (0.426 x 1 mm, 1.7 times longer; the interface vertices do
// not coincide). The end faces at x = 100 are tied. A smooth step of
// 0.01 mm (smoothstep over 2 us) is prescribed at x = 0, as in
// application/explicit_dynamics.
// Checked:
//  - every Gauss point of the finer tied surface found its partner at
//    t = 0 (the tie couples the two cells like a shared FE-DE face);
//  - the wave crosses the tie: the bar speed from the half-amplitude
//    arrivals at x = 50 and x = 150 mm equals sqrt(E1 / rho) =
//    9.7319e6 mm/s within 0.3 % (the single-mesh tolerance);
//  - it crosses undisturbed: at x = 150 mm the displacement behind the
//    front (t = 20 us, before the reflection from the free end returns)
//    is the prescribed 0.01 mm within 1 %;
//  - the energy balance (kinetic + internal energy, the tie's included, -
//    work of the support) within 0.5 % of the largest energy.
// On 1 and 2 ranks.
#include <cmath>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  write_blocks_mesh("tied_bars.msh",
                    {{0., 0., 100., 1., 400, 2, 1, 11, 21, 0, 0},
                     {100., 0., 100., 1., 235, 1, 2, 22, 0, 0, 0}});
  const std::string text =
    "set Dimension = 2\nset Plane assumption = plane stress\n"
    "subsection Geometry\n  set Type = gmsh\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 1\n  set Width = 1\n"
    "  subsection Gmsh\n    set Mesh file = tied_bars.msh\n"
    "    set Ply physical groups = 1, 2\n  end\nend\n"
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Boundary conditions\n"
    "  set Prescribed displacement = 11:x:0.01:smoothstep(2e-6)\nend\n"
    "subsection Contact\n  set Tied surfaces = 21:22\nend\n"
    "subsection Solver\n  set Type = explicit\n  set End time = 2e-5\nend\n"
    "subsection Output\n  set Probe points = 50, 0.5; 150, 0.5\nend\n";
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();
  Recorder<2> recorder(true);
  solver::run_explicit(model, recorder);

  const auto &end = recorder.reports.back();
  // The finer surface (two 0.5 mm faces on the left, 2 Gauss points each)
  // carries the tied points.
  check("all Gauss points of the finer tied surface tied (" +
          std::to_string(end.tied_points) + ")",
        end.tied_points == 2 * 2);
  const double speed = 100. / (arrival(recorder, 1) - arrival(recorder, 0));
  check_relative("bar speed across the tie (mm/s)",
                 speed,
                 std::sqrt(146800. / 1.55e-9),
                 0.003);
  check_relative("displacement behind the front at x = 150 mm, t = 20 us (mm)",
                 end.probes[1][0],
                 0.01,
                 0.01,
                 4);
  double max_energy = 0., max_error = 0.;
  for (const auto &r : recorder.reports)
    {
      max_energy = std::max(
        {max_energy, r.kinetic_energy, r.internal_energy, r.external_work});
      max_error = std::max(max_error, r.energy_error());
    }
  check_range("energy balance error / largest energy",
              max_error / max_energy,
              0.,
              0.005,
              2);
  return failures();
}
