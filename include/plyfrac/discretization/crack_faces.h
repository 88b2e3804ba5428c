#ifndef plyfrac_discretization_crack_faces_h
#define plyfrac_discretization_crack_faces_h

#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria.h>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * The crack normal @p n (unit, either sign) in its canonical
     * orientation: the component of largest magnitude positive, of two
     * components equal in magnitude (to 1e-9) the first. Cells that crack
     * along one plane then select faces on the same side of it, so the
     * opened faces of neighbouring cells join into one path.
     */
    template <int dim>
    dealii::Tensor<1, dim>
    canonical_crack_normal(const dealii::Tensor<1, dim> &n);

    /**
     * Outward unit normal of face @p f of @p cell from its vertices (the
     * face's plane in 3-D: the cross product of its diagonals).
     */
    template <int dim>
    dealii::Tensor<1, dim>
    face_normal(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                const unsigned int                                        f);

    /**
     * The faces of @p cell (bit f set for face f) that a crack with unit
     * normal @p crack_normal opens: those whose outward normal lies within
     * 45 degrees of the canonical crack normal (a tolerance of 1e-6 on the
     * cosine, so that a crack at 45 degrees to the mesh opens two faces
     * of each cell, which join into a staircase along the crack). A crack
     * along a mesh direction opens one face per cell; one at another angle
     * opens one face per cell, and the opened faces of the cells the crack
     * band crosses zig-zag about its direction (doc/crack_faces.md).
     */
    template <int dim>
    unsigned int
    crack_face_mask(
      const typename dealii::Triangulation<dim>::cell_iterator &cell,
      const dealii::Tensor<1, dim>                             &crack_normal);

    /**
     * A tracked crack through a cell (doc/crack_faces.md): the plane
     * through @p point (mm) with unit @p normal. Cells the plane crosses
     * continue the crack; @p valid is false for a cell without one.
     */
    template <int dim>
    struct CrackPlane
    {
      dealii::Point<dim>     point;
      dealii::Tensor<1, dim> normal;
      bool                   valid = false;
    };

    /**
     * Whether @p plane passes through the interior of @p cell: vertices lie
     * on both sides of it, farther than 1e-6 of the cell's diameter (a
     * plane that only touches an edge or a vertex does not cross).
     */
    template <int dim>
    bool
    plane_crosses_cell(
      const typename dealii::Triangulation<dim>::cell_iterator &cell,
      const CrackPlane<dim>                                    &plane);

    /**
     * The faces of @p cell (bit f for face f) that a tracked crack @p plane
     * opens: those to a neighbour whose centre lies on the other side of
     * the plane than the cell's own centre (a centre on the plane, to 1e-6
     * of the diameter, counts as the positive side). The faces chosen so
     * by all cells the plane crosses separate the cells whose centres lie
     * on either side of it: one connected staircase of faces along the
     * crack, whatever its angle to the mesh. Boundary faces never open.
     */
    template <int dim>
    unsigned int
    plane_face_mask(
      const typename dealii::Triangulation<dim>::cell_iterator &cell,
      const CrackPlane<dim>                                    &plane);
  } // namespace discretization
} // namespace plyfrac

#endif
