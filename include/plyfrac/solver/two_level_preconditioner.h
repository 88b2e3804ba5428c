#ifndef plyfrac_solver_two_level_preconditioner_h
#define plyfrac_solver_two_level_preconditioner_h

#include <plyfrac/discretization/fe_space.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <memory>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /**
     * Rigid-body modes (dim translations, 1 or 3 rotations) at the support
     * points of the locally owned DoFs of @p dof_handler (a vector-valued
     * element with dim components), stored mode after mode as ML's "null
     * space: vectors" expects (lengths in mm).
     */
    template <int dim>
    std::vector<double>
    rigid_body_modes(const dealii::hp::MappingCollection<dim> &mapping,
                     const dealii::DoFHandler<dim>            &dof_handler);

    /**
     * @p amg made of @p K: ML smoothed aggregation (elliptic, two smoother
     * sweeps, aggregation threshold 0.02) with the near null space
     * @p modes of rigid_body_modes(), which ML refers to while @p amg lives;
     * @p degree is the polynomial degree of the space.
     */
    template <int dim>
    void
    initialize_rigid_body_amg(dealii::TrilinosWrappers::PreconditionAMG    &amg,
                              const dealii::TrilinosWrappers::SparseMatrix &K,
                              std::vector<double> &modes,
                              const unsigned int   degree);

    /**
     * The two-level (auxiliary-space) preconditioner of a tangent K on the
     * model's hp space (FE_Q and FE_DGQ cells, SIPG-coupled DE faces and
     * interlaminar laws), Solver/Static/Preconditioner = two-level:
     *
     *  - coarse space: the continuous FE_Q(1)^dim on the same mesh (with
     *    its hanging-node constraints), embedded in the model's space by
     *    the interpolation P at each cell's support points; coarse
     *    operator K_c = P^T K P (Galerkin), approximated by ML AMG with the
     *    coarse rigid-body modes;
     *  - smoother: Chebyshev iteration (degree 2) with the exact inverse
     *    of K's blocks on columns of cells: thin cells are joined to their
     *    neighbours across their large faces, so a column holds a stack of
     *    cells across the plies; its block (block tridiagonal: one segment
     *    of DoFs per cell) is factorised by block Gaussian elimination.
     *
     * One application is the symmetric V-cycle: pre-smoothing, coarse
     * correction, post-smoothing, so the preconditioner is symmetric for a
     * symmetric K (CG) and serves GMRES otherwise. The coarse space and P
     * are built once per mesh (setup()); the blocks, K_c and its AMG once
     * per tangent (initialize()).
     */
    template <int dim>
    class TwoLevelPreconditioner
    {
    public:
      using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

      TwoLevelPreconditioner(const discretization::FESpace<dim> &space,
                             MPI_Comm                            comm,
                             const unsigned int smoothing_degree = 2);

      ~TwoLevelPreconditioner();

      /// The tangent's blocks, K_c = P^T K P and its AMG; K must outlive
      /// the solves with this preconditioner.
      void
      initialize(const dealii::TrilinosWrappers::SparseMatrix &K);

      /// Drop the blocks, K_c and its AMG (before K goes).
      void
      release();

      /// dst = B src, one V-cycle (N -> mm).
      void
      vmult(VectorType &dst, const VectorType &src) const;

      /// DoFs of the coarse (continuous Q1) space.
      dealii::types::global_dof_index
      n_coarse_dofs() const;

    private:
      class BlockJacobi;
      class Smoother;

      void
      make_coarse_space();

      void
      make_interpolation();

      /// ML AMG of the coarse operator, above coarse_direct_limit.
      void
      initialize_coarse_amg();

      /// Largest coarse space solved by MUMPS (DoFs); AMG above.
      static constexpr dealii::types::global_dof_index coarse_direct_limit =
        200000;

      const discretization::FESpace<dim>           &space;
      MPI_Comm                                      comm;
      const unsigned int                            smoothing_degree;
      const unsigned int                            coarse_degree;
      std::unique_ptr<dealii::FiniteElement<dim>>   coarse_fe;
      dealii::DoFHandler<dim>                       coarse_dof_handler;
      dealii::AffineConstraints<double>             coarse_constraints;
      dealii::IndexSet                              coarse_owned;
      std::vector<double>                           coarse_modes;
      dealii::TrilinosWrappers::SparseMatrix        interpolation;
      dealii::TrilinosWrappers::SparseMatrix        coarse_matrix;
      dealii::TrilinosWrappers::PreconditionAMG     coarse_amg;
      const dealii::TrilinosWrappers::SparseMatrix *matrix = nullptr;
      std::unique_ptr<class DirectFactorisation>    coarse_direct;
      std::shared_ptr<BlockJacobi>                  blocks;
      std::unique_ptr<Smoother>                     smoother;
      mutable VectorType residual, correction, coarse_residual,
        coarse_correction;
    };
  } // namespace solver
} // namespace plyfrac

#endif
