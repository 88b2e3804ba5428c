#ifndef plyfrac_discretization_interface_values_h
#define plyfrac_discretization_interface_values_h

#include <plyfrac/discretization/fe_space.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/hp/fe_values.h>

#include <vector>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * Values on the two sides of one interior face of an hp mesh with FE_Q
     * and FE_DGQ cells, possibly of different refinement levels (9.4's
     * FEInterfaceValues takes one element only). Side 0 is the cell the
     * face loop stands on, side 1 its neighbour; on a hanging face side 0 is
     * the finer cell, and side 1 uses the matching subface of the coarser
     * one, so both sides see the same quadrature points. The shape
     * functions of both sides are numbered jointly: 0 .. n0-1 on side 0,
     * n0 .. n0+n1-1 on side 1. The jump is [u] = u_0 - u_1 and the normal n
     * points out of side 0.
     */
    template <int dim>
    class InterfaceValues
    {
    public:
      InterfaceValues(const FESpace<dim>       &space,
                      const dealii::UpdateFlags flags);

      /**
       * Face @p face of @p cell with its neighbour: same level, or the
       * neighbour coarser (then its matching subface is used).
       */
      void
      reinit(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
             const unsigned int face);

      /// The face values of side 0 or 1.
      const dealii::FEFaceValuesBase<dim> &
      side(const unsigned int s) const
      {
        return *sides[s];
      }

      /// Number of shape functions of both sides.
      unsigned int
      n_joint_dofs() const
      {
        return joint_dofs.size();
      }

      /// Global DoF indices in joint numbering.
      const std::vector<dealii::types::global_dof_index> &
      joint_dof_indices() const
      {
        return joint_dofs;
      }

      /// Number of shape functions on side 0.
      unsigned int
      n_dofs_side0() const
      {
        return n0;
      }

      /// Jump [phi_i] = phi_i|0 - phi_i|1 of joint shape function i at q.
      dealii::Tensor<1, dim>
      jump(const unsigned int i, const unsigned int q) const;

      /// Symmetric gradient of joint shape function i at q on its own side
      /// (the other side's is zero).
      dealii::SymmetricTensor<2, dim>
      strain(const unsigned int i, const unsigned int q) const;

      /// Gradient (1/mm) of the scalar shape function behind joint shape
      /// function @p i at @p q (its one nonzero vector component).
      dealii::Tensor<1, dim>
      scalar_gradient(const unsigned int i, const unsigned int q) const;

      /// Side (0 or 1) of joint shape function i.
      unsigned int
      side_of(const unsigned int i) const
      {
        return i < n0 ? 0 : 1;
      }

      /// The neighbour cell of the last reinit().
      const typename dealii::DoFHandler<dim>::active_cell_iterator &
      neighbor() const
      {
        return neighbor_cell;
      }

    private:
      dealii::hp::FEFaceValues<dim>                face_values;
      dealii::hp::FEFaceValues<dim>                neighbor_face_values;
      dealii::hp::FESubfaceValues<dim>             subface_values;
      const dealii::FEFaceValuesBase<dim>         *sides[2];
      std::vector<dealii::types::global_dof_index> joint_dofs;
      unsigned int                                 n0 = 0;
      typename dealii::DoFHandler<dim>::active_cell_iterator neighbor_cell;
    };
  } // namespace discretization
} // namespace plyfrac

#endif
