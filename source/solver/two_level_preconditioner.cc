#include <plyfrac/solver/direct_factorisation.h>
#include <plyfrac/solver/two_level_preconditioner.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/trilinos_index_access.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <Teuchos_ParameterList.hpp>
#include <algorithm>
#include <map>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    template <int dim>
    std::vector<double>
    rigid_body_modes(const hp::MappingCollection<dim> &mapping,
                     const DoFHandler<dim>            &dof_handler)
    {
      const IndexSet &owned = dof_handler.locally_owned_dofs();
      std::map<types::global_dof_index, Point<dim>> support_points;
      DoFTools::map_dofs_to_support_points(mapping,
                                           dof_handler,
                                           support_points);
      const unsigned int  n_modes = (dim == 2 ? 3 : 6);
      const unsigned int  n_local = owned.n_elements();
      std::vector<double> modes(n_modes * n_local, 0.);
      // Component of each owned DoF (by local index), from the cells.
      std::vector<unsigned int>            component(n_local, 0);
      std::vector<types::global_dof_index> dofs;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() || cell->is_ghost())
          {
            dofs.resize(cell->get_fe().n_dofs_per_cell());
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              if (owned.is_element(dofs[i]))
                component[owned.index_within_set(dofs[i])] =
                  cell->get_fe().system_to_component_index(i).first;
          }
      unsigned int local = 0;
      for (const auto i : owned)
        {
          const Point<dim>  &x       = support_points[i];
          const unsigned int c       = component[local];
          modes[c * n_local + local] = 1.;
          if (dim == 2)
            modes[2 * n_local + local] = (c == 0 ? -x[1] : x[0]);
          else
            {
              // Rotations about z, x, y.
              const double rz[3]         = {-x[1], x[0], 0.};
              const double rx[3]         = {0., -x[2], x[1]};
              const double ry[3]         = {x[2], 0., -x[0]};
              modes[3 * n_local + local] = rz[c];
              modes[4 * n_local + local] = rx[c];
              modes[5 * n_local + local] = ry[c];
            }
          ++local;
        }
      return modes;
    }



    namespace
    {
      template <int dim>
      using CellIterator = typename DoFHandler<dim>::active_cell_iterator;

      /// The measure (mm^2, mm in 2-D) of each face of @p cell.
      template <int dim>
      std::vector<double>
      face_measures(const CellIterator<dim> &cell)
      {
        std::vector<double> measures;
        for (const auto f : cell->face_indices())
          measures.push_back(cell->face(f)->measure());
        return measures;
      }

      /**
       * The locally owned cells in columns through the thickness: a thin
       * cell (its largest face at least twice its smallest) is joined to
       * its owned neighbours of the same level across its large faces
       * (over half its largest), so a laminate of thin plies falls into
       * stacks of cells across the plies. Each stack is sorted along the
       * normal of its first cell's largest face. A cell that is not thin
       * stands alone.
       */
      template <int dim>
      std::vector<std::vector<CellIterator<dim>>>
      cell_columns(const DoFHandler<dim> &dof_handler)
      {
        std::vector<CellIterator<dim>>              cells;
        std::map<std::pair<int, int>, unsigned int> index_of;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              index_of[{cell->level(), cell->index()}] = cells.size();
              cells.push_back(cell);
            }
        std::vector<unsigned int> parent(cells.size());
        for (unsigned int c = 0; c < cells.size(); ++c)
          parent[c] = c;
        const auto root = [&](unsigned int c) {
          while (parent[c] != c)
            c = parent[c] = parent[parent[c]];
          return c;
        };
        std::vector<Tensor<1, dim>> thin_direction(cells.size());
        for (unsigned int c = 0; c < cells.size(); ++c)
          {
            const auto  &cell     = cells[c];
            const auto   measures = face_measures<dim>(cell);
            const double largest =
              *std::max_element(measures.begin(), measures.end());
            const double smallest =
              *std::min_element(measures.begin(), measures.end());
            if (largest < 2. * smallest)
              continue;
            for (const auto f : cell->face_indices())
              {
                if (measures[f] == largest)
                  thin_direction[c] = cell->face(f)->center() - cell->center();
                if (measures[f] <= 0.5 * largest || cell->at_boundary(f) ||
                    cell->neighbor_is_coarser(f) ||
                    !cell->neighbor(f)->is_active() ||
                    !cell->neighbor(f)->is_locally_owned())
                  continue;
                const auto neighbor = index_of.find(
                  {cell->neighbor(f)->level(), cell->neighbor(f)->index()});
                parent[root(c)] = root(neighbor->second);
              }
          }
        std::map<unsigned int, std::vector<unsigned int>> stacks;
        for (unsigned int c = 0; c < cells.size(); ++c)
          stacks[root(c)].push_back(c);
        std::vector<std::vector<CellIterator<dim>>> columns;
        for (auto &[first, members] : stacks)
          {
            const Tensor<1, dim> n = thin_direction[members.front()];
            std::sort(members.begin(),
                      members.end(),
                      [&](const unsigned int a, const unsigned int b) {
                        return cells[a]->center() * n < cells[b]->center() * n;
                      });
            columns.emplace_back();
            for (const unsigned int m : members)
              columns.back().push_back(cells[m]);
          }
        return columns;
      }
    } // namespace



    namespace
    {
      /// @p m (rows x columns) into @p out, row after row.
      void
      store(const FullMatrix<double> &m, double *out)
      {
        for (unsigned int i = 0; i < m.m(); ++i)
          for (unsigned int j = 0; j < m.n(); ++j)
            out[i * m.n() + j] = m(i, j);
      }

      /// y -= M x, M (n x k) row after row.
      void
      subtract_product(const double      *M,
                       const unsigned int n,
                       const unsigned int k,
                       const double      *x,
                       double            *y)
      {
        for (unsigned int i = 0; i < n; ++i)
          {
            double s = 0.;
            for (unsigned int j = 0; j < k; ++j)
              s += M[i * k + j] * x[j];
            y[i] -= s;
          }
      }

      /// y = M x, M (n x n) row after row.
      void
      product(const double *M, const unsigned int n, const double *x, double *y)
      {
        for (unsigned int i = 0; i < n; ++i)
          {
            double s = 0.;
            for (unsigned int j = 0; j < n; ++j)
              s += M[i * n + j] * x[j];
            y[i] = s;
          }
      }
    } // namespace



    template <int dim>
    void
    initialize_rigid_body_amg(TrilinosWrappers::PreconditionAMG    &amg,
                              const TrilinosWrappers::SparseMatrix &K,
                              std::vector<double>                  &modes,
                              const unsigned int                    degree)
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = true;
      data.higher_order_elements = (degree > 1);
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 0.02;
      Teuchos::ParameterList              ml;
      std::unique_ptr<Epetra_MultiVector> constant_modes;
      data.set_parameters(ml, constant_modes, K);
      ml.set("null space: type", "pre-computed");
      ml.set("null space: dimension", dim == 2 ? 3 : 6);
      ml.set("null space: vectors", modes.data());
      amg.initialize(K, ml);
    }



    /**
     * dst = D^-1 src with D the blocks of K on the cell columns, solved
     * exactly. A column's DoFs fall into one segment per cell (the DoFs of
     * a DG cell; the owned continuous DoFs of a cell not taken by an
     * earlier cell), ordered across the plies, so that its block is block
     * tridiagonal (a cell couples with the cells above and below it) and
     * is factorised by block Gaussian elimination: S_0 = D_0, G_k = L_k
     * S_(k-1)^-1, S_k = D_k - G_k U_(k-1), with the LAPACK inverses of the
     * S_k kept. Its memory and work grow with the cells of the column, not
     * with their square. A column with couplings beyond neighbouring cells
     * (not met in the laminate and bend meshes) is split into its cells.
     * Off-process couplings are not in D (the blocks are local).
     */
    template <int dim>
    class TwoLevelPreconditioner<dim>::BlockJacobi
    {
    public:
      /// The columns and segments of the current mesh.
      explicit BlockJacobi(const discretization::FESpace<dim> &space)
          : owned(space.locally_owned_dofs)
      {
        make_segments(space);
      }

      /// The factors of the column blocks of @p K.
      void
      initialize(const TrilinosWrappers::SparseMatrix &K)
      {
        extract_blocks(K);
        factorise();
      }

      void
      vmult(VectorType &dst, const VectorType &src) const
      {
        std::vector<double> z, y;
        for (unsigned int c = 0; c + 1 < column_start.size(); ++c)
          {
            const unsigned int first = column_start[c],
                               last  = column_start[c + 1];
            const unsigned int begin = segment_start[first],
                               end   = segment_start[last];
            z.resize(end - begin);
            y.resize(end - begin);
            for (unsigned int k = begin; k < end; ++k)
              z[k - begin] = src.local_element(local_dofs[k]);
            // Forward: z_k -= G_k z_(k-1).
            for (unsigned int s = first + 1; s < last; ++s)
              subtract_product(factors.data() + coupling_below[s],
                               size(s),
                               size(s - 1),
                               z.data() + segment_start[s - 1] - begin,
                               z.data() + segment_start[s] - begin);
            // Backward: y_k = S_k^-1 (z_k - U_k y_(k+1)).
            for (unsigned int s = last; s-- > first;)
              {
                double *zs = z.data() + segment_start[s] - begin;
                if (s + 1 < last)
                  subtract_product(factors.data() + coupling_above[s],
                                   size(s),
                                   size(s + 1),
                                   y.data() + segment_start[s + 1] - begin,
                                   zs);
                product(factors.data() + inverse[s],
                        size(s),
                        zs,
                        y.data() + segment_start[s] - begin);
              }
            for (unsigned int k = begin; k < end; ++k)
              dst.local_element(local_dofs[k]) = y[k - begin];
          }
      }

      /// Memory of the factors (bytes, this rank).
      std::size_t
      memory_consumption() const
      {
        return factors.size() * sizeof(double);
      }

    private:
      unsigned int
      size(const unsigned int s) const
      {
        return segment_start[s + 1] - segment_start[s];
      }

      void
      make_segments(const discretization::FESpace<dim> &space)
      {
        const unsigned int n_owned = owned.n_elements();
        segment_of.assign(n_owned, numbers::invalid_unsigned_int);
        segment_start.assign(1, 0);
        column_start.assign(1, 0);
        local_dofs.clear();
        std::vector<types::global_dof_index> dofs;
        for (const auto &column : cell_columns(space.dof_handler))
          {
            for (const auto &cell : column)
              {
                const unsigned int segment = segment_start.size() - 1;
                dofs.resize(cell->get_fe().n_dofs_per_cell());
                cell->get_dof_indices(dofs);
                for (const auto g : dofs)
                  if (owned.is_element(g))
                    {
                      const unsigned int l = owned.index_within_set(g);
                      if (segment_of[l] == numbers::invalid_unsigned_int)
                        {
                          segment_of[l] = segment;
                          local_dofs.push_back(l);
                        }
                    }
                if (local_dofs.size() > segment_start.back())
                  segment_start.push_back(local_dofs.size());
              }
            if (segment_start.size() - 1 > column_start.back())
              column_start.push_back(segment_start.size() - 1);
          }
        column_of.assign(segment_start.size() - 1, 0);
        for (unsigned int c = 0; c + 1 < column_start.size(); ++c)
          for (unsigned int s = column_start[c]; s < column_start[c + 1]; ++s)
            column_of[s] = c;
        position.assign(n_owned, 0);
        for (unsigned int s = 0; s + 1 < segment_start.size(); ++s)
          for (unsigned int k = segment_start[s]; k < segment_start[s + 1]; ++k)
            position[local_dofs[k]] = k - segment_start[s];
      }

      /// D_k, L_k (below the diagonal) and U_k (above) of every segment.
      void
      extract_blocks(const TrilinosWrappers::SparseMatrix &K)
      {
        const unsigned int n_segments = segment_start.size() - 1;
        diagonal.resize(n_segments);
        below.resize(n_segments);
        above.resize(n_segments);
        for (unsigned int s = 0; s < n_segments; ++s)
          {
            const bool has_below = s > column_start[column_of[s]];
            const bool has_above = s + 1 < column_start[column_of[s] + 1];
            diagonal[s].reinit(size(s), size(s));
            below[s].reinit(size(s), has_below ? size(s - 1) : 0);
            above[s].reinit(size(s), has_above ? size(s + 1) : 0);
          }
        split_column.assign(column_start.size() - 1, false);
        // Owned local index (or -1) of each column of K's column map.
        const Epetra_CrsMatrix &A = K.trilinos_matrix();
        std::vector<int>        owned_column(A.ColMap().NumMyElements(), -1);
        for (int c = 0; c < A.ColMap().NumMyElements(); ++c)
          {
            const auto g = TrilinosWrappers::global_index(A.ColMap(), c);
            if (owned.is_element(g))
              owned_column[c] = owned.index_within_set(g);
          }
        for (unsigned int s = 0; s < n_segments; ++s)
          for (unsigned int k = segment_start[s]; k < segment_start[s + 1]; ++k)
            {
              const unsigned int row = k - segment_start[s];
              const int          local_row =
                A.RowMap().LID(static_cast<TrilinosWrappers::types::int_type>(
                  owned.nth_index_in_set(local_dofs[k])));
              int     n_entries = 0;
              double *values    = nullptr;
              int    *columns   = nullptr;
              A.ExtractMyRowView(local_row, n_entries, values, columns);
              for (int e = 0; e < n_entries; ++e)
                {
                  const int l = owned_column[columns[e]];
                  if (l < 0 || column_of[segment_of[l]] != column_of[s])
                    continue;
                  const unsigned int t = segment_of[l];
                  if (t == s)
                    diagonal[s](row, position[l]) = values[e];
                  else if (t + 1 == s)
                    below[s](row, position[l]) = values[e];
                  else if (t == s + 1)
                    above[s](row, position[l]) = values[e];
                  else if (values[e] != 0.)
                    split_column[column_of[s]] = true;
                }
            }
      }

      /// Block Gaussian elimination down each column.
      void
      factorise()
      {
        const unsigned int n_segments = segment_start.size() - 1;
        inverse.resize(n_segments);
        coupling_below.resize(n_segments);
        coupling_above.resize(n_segments);
        std::size_t n_factors = 0;
        for (unsigned int s = 0; s < n_segments; ++s)
          {
            inverse[s] = n_factors;
            n_factors += size(s) * size(s);
            coupling_below[s] = n_factors;
            n_factors += below[s].m() * below[s].n();
            coupling_above[s] = n_factors;
            n_factors += above[s].m() * above[s].n();
          }
        factors.assign(n_factors, 0.);
        LAPACKFullMatrix<double> schur;
        FullMatrix<double>       previous_inverse, G, GU;
        for (unsigned int s = 0; s < n_segments; ++s)
          {
            const bool         split  = split_column[column_of[s]];
            const bool         inside = below[s].n() > 0 && !split;
            FullMatrix<double> S(diagonal[s]);
            if (inside)
              {
                // G = L S_(k-1)^-1, S = D - G U_(k-1).
                G.reinit(size(s), size(s - 1));
                below[s].mmult(G, previous_inverse);
                GU.reinit(size(s), size(s));
                G.mmult(GU, above[s - 1]);
                S.add(-1., GU);
                store(G, factors.data() + coupling_below[s]);
              }
            if (above[s].n() > 0 && !split)
              store(above[s], factors.data() + coupling_above[s]);
            schur.reinit(size(s), size(s));
            schur = S;
            schur.invert();
            previous_inverse.reinit(size(s), size(s));
            for (unsigned int i = 0; i < size(s); ++i)
              for (unsigned int j = 0; j < size(s); ++j)
                previous_inverse(i, j) = schur(i, j);
            store(previous_inverse, factors.data() + inverse[s]);
          }
        diagonal.clear();
        below.clear();
        above.clear();
      }

      std::vector<unsigned int> segment_of, position, segment_start,
        column_start, column_of, local_dofs;
      std::vector<bool>               split_column;
      std::vector<FullMatrix<double>> diagonal, below, above;
      /// Offsets into factors: S_k^-1, G_k and U_k of each segment.
      std::vector<std::size_t> inverse, coupling_below, coupling_above;
      std::vector<double>      factors;
      const IndexSet           owned;
    };



    /// Chebyshev smoothing of K with the block-Jacobi inverse D^-1.
    template <int dim>
    class TwoLevelPreconditioner<dim>::Smoother
        : public PreconditionChebyshev<TrilinosWrappers::SparseMatrix,
                                       VectorType,
                                       BlockJacobi>
    {};



    template <int dim>
    TwoLevelPreconditioner<dim>::TwoLevelPreconditioner(
      const discretization::FESpace<dim> &space,
      MPI_Comm                            comm,
      const unsigned int                  smoothing_degree)
        : space(space)
        , comm(comm)
        , smoothing_degree(smoothing_degree)
        , coarse_degree(1)
    {
      make_coarse_space();
      make_interpolation();
      blocks = std::make_shared<BlockJacobi>(space);
    }



    template <int dim>
    TwoLevelPreconditioner<dim>::~TwoLevelPreconditioner() = default;



    template <int dim>
    void
    TwoLevelPreconditioner<dim>::make_coarse_space()
    {
      coarse_fe =
        std::make_unique<FESystem<dim>>(FE_Q<dim>(coarse_degree), dim);
      coarse_dof_handler.reinit(space.dof_handler.get_triangulation());
      coarse_dof_handler.distribute_dofs(*coarse_fe);
      coarse_owned = coarse_dof_handler.locally_owned_dofs();
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(coarse_dof_handler, relevant);
      coarse_constraints.clear();
      coarse_constraints.reinit(relevant);
      DoFTools::make_hanging_node_constraints(coarse_dof_handler,
                                              coarse_constraints);
      coarse_constraints.close();
      const hp::MappingCollection<dim> q1(MappingQ<dim>(1));
      coarse_modes = rigid_body_modes(q1, coarse_dof_handler);
    }



    template <int dim>
    void
    TwoLevelPreconditioner<dim>::make_interpolation()
    {
      // Each row of P holds the coarse shape functions at one support point
      // of the model's space, the same from every cell that has the point:
      // it is written once, from the first owned cell that has it.
      const FiniteElement<dim>       &coarse_fe = coarse_dof_handler.get_fe();
      std::vector<FullMatrix<double>> local(space.fe.size());
      for (unsigned int k = 0; k < space.fe.size(); ++k)
        {
          const FiniteElement<dim> &fe = space.fe[k];
          local[k].reinit(fe.n_dofs_per_cell(), coarse_fe.n_dofs_per_cell());
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              const unsigned int c = fe.system_to_component_index(i).first;
              for (unsigned int j = 0; j < coarse_fe.n_dofs_per_cell(); ++j)
                if (coarse_fe.system_to_component_index(j).first == c)
                  local[k](i, j) =
                    coarse_fe.shape_value_component(j,
                                                    fe.unit_support_point(i),
                                                    c);
            }
        }
      const IndexSet &owned = space.locally_owned_dofs;
      std::vector<std::map<types::global_dof_index, double>> rows(
        owned.n_elements());
      std::vector<bool>                    done(owned.n_elements(), false);
      std::vector<types::global_dof_index> dofs,
        coarse_dofs(coarse_fe.n_dofs_per_cell());
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const typename DoFHandler<dim>::active_cell_iterator coarse_cell(
              &cell->get_triangulation(),
              cell->level(),
              cell->index(),
              &coarse_dof_handler);
            coarse_cell->get_dof_indices(coarse_dofs);
            dofs.resize(cell->get_fe().n_dofs_per_cell());
            cell->get_dof_indices(dofs);
            const FullMatrix<double> &L = local[cell->active_fe_index()];
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                if (!owned.is_element(dofs[i]))
                  continue;
                const unsigned int l = owned.index_within_set(dofs[i]);
                if (done[l])
                  continue;
                done[l] = true;
                for (unsigned int j = 0; j < coarse_dofs.size(); ++j)
                  {
                    if (std::abs(L(i, j)) < 1e-13)
                      continue;
                    if (!coarse_constraints.is_constrained(coarse_dofs[j]))
                      rows[l][coarse_dofs[j]] += L(i, j);
                    else
                      for (const auto &[master, weight] :
                           *coarse_constraints.get_constraint_entries(
                             coarse_dofs[j]))
                        rows[l][master] += weight * L(i, j);
                  }
              }
          }
      TrilinosWrappers::SparsityPattern pattern(owned, coarse_owned, comm);
      unsigned int                      l = 0;
      for (const auto g : owned)
        {
          for (const auto &entry : rows[l])
            pattern.add(g, entry.first);
          ++l;
        }
      pattern.compress();
      interpolation.reinit(pattern);
      l = 0;
      for (const auto g : owned)
        {
          for (const auto &entry : rows[l])
            interpolation.set(g, entry.first, entry.second);
          ++l;
        }
      interpolation.compress(VectorOperation::insert);
    }



    template <int dim>
    void
    TwoLevelPreconditioner<dim>::initialize(
      const TrilinosWrappers::SparseMatrix &K)
    {
      matrix = &K;
      // The factorisation refers to the coarse matrix it was made of.
      coarse_direct.reset();
      TrilinosWrappers::SparseMatrix KP;
      K.mmult(KP, interpolation);
      interpolation.Tmmult(coarse_matrix, KP);

      // The coarse level is solved exactly while a sparse direct solve of
      // it is cheap, which makes the iterations independent of the ply
      // count (16 plies: 13 iterations against 59 with one AMG cycle).
      if (coarse_dof_handler.n_dofs() <= coarse_direct_limit)
        {
          coarse_direct = std::make_unique<DirectFactorisation>("Amesos_Mumps");
          // A singular coarse operator (a part without supports) is left
          // to AMG, and the Krylov solver reports what follows.
          if (!coarse_direct->factorise(coarse_matrix))
            {
              coarse_direct.reset();
              initialize_coarse_amg();
            }
        }
      else
        initialize_coarse_amg();

      blocks->initialize(K);
      typename Smoother::AdditionalData smoothing;
      smoothing.preconditioner      = blocks;
      smoothing.degree              = smoothing_degree;
      smoothing.smoothing_range     = 15.;
      smoothing.eig_cg_n_iterations = 12;
      smoother                      = std::make_unique<Smoother>();
      smoother->initialize(K, smoothing);

      residual.reinit(space.locally_owned_dofs, comm);
      correction.reinit(residual);
      coarse_residual.reinit(coarse_owned, comm);
      coarse_correction.reinit(coarse_residual);
    }



    template <int dim>
    void
    TwoLevelPreconditioner<dim>::initialize_coarse_amg()
    {
      initialize_rigid_body_amg<dim>(coarse_amg,
                                     coarse_matrix,
                                     coarse_modes,
                                     coarse_degree);
    }



    template <int dim>
    void
    TwoLevelPreconditioner<dim>::vmult(VectorType       &dst,
                                       const VectorType &src) const
    {
      // Pre-smoothing from zero.
      smoother->vmult(dst, src);
      // Coarse correction.
      matrix->vmult(residual, dst);
      residual.sadd(-1., 1., src);
      interpolation.Tvmult(coarse_residual, residual);
      if (coarse_direct)
        coarse_direct->solve(coarse_correction, coarse_residual);
      else
        coarse_amg.vmult(coarse_correction, coarse_residual);
      interpolation.vmult(correction, coarse_correction);
      dst += correction;
      // Post-smoothing.
      matrix->vmult(residual, dst);
      residual.sadd(-1., 1., src);
      smoother->vmult(correction, residual);
      dst += correction;
    }



    template <int dim>
    void
    TwoLevelPreconditioner<dim>::release()
    {
      smoother.reset();
      coarse_direct.reset();
      coarse_amg.clear();
      coarse_matrix.clear();
      matrix = nullptr;
    }



    template <int dim>
    types::global_dof_index
    TwoLevelPreconditioner<dim>::n_coarse_dofs() const
    {
      return coarse_dof_handler.n_dofs();
    }



    template std::vector<double>
    rigid_body_modes(const hp::MappingCollection<2> &, const DoFHandler<2> &);
    template std::vector<double>
    rigid_body_modes(const hp::MappingCollection<3> &, const DoFHandler<3> &);
    template void
    initialize_rigid_body_amg<2>(TrilinosWrappers::PreconditionAMG &,
                                 const TrilinosWrappers::SparseMatrix &,
                                 std::vector<double> &,
                                 const unsigned int);
    template void
    initialize_rigid_body_amg<3>(TrilinosWrappers::PreconditionAMG &,
                                 const TrilinosWrappers::SparseMatrix &,
                                 std::vector<double> &,
                                 const unsigned int);
    template class TwoLevelPreconditioner<2>;
    template class TwoLevelPreconditioner<3>;
  } // namespace solver
} // namespace plyfrac
