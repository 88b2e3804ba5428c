#ifndef plyfrac_solver_face_coupling_h
#define plyfrac_solver_face_coupling_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace plyfrac
{
  namespace solver
  {
    /**
     * Acoustic tensor A_jk = n_i C_ijkl n_l (MPa) of the stiffness @p C
     * for the unit normal @p n: the stiffness of the interior-penalty term
     * (eta / h) A [[u]] of the DE faces and of the tied faces.
     */
    template <int dim>
    dealii::Tensor<2, dim>
    acoustic_tensor(const dealii::SymmetricTensor<4, dim> &C,
                    const dealii::Tensor<1, dim>          &n)
    {
      dealii::Tensor<2, dim> A;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              A[j][k] += n[i] * C[i][j][k][l] * n[l];
      return A;
    }



    /// Thickness (mm) of @p cell across its face @p f: measure / face
    /// measure.
    template <typename Iterator>
    double
    width_across(const Iterator &cell, const unsigned int f)
    {
      return cell->measure() / cell->face(f)->measure();
    }
  } // namespace solver
} // namespace plyfrac

#endif
