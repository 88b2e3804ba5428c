// [0/90/0] laminated cantilever: plies 1 mm (h = 3 mm), width
// b = 10 mm, length L = 100 mm, tip load P = 10 N spread over the end face,
// clamped at x = 0, Q2 elements.
//
// Closed forms (derived again here):
//  EI = b sum_k E_k int (y - 1.5)^2 dy over ply k, with E_x = 146800 MPa for
//  the 0 degree plies and 11400 MPa for the 90 degree ply in plane stress:
//  EI = 10 (146800 (2 (1.5^3 - 0.5^3)/3) + 11400 (2 0.5^3 / 3)) = 3.19017e6
//  N mm^2, bending deflection P L^3 / (3 EI) = 1.04488 mm. In plane strain
//  E_x = E / (1 - nu12 nu21) in every ply: EI = 3.21262e6, 1.03757 mm
//  (= cylindrical bending P L^3 / (3 b D11)).
//  Shear (Timoshenko, energy form): delta_s = (L b / P) int tau^2 / G dy with
//  the layered shear stress tau(y) = P / EI int_y^h E (eta - 1.5) b d eta / b
//  and G = G13 = 6184 MPa in the 0 degree plies (x-y = 1-3 plane), G23 =
//  4380 MPa in the 90 degree ply (x-y = 2-3 plane); computed below by
//  quadrature of that formula.
// Tolerance 1 % on bending + shear (issue 2); the 3-D strip must lie between
// the narrow-beam value 1.0428 and the plane-stress value 1.0449 (plus shear),
// widened by the same 1 % discretisation allowance. The 2-D plane stress
// case and the 3-D strip are also run as an FE mesh tied to an independent
// DE mesh (tied_text()), which must match the single mesh within 1 %
// (issue 5).
#include "../contact_blocks.h"
#include "../hex_blocks.h"

using namespace plyfrac_tests;

namespace
{
  /// Bending and shear deflection of the layered section (mm).
  std::pair<double, double>
  beam_deflection(const double E0, const double E90)
  {
    const double         b = 10., L = 100., P = 10.;
    const LayeredSection s = three_layer_section(E0, E90, 6184., 4380., b);
    return {P * L * L * L / (3. * s.bending_stiffness),
            s.shear_compliance * P * L};
  }

  std::string
  case_text(const unsigned int dim, const std::string &assumption)
  {
    return "set Dimension = " + std::to_string(dim) +
           "\n"
           "set Plane assumption = " +
           assumption +
           "\n"
           "subsection Geometry\n"
           "  set Stacking sequence = 0/90/0\n"
           "  set Ply thicknesses = 1\n"
           "  set Cells per ply = " +
           (dim == 2 ? "2" : "1") +
           "\n"
           "  set Width = 10\n"
           "  set Cells along width = 4\n"
           "  subsection Laminate\n"
           "    set Length = 100\n"
           "    set Cells along length = " +
           (dim == 2 ? "100" : "50") +
           "\n"
           "  end\n"
           "end\n"
           "subsection Finite elements\n"
           "  set Degree = 2\n"
           "end\n"
           "subsection Boundary conditions\n"
           "  set Clamped = 0\n"
           "end\n"
           "subsection Loads\n"
           "  subsection Patch load\n"
           "    set Boundary id = 1\n"
           "    set Total force = 0, " +
           (dim == 2 ? "-10" : "0, -10") +
           "\n"
           "  end\n"
           "end\n"
           "subsection Output\n"
           "  set Probe points = " +
           (dim == 2 ? "100, 1.5" : "100, 5, 1.5") +
           "\n"
           "end\n";
  }

