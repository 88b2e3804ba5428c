#ifndef plyfrac_geometry_mesh_builder_h
#define plyfrac_geometry_mesh_builder_h

#include <plyfrac/geometry/geometry_parameters.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria.h>

namespace plyfrac
{
  namespace geometry
  {
    /**
     * Build the coarse mesh described by @p parameters into @p tria (a
     * serial or a p4est triangulation): material_id = ply index (bottom or
     * inner ply 0), boundary ids as documented in GeometryParameters, a
     * polar/cylindrical manifold on the bend. Throws InputError for a Gmsh
     * file that cannot be read or whose cells lie in no ply's group.
     */
    template <int dim>
    void
    create_mesh(const GeometryParameters   &parameters,
                dealii::Triangulation<dim> &tria);

    /**
     * Material frame of ply @p ply at point @p p: a 3x3 tensor whose
     * columns are the ply axes (1 fibre, 2 in-plane transverse, 3 thickness
     * normal) in global coordinates. 2-D points are embedded with z out of
     * plane (the width). Flat laminates and Gmsh meshes: fibres at the ply
     * angle from x about the thickness axis; bend: 0 degree fibres follow
     * the arc (e_theta), the normal is radial.
     */
    template <int dim>
    dealii::Tensor<2, 3>
    material_frame(const GeometryParameters &parameters,
                   const Ply                &ply,
                   const dealii::Point<dim> &p);

    /// True when the mesh is curved (a bend) and wants a higher-order mapping.
    bool
    is_curved(const GeometryParameters &parameters);
  } // namespace geometry
} // namespace plyfrac

#endif
