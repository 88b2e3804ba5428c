#include <plyfrac/base/error_text.h>
#include <plyfrac/base/input_error.h>
#include <plyfrac/geometry/mesh_builder.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace plyfrac
{
  namespace geometry
  {
    using namespace dealii;

    namespace
    {
      /// Deterministic pseudo-random number in [-0.5, 0.5] from a position,
      /// the same on every MPI rank.
      double
      hashed_noise(const double x, const double y, const double z, int salt)
      {
        double v =
          std::sin(12.9898 * x + 78.233 * y + 37.719 * z + 4.1414 * salt) *
          43758.5453;
        return v - std::floor(v) - 0.5;
      }



      template <int dim>
      std::vector<std::vector<double>>
      laminate_step_sizes(const GeometryParameters &prm,
                          const double              first_axis_length,
                          const unsigned int        first_axis_cells)
      {
        std::vector<std::vector<double>> steps(dim);
        steps[0].assign(first_axis_cells, first_axis_length / first_axis_cells);
        const unsigned int thickness_axis = (dim == 2 ? 1 : 2);
        steps[thickness_axis] = prm.laminate.cell_sizes_through_thickness();
        if (dim == 3)
          steps[1].assign(prm.cells_along_width,
                          prm.width / prm.cells_along_width);
        return steps;
      }



      template <int dim>
      void
      assign_plies_by_thickness(const GeometryParameters &prm,
                                Triangulation<dim>       &tria,
                                const unsigned int        thickness_axis)
      {
        for (const auto &cell : tria.active_cell_iterators())
          cell->set_material_id(
            prm.laminate.ply_at(cell->center()[thickness_axis]));
      }



      template <int dim>
      void
      create_flat_laminate(const GeometryParameters &prm,
                           Triangulation<dim>       &tria)
      {
        const auto steps =
          laminate_step_sizes<dim>(prm, prm.length, prm.cells_along_length);
        Point<dim> corner;
        corner[0]       = prm.length;
        corner[dim - 1] = prm.laminate.thickness();
        if (dim == 3)
          corner[1] = prm.width;
        GridGenerator::subdivided_hyper_rectangle(
          tria, steps, Point<dim>(), corner, true);
        assign_plies_by_thickness(prm, tria, dim - 1);

        if (prm.distortion > 0.)
          {
            // Move interior vertices by a fraction of the smallest cell size,
            // never across a ply interface (thickness coordinate kept on ply
            // interfaces) nor off the boundary.
            double min_step = prm.length / prm.cells_along_length;
            for (const double s : steps[dim - 1])
              min_step = std::min(min_step, s);
            if (dim == 3)
              min_step = std::min(min_step, prm.width / prm.cells_along_width);
            const double amplitude = prm.distortion * min_step;
            const double tolerance = 1e-10 * (prm.length + corner.norm());
            GridTools::transform(
              [&](const Point<dim> &q) {
                Point<dim> p = q;
                for (unsigned int d = 0; d < dim; ++d)
                  if (std::abs(q[d]) < tolerance ||
                      std::abs(q[d] - corner[d]) < tolerance)
                    return p; // boundary vertices stay
                bool on_interface = false;
                for (unsigned int i = 0; i <= prm.laminate.plies.size(); ++i)
                  if (std::abs(q[dim - 1] - prm.laminate.ply_bottom(i)) <
                      tolerance)
                    on_interface = true;
                const double z = (dim == 3 ? q[2] : 0.);
                for (unsigned int d = 0; d < dim; ++d)
                  if (!(d == dim - 1 && on_interface))
                    p[d] += amplitude * hashed_noise(q[0], q[1], z, d);
                return p;
              },
              tria);
          }
      }



      template <int dim>
      void
      create_bend(const GeometryParameters &prm, Triangulation<dim> &tria)
      {
        // Straight block in (xi, s[, z]) with xi in [0, 1] along the arc and
        // s the depth below the outer surface, mapped onto the arc
        // r = R_o - s, theta = xi * arc angle (this orientation keeps the
        // Jacobian positive).
        std::vector<std::vector<double>> steps(dim);
        steps[0].assign(prm.cells_along_arc, 1. / prm.cells_along_arc);
        steps[1] = prm.laminate.cell_sizes_through_thickness();
        std::reverse(steps[1].begin(), steps[1].end());
        if (dim == 3)
          steps[2].assign(prm.cells_along_width,
                          prm.width / prm.cells_along_width);
        Point<dim> corner;
        corner[0] = 1.;
        corner[1] = prm.laminate.thickness();
        if (dim == 3)
          corner[2] = prm.width;
        GridGenerator::subdivided_hyper_rectangle(
          tria, steps, Point<dim>(), corner, true);

        const double inner = prm.inner_radius;
        const double outer = inner + prm.laminate.thickness();
        const double angle = prm.arc_angle * numbers::PI / 180.;
        GridTools::transform(
          [outer, angle](const Point<dim> &q) {
            Point<dim>   p  = q;
            const double r  = outer - q[1];
            const double th = q[0] * angle;
            p[0]            = r * std::cos(th);
            p[1]            = r * std::sin(th);
            return p;
          },
          tria);
        // Plies by radius (ply 0 inside); inner surface 2, outer surface 3.
        for (const auto &cell : tria.active_cell_iterators())
          {
            const Point<dim> c = cell->center();
            cell->set_material_id(
              prm.laminate.ply_at(std::hypot(c[0], c[1]) - inner));
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  const auto id = cell->face(f)->boundary_id();
                  if (id == 2 || id == 3)
                    cell->face(f)->set_boundary_id(id == 2 ? 3 : 2);
                }
          }
        tria.set_all_manifold_ids(0);
        if (dim == 2)
          tria.set_manifold(0, PolarManifold<dim>(Point<dim>()));
        else
          tria.set_manifold(0, CylindricalManifold<dim>(2));
      }



      template <int dim>
      void
      read_gmsh_mesh(const GeometryParameters &prm, Triangulation<dim> &tria)
      {
        // Read into a serial mesh first: a distributed one built from
        // triangles or tetrahedra crashes in p4est, and a failed read must
        // not leave it half made.
        {
          Triangulation<dim> serial;
          GridIn<dim>        grid_in;
          grid_in.attach_triangulation(serial);
          std::ifstream input(prm.mesh_file);
          try
            {
              grid_in.read_msh(input);
            }
          catch (const std::exception &e)
            {
              throw InputError("Geometry/Gmsh",
                               "Mesh file",
                               "cannot read '" + prm.mesh_file +
                                 "' as a quad (2-D) or hex (3-D) Gmsh mesh: " +
                                 plain_error_text(e.what()));
            }
          if (!serial.all_reference_cells_are_hyper_cube())
            throw InputError(
              "Geometry/Gmsh",
              "Mesh file",
              "'" + prm.mesh_file +
                "' has triangles or tetrahedra; plyfrac needs quadrilaterals "
                "(2-D) or hexahedra (3-D): recombine the mesh in Gmsh "
                "(Mesh.RecombineAll = 1; in 3-D also "
                "Mesh.SubdivisionAlgorithm = 2)");
        }
        GridIn<dim> grid_in;
        grid_in.attach_triangulation(tria);
        std::ifstream input(prm.mesh_file);
        grid_in.read_msh(input);
        for (const auto &cell : tria.active_cell_iterators())
          {
            const auto tag   = cell->material_id();
            const auto found = std::find(prm.ply_physical_groups.begin(),
                                         prm.ply_physical_groups.end(),
                                         tag);
            if (found == prm.ply_physical_groups.end())
              throw InputError("Geometry/Gmsh",
                               "Ply physical groups",
                               "the mesh has cells in the physical group " +
                                 std::to_string(tag) +
                                 ", which belongs to no ply");
            cell->set_material_id(found - prm.ply_physical_groups.begin());
          }
        if (prm.polar_frame)
          {
            tria.set_all_manifold_ids(0);
            if (dim == 2)
              tria.set_manifold(0, PolarManifold<dim>(Point<dim>()));
            else
              tria.set_manifold(0, CylindricalManifold<dim>(2));
          }
      }
    } // namespace



    template <int dim>
    void
    create_mesh(const GeometryParameters &parameters, Triangulation<dim> &tria)
    {
      switch (parameters.type)
        {
          case GeometryType::laminate:
            create_flat_laminate(parameters, tria);
            break;
          case GeometryType::bend:
            create_bend(parameters, tria);
            break;
          case GeometryType::gmsh:
            read_gmsh_mesh(parameters, tria);
            break;
        }
      if (parameters.end_faces_by_ply && parameters.type != GeometryType::gmsh)
        for (const auto &cell : tria.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                cell->face(f)->boundary_id() <= 1)
              cell->face(f)->set_boundary_id(10 + 2 * cell->material_id() +
                                             cell->face(f)->boundary_id());
    }



    template <int dim>
    Tensor<2, 3>
    material_frame(const GeometryParameters &parameters,
                   const Ply                &ply,
                   const Point<dim>         &p)
    {
      // Along-laminate direction e_l, width direction e_w, normal e_n.
      Tensor<1, 3> e_l, e_w, e_n;
      if (parameters.type == GeometryType::bend || parameters.polar_frame)
        {
          const double theta = std::atan2(p[1], p[0]);
          e_l[0]             = -std::sin(theta);
          e_l[1]             = std::cos(theta);
          e_n[0]             = std::cos(theta);
          e_n[1]             = std::sin(theta);
          e_w[2]             = 1.;
        }
      else if (dim == 2)
        {
          e_l[0] = 1.;
          e_n[1] = 1.;
          e_w[2] = 1.;
        }
      else
        {
          e_l[0] = 1.;
          e_w[1] = 1.;
          e_n[2] = 1.;
        }
      // The fibre turns from e_l towards e_w; e_2 = e_n x e_1.
      const double       a  = ply.angle * numbers::PI / 180.;
      const Tensor<1, 3> e1 = std::cos(a) * e_l + std::sin(a) * e_w;
      const Tensor<1, 3> e2 = cross_product_3d(e_n, e1);
      Tensor<2, 3>       R;
      for (unsigned int i = 0; i < 3; ++i)
        {
          R[i][0] = e1[i];
          R[i][1] = e2[i];
          R[i][2] = e_n[i];
        }
      return R;
    }



    bool
    is_curved(const GeometryParameters &parameters)
    {
      return parameters.type == GeometryType::bend || parameters.polar_frame;
    }



    template void
    create_mesh<2>(const GeometryParameters &, Triangulation<2> &);
    template void
    create_mesh<3>(const GeometryParameters &, Triangulation<3> &);
    template Tensor<2, 3>
    material_frame<2>(const GeometryParameters &,
                      const Ply &,
                      const Point<2> &);
    template Tensor<2, 3>
    material_frame<3>(const GeometryParameters &,
                      const Ply &,
                      const Point<3> &);
  } // namespace geometry
} // namespace plyfrac