  /**
   * The cantilever as two meshes that share no nodes (issue 5, item 2): an
   * FE mesh for x < 50 mm and a DE mesh for x > 50 mm (Discrete
   * elements/Region = box), their faces at x = 50 mm tied (the finer FE
   * side carries the points): a transition interface between
   * independently meshed FE and DE regions. 2-D: 50 x 6 Q2 cells (1 x 0.5
   * mm) and 29 x 3 (1.72 x 1 mm); 3-D: 25 x 4 x 3 (2 x 2.5 x 1 mm) and 15 x
   * 3 x 3 (3.33 x 3.33 x 1 mm).
   */
  std::string
  tied_text(const unsigned int dim)
  {
    if (dim == 2)
      write_grid_mesh("cantilever_tied.msh",
                      {{50,
                        6,
                        [](double s, double t) {
                          return dealii::Point<2>(50. * s, 3. * t);
                        },
                        {1, 1, 2, 2, 3, 3},
                        10,
                        21,
                        0,
                        0},
                       {29,
                        3,
                        [](double s, double t) {
                          return dealii::Point<2>(50. + 50. * s, 3. * t);
                        },
                        {1, 2, 3},
                        22,
                        11,
                        0,
                        0}});
    else
      write_hex_mesh("cantilever_tied.msh",
                     {{{{0., 0., 0.}},
                       {{50., 10., 3.}},
                       {{25, 4, 3}},
                       {1, 2, 3},
                       {{10, 21, 0, 0, 0, 0}}},
                      {{{50., 0., 0.}},
                       {{100., 10., 3.}},
                       {{15, 3, 3}},
                       {1, 2, 3},
                       {{22, 11, 0, 0, 0, 0}}}});
    return "set Dimension = " + std::to_string(dim) +
           "\nset Plane assumption = plane stress\n"
           "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = 0/90/0\n  set Ply thicknesses = 1\n"
           "  set Width = 10\n"
           "  subsection Gmsh\n    set Mesh file = cantilever_tied.msh\n"
           "    set Ply physical groups = 1, 2, 3\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Discrete elements\n  set Region = box\n" +
           (dim == 2 ? "  set Box min = 50, -1\n  set Box max = 101, 4\n"
                     : "  set Box min = 50, -1, -1\n"
                       "  set Box max = 101, 11, 4\n") +
           "end\n"
           "subsection Contact\n  set Tied surfaces = 21:22\nend\n"
           "subsection Boundary conditions\n  set Clamped = 10\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 11\n    set Total force = " +
           (dim == 2 ? "0, -10" : "0, 0, -10") +
           "\n  end\nend\n"
           "subsection Output\n  set Probe points = " +
           (dim == 2 ? "100, 1.5" : "100, 5, 1.5") + "\nend\n";
  }

  template <int dim>
  double
  tip_deflection(const std::string &assumption, const std::string &text = "")
  {
    solver::SolidModel<dim> model(
      model_from_text<dim>(text.empty() ? case_text(dim, assumption) : text),
      MPI_COMM_WORLD);
    model.setup();
    Recorder<dim> recorder;
    solver::run_static(model, recorder);
    return -recorder.reports.back().probes[0][dim - 1];
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                             nu21 = 0.3 * 11400. / 146800.;
  const auto stress = beam_deflection(146800., 11400.);
  const auto strain =
    beam_deflection(146800. / (1. - 0.3 * nu21), 11400. / (1. - 0.3 * nu21));
  if (root())
    std::cout << std::setprecision(5) << "plane stress: bending "
              << stress.first << " mm + shear " << stress.second << " mm\n"
              << "plane strain: bending " << strain.first << " mm + shear "
              << strain.second << " mm" << std::endl;

  const double single = tip_deflection<2>("plane stress");
  check_relative("2-D plane stress tip deflection (mm)",
                 single,
                 stress.first + stress.second,
                 0.01);
  check_relative("2-D plane stress, FE mesh tied to a DE mesh: tip "
                 "deflection (mm; reference: the single mesh)",
                 tip_deflection<2>("plane stress", tied_text(2)),
                 single,
                 0.01,
                 6);
  check_relative("2-D plane strain tip deflection (mm)",
                 tip_deflection<2>("plane strain"),
                 strain.first + strain.second,
                 0.01);
  const double strip = tip_deflection<3>("plane stress");
  check_range("3-D strip tip deflection (mm)",
              strip,
              0.99 * (1.0428 + stress.second),
              1.01 * (1.0449 + stress.second));
  check_relative("3-D strip, FE mesh tied to a DE mesh: tip deflection "
                 "(mm; reference: the single mesh)",
                 tip_deflection<3>("plane stress", tied_text(3)),
                 strip,
                 0.01,
                 6);
  return failures();
}
