#include <plyfrac/discretization/matrix_scatter.h>

#include <Epetra_CrsMatrix.h>

#include <algorithm>
#include <numeric>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

    void
    add_local_matrix(const FullMatrix<double>                   &local,
                     const std::vector<types::global_dof_index> &dofs,
                     const AffineConstraints<double>            &constraints,
                     TrilinosWrappers::SparseMatrix             &K)
    {
      // The values are K's own; deal.II hands out the Epetra matrix const.
      auto &A = const_cast<Epetra_CrsMatrix &>(K.trilinos_matrix());
      const unsigned int n = dofs.size();
      // Local row and column indices, and the columns in ascending order.
      thread_local std::vector<int>          rows, columns;
      thread_local std::vector<unsigned int> order;
      rows.resize(n);
      columns.resize(n);
      order.resize(n);
      bool direct = A.Filled() && local.m() == n && local.n() == n;
      for (unsigned int j = 0; direct && j < n; ++j)
        {
          if (A.RowMap().GlobalIndicesInt())
            {
              const int gid = static_cast<int>(dofs[j]);
              rows[j]       = A.LRID(gid);
              columns[j]    = A.LCID(gid);
            }
          else
            {
              const auto gid = static_cast<long long>(dofs[j]);
              rows[j]        = A.LRID(gid);
              columns[j]     = A.LCID(gid);
            }
          direct = rows[j] >= 0 && columns[j] >= 0 &&
                   !constraints.is_constrained(dofs[j]);
        }
      if (!direct)
        {
          constraints.distribute_local_to_global(local, dofs, K);
          return;
        }
      std::iota(order.begin(), order.end(), 0u);
      std::sort(order.begin(), order.end(), [](unsigned int a, unsigned int b) {
        return columns[a] < columns[b];
      });
      // Where each column sits in the row. The rows of one DG cell share
      // their columns, so the positions of the row before are tried
      // first (n comparisons) before the row is walked again.
      thread_local std::vector<int> position;
      position.resize(n);
      int known_length = -1;
      for (unsigned int i = 0; i < n; ++i)
        {
          int     length  = 0;
          double *values  = nullptr;
          int    *indices = nullptr;
          A.ExtractMyRowView(rows[i], length, values, indices);
          bool same = (length == known_length);
          for (unsigned int j = 0; same && j < n; ++j)
            same = (indices[position[j]] == columns[j]);
          if (!same)
            {
              int k = 0;
              for (unsigned int jj = 0; jj < n; ++jj)
                {
                  const unsigned int j = order[jj];
                  while (k < length && indices[k] < columns[j])
                    ++k;
                  AssertThrow(k < length && indices[k] == columns[j],
                              ExcMessage("a local matrix entry outside the "
                                         "tangent's sparsity pattern"));
                  position[j] = k;
                }
              known_length = length;
            }
          const double *row = &local(i, 0);
          for (unsigned int j = 0; j < n; ++j)
            values[position[j]] += row[j];
        }
    }
  } // namespace discretization
} // namespace plyfrac
