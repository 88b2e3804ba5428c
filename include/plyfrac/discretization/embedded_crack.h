#ifndef plyfrac_discretization_embedded_crack_h
#define plyfrac_discretization_embedded_crack_h

#include <plyfrac/discretization/crack_faces.h>

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>

#include <vector>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * What a cell cut by a crack plane gives its points: b_q = h grad(phi)
     * at each quadrature point q, phi the sum of the cell's Q1 vertex
     * shape functions on the positive side of the plane, and the band
     * width h = |cell| / (n . int_cell grad(phi)) (mm), the cell's volume
     * over the area of the crack it carries. For a cell cut parallel to
     * two of its faces, b_q = n and h is the cell's extent along n.
     */
    template <int dim>
    struct EmbeddedCrackKinematics
    {
      std::vector<dealii::Tensor<1, dim>> strain_direction;
      double                              band_width = 0.;
    };

    /**
     * The extent (mm) of @p cell along the unit vector @p direction: the
     * spread of its vertices' projections.
     */
    template <int dim>
    double
    cell_extent(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                const dealii::Tensor<1, dim> &direction);

    /**
     * The plane through the cell that a crack of normal @p normal starts on
     * when no crack of a neighbour runs into the cell: through the centre,
     * shifted along the normal by a tenth of the cell's extent so that it
     * never passes through a vertex of a regular mesh.
     */
    template <int dim>
    CrackPlane<dim>
    own_crack_plane(
      const typename dealii::Triangulation<dim>::cell_iterator &cell,
      const dealii::Tensor<1, dim>                             &normal);

    /**
     * The kinematics of a crack on @p plane embedded in the Q1 @p cell, at
     * the points of @p quadrature mapped by @p mapping. The plane must cut
     * the cell (plane_crosses_cell()); if it only grazes it (crack area
     * below 1e-9 of the cell's volume / diameter) the result is empty,
     * band_width 0.
     */
    template <int dim>
    EmbeddedCrackKinematics<dim>
    embedded_crack_kinematics(
      const dealii::Mapping<dim>                               &mapping,
      const dealii::Quadrature<dim>                            &quadrature,
      const typename dealii::Triangulation<dim>::cell_iterator &cell,
      const CrackPlane<dim>                                    &plane);
  } // namespace discretization
} // namespace plyfrac

#endif
