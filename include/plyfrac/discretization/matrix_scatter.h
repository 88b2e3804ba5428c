#ifndef plyfrac_discretization_matrix_scatter_h
#define plyfrac_discretization_matrix_scatter_h

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <vector>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * K += @p local on the rows and columns @p dofs (a cell's or a face's
     * tangent, N/mm), added straight into the values of the Epetra matrix
     * behind @p K: each row's sorted column indices are walked once
     * against the block's sorted columns, so no global-to-local index
     * lookup or binary search is done per entry. A block with a DoF that
     * @p constraints constrain, or a row or column the matrix does not hold
     * locally, goes through constraints.distribute_local_to_global()
     * instead. Either way every entry receives the same sum in the same
     * order (the result is the same to the bit). The matrix must have its
     * sparsity pattern (SolidModel::assemble_stiffness() sets it up), and
     * K.compress(add) follows the assembly as usual.
     */
    void
    add_local_matrix(const dealii::FullMatrix<double>                   &local,
                     const std::vector<dealii::types::global_dof_index> &dofs,
                     const dealii::AffineConstraints<double> &constraints,
                     dealii::TrilinosWrappers::SparseMatrix  &K);
  } // namespace discretization
} // namespace plyfrac

#endif
