// Opened DE faces in the global contact search (issue 5, item 1;
// Contact/Opened DE faces): the colliding bars of mpi/contact_bars as ONE
// mesh. Two T300/1034-C bars along the fibres (plane stress, 100 x 1 mm
// each, 400 x 1 Q1 DE cells, width 1 mm) are two plies of one Gmsh mesh
// that share the nodes at x = 100 mm; their interface is a starter crack
// over its whole area (failed from the start), so after the first step it
// is an opened DE face. Its law then no longer acts: the bars meet only
// through the contact search, which must pair the two sides of the opened
// face (they share all vertices) while excluding the faces of cells that
// share a vertex otherwise. The bars approach each other at v = 1 m/s
// each from t = 0 (touching). One-dimensional wave theory: the contact
// lasts 2 L / c = 20.55 us at rho c v A = 15.08 N, after which the bars
// fly apart. Stiffness-proportional damping beta = 1e-9 s as in
// mpi/contact_bars.
// Checked: the interface is an opened face in the search (its sides under
// the ids 200 and 201) from the second step on; the contact duration within 2
// time steps of 2 L / c; the mean contact force over the middle half of the
// contact within 2 % of rho c v A; the two sides' forces balance within 1e-4
// of it (the Poisson expansion tilts their normals slightly apart, so the two
// passes differ to second order); the bars separate afterwards (no contact
// in the last quarter); the energy balance within 1 % of the initial kinetic
// energy. On 1 and 2 ranks.
#include <cmath>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const double       L = 100., v = 1000., E = 146800., rho = 1.55e-9;
  const double       c = std::sqrt(E / rho), duration = 2. * L / c;
  const unsigned int cells = 400;
  // Rows of the block run along x (position(s, t) = (2 L t, 1 - s)).
  std::vector<unsigned int> tags(2 * cells, 1);
  std::fill(tags.begin() + cells, tags.end(), 2);
  write_grid_mesh("opened_bars.msh",
                  {{1,
                    2 * cells,
                    [L](double s, double t) {
                      return dealii::Point<2>(2. * L * t, 1. - s);
                    },
                    tags,
                    0,
                    0,
                    0,
                    0}});
  const std::string text =
    "set Dimension = 2\nset Plane assumption = plane stress\n"
    "subsection Geometry\n  set Type = gmsh\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 1\n"
    "  set Width = 1\n  subsection Gmsh\n    set Mesh file = opened_bars.msh\n"
    "    set Ply physical groups = 1, 2\n  end\nend\n"
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Discrete elements\n  set Region = all\n"
    "  subsection Interlaminar\n    set Law = bilinear\n"
    "    set Initial crack min = 99, -1\n"
    "    set Initial crack max = 101, 2\n  end\nend\n"
    "subsection Initial conditions\n"
    "  set Velocity = if(x < 100, 1000, -1000); 0\nend\n"
    "subsection Contact\n  set Opened DE faces = true\n"
    // The stiff undamped penalty that follows a wave front across the
    // contact within a step (the default, softer one lengthens the
    // contact by its compliance: mpi/contact_bars).
    "  set Penalty factor = 3\n  set Normal damping ratio = 0\nend\n"
    "subsection Solver\n  set Type = explicit\n  set End time = " +
    dealii::Utilities::to_string(1.25 * duration) +
    "\n  subsection Explicit\n    set Rayleigh beta = 1e-9\n  end\nend\n";
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();
  Recorder<2>  recorder(true);
  const auto   summary = solver::run_explicit(model, recorder);
  const double dt      = summary.time_step;

  double last = -1., energy_error = 0., initial = 0., balance = 0.;
  bool   late_contact = false;
  for (const auto &r : recorder.reports)
    {
      if (r.contact_points > 0)
        {
          last = r.time;
          if (r.time > 1.1 * duration)
            late_contact = true;
        }
      initial       = r.initial_energy;
      energy_error  = std::max(energy_error, r.energy_error());
      const auto &f = r.contact_forces;
      if (f.count(200) && f.count(201))
        balance = std::max(balance, (f.at(200) + f.at(201)).norm());
    }
  const auto &end = recorder.reports.back();
  if (root())
    std::cout << "2 L / c = " << std::setprecision(4) << duration
              << " s, time step " << dt << " s (" << duration / dt << " steps)"
              << std::endl;
  check("the opened interface in the search with both sides (" +
          std::to_string(end.contact_pairs) + " pair(s))",
        end.contact_pairs >= 1);
  // Contact from t = 0 until the separation between the last step in
  // contact and the next one.
  check_range("contact duration - 2 L / c (time steps)",
              (last + 0.5 * dt - duration) / dt,
              -2.,
              2.,
              2);
  double sum = 0.;
  int    n   = 0;
  for (const auto &r : recorder.reports)
    if (r.time > 0.25 * duration && r.time < 0.75 * duration)
      {
        sum += r.contact_forces.at(201)[0];
        ++n;
      }
  // The sides of the opened face: ids 200 (ply 0) and 201 (ply 1).
  check_relative("mean contact force on the right bar's side over the "
                 "middle half (N)",
                 sum / std::max(n, 1),
                 rho * c * v * 1.,
                 0.02,
                 4);
  check_range("largest |F_200 + F_201| / rho c v A (equal and opposite "
              "forces on the two sides)",
              balance / (rho * c * v),
              0.,
              1e-4,
              2);
  check("no contact once the bars have separated", !late_contact);
  check_range("energy balance error / initial kinetic energy",
              energy_error / initial,
              0.,
              0.01,
              2);
  return failures();
}
