// discretization::add_local_matrix (issue 20, item 1: the tangent's local
// matrices added straight into the Epetra rows) against deal.II's
// AffineConstraints::distribute_local_to_global, on the flux sparsity
// pattern of a DG mesh (FE_DGQ(2)^dim, 2-D and 3-D, p4est, 1 and 2 ranks):
// every locally owned cell adds a local matrix of its DoFs and every
// interior face one of the DoFs of both its cells (entries made from the
// cell and face numbers, so the two matrices receive the same values), with
// the DoFs of boundary 0 constrained to zero. Blocks whose rows are all
// owned and unconstrained take the direct path, the others (constrained
// DoFs; on 2 ranks the faces towards the other rank's cells) deal.II's.
// Checked: the two matrices are the same to the bit, every entry; the
// matrix is not zero; and most blocks had all their DoFs owned and
// unconstrained (the direct path was taken).
#include <plyfrac/discretization/matrix_scatter.h>

#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <Epetra_CrsMatrix.h>

#include "../tests.h"

using namespace plyfrac_tests;
using namespace dealii;

namespace
{
  /// The largest |K1 - K2| over the locally owned rows, the largest |K1|,
  /// and whether the two have the same pattern (over all ranks).
  std::array<double, 2>
  difference(const TrilinosWrappers::SparseMatrix &K1,
             const TrilinosWrappers::SparseMatrix &K2)
  {
    const Epetra_CrsMatrix &A = K1.trilinos_matrix(), &B = K2.trilinos_matrix();
    double                  worst = 0., largest = 0.;
    for (int row = 0; row < A.NumMyRows(); ++row)
      {
        int     na = 0, nb = 0;
        double *va = nullptr, *vb = nullptr;
        int    *ia = nullptr, *ib = nullptr;
        A.ExtractMyRowView(row, na, va, ia);
        B.ExtractMyRowView(row, nb, vb, ib);
        if (na != nb)
          {
            worst = 1e300;
            break;
          }
        for (int k = 0; k < na; ++k)
          {
            worst   = std::max(worst, std::abs(va[k] - vb[k]));
            largest = std::max(largest, std::abs(va[k]));
          }
      }
    return {{Utilities::MPI::max(worst, MPI_COMM_WORLD),
             Utilities::MPI::max(largest, MPI_COMM_WORLD)}};
  }

  template <int dim>
  void
  run()
  {
    parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_cube(tria, 4);
    FESystem<dim>   fe(FE_DGQ<dim>(2), dim);
    DoFHandler<dim> dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    const IndexSet owned = dof_handler.locally_owned_dofs();
    IndexSet       relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    AffineConstraints<double> constraints(relevant);
    // DG DoFs have no boundary support in deal.II's sense: constrain the
    // DoFs of the cells at boundary 0 (x = 0) instead.
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if ((cell->is_locally_owned() || cell->is_ghost()) &&
          cell->center()[0] < 0.25)
        {
          cell->get_dof_indices(dofs);
          for (const auto d : dofs)
            constraints.add_line(d);
        }
    constraints.close();
    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_flux_sparsity_pattern(dof_handler, dsp, constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp,
                                               owned,
                                               MPI_COMM_WORLD,
                                               relevant);
    TrilinosWrappers::SparseMatrix direct, reference;
    direct.reinit(owned, owned, dsp, MPI_COMM_WORLD);
    reference.reinit(owned, owned, dsp, MPI_COMM_WORLD);

    std::vector<types::global_dof_index> joint;
    FullMatrix<double>                   local;
    unsigned int                         blocks = 0, direct_blocks = 0;
    // Whether a block takes add_local_matrix()'s direct path.
    const auto all_free = [&](const std::vector<types::global_dof_index> &d) {
      for (const auto i : d)
        if (!owned.is_element(i) || constraints.is_constrained(i))
          return false;
      return true;
    };
    const auto fill = [&](const unsigned int n, const double seed) {
      local.reinit(n, n);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          local(i, j) = std::sin(seed + 0.37 * i + 0.11 * j * j) + (i == j);
    };
    // The block of @p block_dofs with the entries of @p seed, both ways.
    const auto add_block =
      [&](const std::vector<types::global_dof_index> &block_dofs,
          const double                                seed) {
        fill(block_dofs.size(), seed);
        plyfrac::discretization::add_local_matrix(local,
                                                  block_dofs,
                                                  constraints,
                                                  direct);
        constraints.distribute_local_to_global(local, block_dofs, reference);
        ++blocks;
        direct_blocks += all_free(block_dofs);
      };
    std::vector<types::global_dof_index> other(dofs.size());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          add_block(dofs, cell->active_cell_index());
          for (const unsigned int f : cell->face_indices())
            if (!cell->at_boundary(f) && cell->neighbor(f)->id() < cell->id())
              {
                cell->neighbor(f)->get_dof_indices(other);
                joint = dofs;
                joint.insert(joint.end(), other.begin(), other.end());
                add_block(joint, 1000. + 7. * cell->active_cell_index() + f);
              }
        }
    direct.compress(VectorOperation::add);
    reference.compress(VectorOperation::add);
    const auto [worst, largest] = difference(direct, reference);
    const unsigned int n_blocks = Utilities::MPI::sum(blocks, MPI_COMM_WORLD),
                       n_direct =
                         Utilities::MPI::sum(direct_blocks, MPI_COMM_WORLD);
    if (root())
      std::cout << dim << "-D, FE_DGQ(2)^" << dim << ", " << n_blocks
                << " cell and face blocks" << std::endl;
    check(std::to_string(dim) +
            "-D: every entry the same to the bit as through "
            "distribute_local_to_global",
          worst == 0.);
    check(std::to_string(dim) + "-D: the matrix is not zero", largest > 1.);
    check(std::to_string(dim) + "-D: over half of the blocks on the direct "
                                "path",
          2 * n_direct > n_blocks);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  run<2>();
  run<3>();
  return failures();
}
