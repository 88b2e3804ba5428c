// Geometry builders (issue 2, item 4), against closed forms:
//  - stacking sequences: "[0_4/90_4/0_4]" = 12 plies, "[0/90]s" = 0/90/90/0;
//  - flat laminate: ply ids by thickness, total thickness, volume;
//  - 120 degree bend, inner radius 10, 12 plies of 0.25 mm: every vertex at
//    10 <= r <= 13 and 0 <= theta <= 120 degrees, positive area (2-D) =
//    (13^2 - 10^2) pi / 3 = 72.2566 mm^2 (tolerance 1e-3: 96 straight
//    chords of the arc; a negative area would be inverted cells), the 0
//    degree fibre along e_theta and the normal radial at every cell centre
//    (1e-12);
//  - Gmsh import of tests/unit/two_plies.msh: physical groups 1 and 2 become
//    plies 0 and 1 (areas 5 and 10 mm^2), boundary ids 10 and 11.
#include <plyfrac/geometry/mesh_builder.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/tria.h>

#include "../tests.h"

using namespace plyfrac_tests;
using namespace dealii;

namespace
{
  geometry::GeometryParameters
  parameters(const std::string &sequence, const double thickness)
  {
    geometry::GeometryParameters p;
    for (const double a : geometry::Laminate::parse_stacking_sequence(sequence))
      {
        geometry::Ply ply;
        ply.angle     = a;
        ply.thickness = thickness;
        ply.cells     = 2;
        p.laminate.plies.push_back(ply);
      }
    return p;
  }

  template <int dim>
  std::map<unsigned int, double>
  volume_per_ply(const Triangulation<dim> &tria, const unsigned int degree)
  {
    std::map<unsigned int, double> volume;
    FE_Q<dim>                      fe(1);
    MappingQ<dim>                  mapping(degree);
    FEValues<dim> values(mapping, fe, QGauss<dim>(3), update_JxW_values);
    for (const auto &cell : tria.active_cell_iterators())
      {
        values.reinit(cell);
        for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
          volume[cell->material_id()] += values.JxW(q);
      }
    return volume;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    const auto a =
      geometry::Laminate::parse_stacking_sequence("[0_4/90_4/0_4]");
    check("[0_4/90_4/0_4] has 12 plies with 90 in the middle four",
          a.size() == 12 && a[4] == 90. && a[7] == 90. && a[8] == 0.);
    const auto b = geometry::Laminate::parse_stacking_sequence("[0/90]s");
    check("[0/90]s = 0/90/90/0", b == std::vector<double>({0., 90., 90., 0.}));
  }

  {
    auto p               = parameters("0/90/0", 1.);
    p.length             = 20.;
    p.cells_along_length = 8;
    p.width              = 4.;
    p.cells_along_width  = 2;
    Triangulation<3> tria;
    geometry::create_mesh(p, tria);
    const auto v = volume_per_ply(tria, 1);
    check("flat 3-D laminate: 3 plies of 80 mm^3",
          v.size() == 3 && std::abs(v.at(0) - 80.) < 1e-10 &&
            std::abs(v.at(1) - 80.) < 1e-10 && std::abs(v.at(2) - 80.) < 1e-10);
    const auto R =
      geometry::material_frame(p, p.laminate.plies[1], Point<3>(1, 1, 1.5));
    check("90 degree ply in 3-D: fibre along y, normal along z",
          std::abs(R[1][0] - 1.) < 1e-12 && std::abs(R[2][2] - 1.) < 1e-12);
  }

  {
    auto p            = parameters("[0_4/90_4/0_4]", 0.25);
    p.type            = geometry::GeometryType::bend;
    p.inner_radius    = 10.;
    p.arc_angle       = 120.;
    p.cells_along_arc = 96;
    Triangulation<2> tria;
    geometry::create_mesh(p, tria);
    bool inside = true;
    for (const auto &v : tria.get_vertices())
      {
        const double r = v.norm(), th = std::atan2(v[1], v[0]) * 180. / M_PI;
        inside = inside && r > 10. - 1e-10 && r < 13. + 1e-10 && th > -1e-10 &&
                 th < 120. + 1e-10;
      }
    check("bend: vertices within 10 <= r <= 13, 0 <= theta <= 120", inside);
    double area = 0.;
    for (const auto &v : volume_per_ply(tria, 2))
      area += v.second;
    check_relative("bend: area (mm^2)", area, (169. - 100.) * M_PI / 3., 1e-3);
    double worst = 0.;
    for (const auto &cell : tria.active_cell_iterators())
      {
        const Point<2> c = cell->center();
        const auto     R =
          geometry::material_frame(p, p.laminate.plies[cell->material_id()], c);
        const double th = std::atan2(c[1], c[0]);
        const double a  = p.laminate.plies[cell->material_id()].angle;
        if (a == 0.)
          worst = std::max(worst,
                           std::abs(R[0][0] + std::sin(th)) +
                             std::abs(R[1][0] - std::cos(th)));
        worst = std::max(worst,
                         std::abs(R[0][2] - std::cos(th)) +
                           std::abs(R[1][2] - std::sin(th)));
      }
    check("bend: 0 degree fibres along the arc, normal radial", worst < 1e-12);
    bool mid_plies_90 = true;
    for (const auto &cell : tria.active_cell_iterators())
      {
        const double r = cell->center().norm();
        if (r > 11. && r < 12.)
          mid_plies_90 =
            mid_plies_90 && p.laminate.plies[cell->material_id()].angle == 90.;
      }
    check("bend: the plies between r = 11 and 12 mm are the 90 degree ones",
          mid_plies_90);
    bool inner_id = true;
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == 2)
          inner_id =
            inner_id && std::abs(cell->face(f)->center().norm() - 10.) < 1e-3;
    check("bend: boundary id 2 is the inner surface", inner_id);
  }

  {
    auto p                = parameters("0/90", 1.);
    p.type                = geometry::GeometryType::gmsh;
    p.mesh_file           = std::string(SOURCE_DIR) + "/two_plies.msh";
    p.ply_physical_groups = {1, 2};
    Triangulation<2> tria;
    geometry::create_mesh(p, tria);
    const auto v = volume_per_ply(tria, 1);
    check("gmsh: physical groups 1, 2 -> plies 0, 1 with 5 and 10 mm^2",
          v.size() == 2 && std::abs(v.at(0) - 5.) < 1e-10 &&
            std::abs(v.at(1) - 10.) < 1e-10);
    std::set<unsigned int> ids;
    for (const auto &face : tria.active_face_iterators())
      if (face->at_boundary())
        ids.insert(face->boundary_id());
    check("gmsh: boundary ids 10 and 11 present",
          ids.count(10) == 1 && ids.count(11) == 1);
  }
  return failures();
}
