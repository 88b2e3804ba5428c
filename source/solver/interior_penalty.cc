#include <plyfrac/discretization/interface_values.h>
#include <plyfrac/solver/solid_model.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      /// Acoustic tensor A_jk = n_i C_ijkl n_l (MPa) of a stiffness.
      template <int dim>
      Tensor<2, dim>
      acoustic(const SymmetricTensor<4, dim> &C, const Tensor<1, dim> &n)
      {
        Tensor<2, dim> A;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            for (unsigned int k = 0; k < dim; ++k)
              for (unsigned int l = 0; l < dim; ++l)
                A[j][k] += n[i] * C[i][j][k][l] * n[l];
        return A;
      }

      /// Thickness of @p cell across its face @p f: measure / face measure.
      template <typename Iterator>
      double
      width_across(const Iterator &cell, const unsigned int f)
      {
        return cell->measure() / cell->face(f)->measure();
      }
    } // namespace



    template <int dim>
    void
    SolidModel<dim>::interior_penalty(
      const VectorType                &u,
      VectorType                      *f,
      const AffineConstraints<double> *constraints,
      TrilinosWrappers::SparseMatrix  *K) const
    {
      if (!has_discrete_region())
        return;
      discretization::InterfaceValues<dim> face(*space,
                                                update_values |
                                                  update_gradients |
                                                  update_JxW_values |
                                                  update_normal_vectors);
      const double eta = parameters.discrete.penalty_factor(parameters.degree);
      Vector<double>                       local_u, local_f, side_u;
      FullMatrix<double>                   local_K;
      std::vector<Tensor<1, dim>>          jumps;
      std::vector<SymmetricTensor<2, dim>> tractions; // {C eps(phi_i)} n part
      std::vector<Tensor<1, dim>>          mean_traction;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f_no : cell->face_indices())
            {
              if (cell->at_boundary(f_no))
                continue;
              const auto neighbor = cell->neighbor(f_no);
              // Each face once: finer side of a hanging face, else the
              // side with the lower CellId.
              if (neighbor->has_children())
                continue;
              if (!space->discrete(cell) && !space->discrete(neighbor))
                continue;
              if (!cell->neighbor_is_coarser(f_no) &&
                  neighbor->id() < cell->id())
                continue;

              face.reinit(cell, f_no);
              const auto        &s0 = face.side(0);
              const unsigned int n  = face.n_joint_dofs();
              const unsigned int n0 = face.n_dofs_side0();
              local_u.reinit(n);
              side_u.reinit(n0);
              cell->get_dof_values(u, side_u);
              for (unsigned int i = 0; i < n0; ++i)
                local_u(i) = side_u(i);
              side_u.reinit(n - n0);
              neighbor->get_dof_values(u, side_u);
              for (unsigned int i = n0; i < n; ++i)
                local_u(i) = side_u(i - n0);

              const SymmetricTensor<4, dim> *C[2] = {
                &cell_stiffness[cell->active_cell_index()],
                &cell_stiffness[neighbor->active_cell_index()]};
              const unsigned int neighbor_face =
                cell->neighbor_is_coarser(f_no)
                  ? cell->neighbor_of_coarser_neighbor(f_no).first
                  : cell->neighbor_of_neighbor(f_no);
              const double h = std::min(width_across(cell, f_no),
                                        width_across(neighbor, neighbor_face));

              if (f)
                local_f.reinit(n);
              if (K)
                local_K.reinit(n, n);
              jumps.resize(n);
              mean_traction.resize(n);
              for (unsigned int q = 0; q < s0.n_quadrature_points; ++q)
                {
                  const Tensor<1, dim> normal = s0.normal_vector(q);
                  const double         JxW    = s0.JxW(q) * thickness_scale();
                  const Tensor<2, dim> A =
                    0.5 * (acoustic(*C[0], normal) + acoustic(*C[1], normal));
                  Tensor<1, dim> jump_u, traction_u;
                  for (unsigned int i = 0; i < n; ++i)
                    {
                      jumps[i] = face.jump(i, q);
                      mean_traction[i] =
                        0.5 * ((*C[face.side_of(i)]) * face.strain(i, q)) *
                        normal;
                      jump_u += local_u(i) * jumps[i];
                      traction_u += local_u(i) * mean_traction[i];
                    }
                  if (f)
                    {
                      const Tensor<1, dim> penalty = (eta / h) * (A * jump_u);
                      for (unsigned int i = 0; i < n; ++i)
                        local_f(i) +=
                          (-traction_u * jumps[i] - mean_traction[i] * jump_u +
                           penalty * jumps[i]) *
                          JxW;
                    }
                  if (K)
                    for (unsigned int i = 0; i < n; ++i)
                      for (unsigned int j = 0; j < n; ++j)
                        local_K(i, j) +=
                          (-mean_traction[j] * jumps[i] -
                           mean_traction[i] * jumps[j] +
                           (eta / h) * ((A * jumps[j]) * jumps[i])) *
                          JxW;
                }
              if (f)
                hanging_constraints.distribute_local_to_global(
                  local_f, face.joint_dof_indices(), *f);
              if (K)
                constraints->distribute_local_to_global(
                  local_K, face.joint_dof_indices(), *K);
            }
    }



    template void
    SolidModel<2>::interior_penalty(const VectorType &,
                                    VectorType *,
                                    const AffineConstraints<double> *,
                                    TrilinosWrappers::SparseMatrix *) const;
    template void
    SolidModel<3>::interior_penalty(const VectorType &,
                                    VectorType *,
                                    const AffineConstraints<double> *,
                                    TrilinosWrappers::SparseMatrix *) const;
  } // namespace solver
} // namespace plyfrac
