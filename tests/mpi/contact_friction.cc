// Coulomb friction between independently meshed bodies (issue 5,
// stick-slip): a steel block (2 x 1 mm, 10 x 5 Q1 cells)
// rests on a clamped steel base (4 x 1 mm, 16 x 4 cells: the meshes do not
// match along the contact). A normal force N = 100 N on the block's top
// rises smoothly over 10 us and stays; a tangential force T = 1.5 mu N
// (t - 10 us) / 30 us follows. mu = 0.3. The block may only slide once
// T reaches mu N (at t = 30 us).
// Checked:
//  - while T < 0.9 mu N the block sticks: its displacement relative to the
//    base (probes just above and below the contact) stays below the
//    elastic shear displacement bound T h / (G A) x 3 and not all contact
//    points slip;
//  - gross sliding (every contact point slipping) begins when T / (mu N)
//    is within 5 % of 1;
//  - once sliding, the tangential contact force equals mu times the
//    normal contact force within 1 %;
//  - the friction dissipation is positive and below the work of T;
//  - the same with mu = 0: the block slides from the first tangential
//    load: its displacement relative to the base exceeds 1e-3 mm (more
//    than the stick bound above) by T = 0.5 mu N.
// On 1 and 2 ranks.
#include <cmath>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

namespace
{
  const double N = 100., mu = 0.3, G = 100000.;

  std::string
  block_text(const double friction)
  {
    // T(t) = 1.5 mu N (t - 1e-5) / 3e-5 as a traction on the 2 mm top.
    const double traction = 1.5 * mu * N / 2.;
    return "set Dimension = 2\nset Plane assumption = plane stress\n"
           "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = 0/0\n  set Ply thicknesses = 1\n"
           "  set Ply materials = steel\n  set Width = 1\n"
           "  subsection Gmsh\n    set Mesh file = blocks.msh\n"
           "    set Ply physical groups = 1, 2\n  end\nend\n" +
           steel_material_text() +
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Boundary conditions\n  set Clamped = 30\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 42\n    set Patch center = 2, 2\n"
           "    set Patch size = 4, 1\n    set Total force = 0, -100\n"
           "    set History = smoothstep(1e-5)\n  end\n"
           "  subsection Boundary traction\n    set Boundary id = 42\n"
           "    set Traction = " +
           dealii::Utilities::to_string(traction) +
           "; 0\n    set History = if(t < 1e-5, 0, (t - 1e-5) / 3e-5)\n"
           "  end\nend\n"
           "subsection Contact\n  set Surfaces = 31, 41\n"
           // The stiff undamped penalty: the onset against the rigid
           // Coulomb law (the default, 30 times softer stick spring lets
           // the block creep: onset at 1.08 mu N).
           "  set Penalty factor = 3\n  set Normal damping ratio = 0\n"
           "  set Friction coefficient = " +
           dealii::Utilities::to_string(friction) +
           "\nend\n"
           "subsection Solver\n  set Type = explicit\n  set End time = 4e-5\n"
           "  subsection Explicit\n    set Rayleigh alpha = 1e6\n  end\nend\n"
           "subsection Output\n  set Probe points = 2, 1.05; 2, 0.95\nend\n";
  }

  /// T / (mu N) at time t.
  double
  load_ratio(const double t)
  {
    return t < 1e-5 ? 0. : 1.5 * (t - 1e-5) / 3e-5;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  write_blocks_mesh("blocks.msh",
                    {{0., 0., 4., 1., 16, 4, 1, 0, 0, 30, 31},
                     {1., 1., 2., 1., 10, 5, 2, 0, 0, 41, 42}});

  {
    solver::SolidModel<2> model(model_from_text<2>(block_text(mu)),
                                MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    solver::run_explicit(model, recorder);

    double stick_slip = 0., onset = -1., coulomb_error = 0.;
    bool   all_slipping_early = false;
    for (const auto &r : recorder.reports)
      {
        const double ratio = load_ratio(r.time);
        const double relative =
          r.probes[0][0] - r.probes[1][0]; // block - base (mm)
        const auto &f = r.contact_forces.at(41);
        const bool  all_slip =
          r.contact_points > 0 && r.slipping_points == r.contact_points;
        if (ratio < 0.9 && r.time > 1e-5)
          {
            stick_slip         = std::max(stick_slip, std::abs(relative));
            all_slipping_early = all_slipping_early || all_slip;
          }
        if (onset < 0. && r.time > 1e-5 && all_slip)
          onset = ratio;
        if (onset > 0. && ratio > 1.1)
          coulomb_error =
            std::max(coulomb_error,
                     std::abs(std::abs(f[0]) - mu * std::abs(f[1])) /
                       (mu * std::abs(f[1])));
      }
    // Elastic bound: the shear of block and base under T = 0.9 mu N.
    const double bound = 3. * 0.9 * mu * N * 2. / (G * 2.);
    check_range("largest relative displacement while T < 0.9 mu N (mm)",
                stick_slip,
                0.,
                bound,
                2);
    check("not every contact point slips while T < 0.9 mu N",
          !all_slipping_early);
    check_range(
      "T / (mu N) at the onset of gross sliding", onset, 0.95, 1.05, 3);
    check_range("|F_t - mu F_n| / (mu F_n) while sliding (T > 1.1 mu N)",
                coulomb_error,
                0.,
                0.01,
                2);
    const auto &end = recorder.reports.back();
    check_range("friction dissipation (mJ)",
                end.friction_dissipation,
                1e-12,
                end.external_work,
                2);
  }

  {
    solver::SolidModel<2> model(model_from_text<2>(block_text(0.)),
                                MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    solver::run_explicit(model, recorder);
    double relative = 0.;
    for (const auto &r : recorder.reports)
      if (load_ratio(r.time) <= 0.5)
        relative = r.probes[0][0] - r.probes[1][0];
    check_range("mu = 0: relative displacement at T = 0.5 mu N (mm)",
                relative,
                1e-3,
                1.,
                2);
  }
  return failures();
}
