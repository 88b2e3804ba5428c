#ifndef plyfrac_solver_tangent_solver_h
#define plyfrac_solver_tangent_solver_h

#include <plyfrac/solver/direct_factorisation.h>
#include <plyfrac/solver/solid_model.h>
#include <plyfrac/solver/two_level_preconditioner.h>

#include <deal.II/lac/trilinos_precondition.h>

#include <memory>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /**
     * The linear solve of a Newton step, K x = b with the tangent K (N/mm)
     * of SolidModel::assemble_stiffness() (Solver/Static/Linear solver):
     * a direct factorisation (Amesos KLU or MUMPS) with up to two steps of
     * iterative refinement, or ML AMG (near null space: the rigid-body
     * modes) with CG, or right-preconditioned GMRES when the tangent may
     * be unsymmetric. One factorisation (or AMG hierarchy) per tangent
     * serves every right-hand side of it. Failures throw RunError with
     * their cause (a singular tangent, a Krylov solve that did not
     * converge, naming the load step and Newton iteration).
     */
    template <int dim>
    class TangentSolver
    {
    public:
      /// @p unsymmetric: the tangent may be unsymmetric (GMRES in auto).
      TangentSolver(const SolverParameters &parameters,
                    const bool              unsymmetric,
                    MPI_Comm                comm);

      /// The rigid-body modes of the model's current mesh (again after
      /// every refinement).
      void
      setup(const SolidModel<dim> &model);

      /// Two-level preconditioner: the DoFs of its coarse space, else 0.
      dealii::types::global_dof_index
      n_coarse_dofs() const
      {
        return two_level ? two_level->n_coarse_dofs() : 0;
      }

      /// True for the direct solver.
      bool
      direct() const
      {
        return use_direct;
      }

      /// "direct (KLU)", "direct (MUMPS)", "GMRES" or "CG", the latter two
      /// followed by " (two-level)" with that preconditioner.
      std::string
      name() const;

      /// Direct: the factorisation (its counters and times); else null.
      const DirectFactorisation *
      direct_factorisation() const
      {
        return direct_solver.get();
      }

      /// Drop the factorisation or AMG hierarchy (before the matrix it was
      /// made of is cleared or reinitialised: MUMPS refers to it until it
      /// is destroyed).
      void
      release()
      {
        direct_solver.reset();
        amg.reset();
        if (two_level)
          two_level->release();
        matrix = nullptr;
      }

      /// Factorise @p K, or build its AMG hierarchy; K must outlive the
      /// solves that follow and this factorisation (release()).
      void
      factorise(const dealii::TrilinosWrappers::SparseMatrix &K);

      /**
       * x = K^-1 b for the K of the last factorise(). Direct: with
       * @p refine, iterative refinement and the singularity check. Krylov:
       * from x = 0 to the relative tolerance times @p norm (N). Returns
       * the iterations (1 for a direct solve).
       */
      unsigned int
      solve(VectorType        &x,
            const VectorType  &b,
            const double       norm,
            const bool         refine,
            const unsigned int step,
            const unsigned int iteration);

    private:
      /// Direct: x refined against b, or RunError if K is singular.
      void
      refine_direct_solution(VectorType &x, const VectorType &b);

      /// Direct: a new factorisation of the current tangent, or RunError
      /// naming why it failed.
      void
      factorise_direct();

      /// Direct with Factorisation reuse: whether the factorisation is of
      /// an earlier tangent (solves then go through GMRES), and whether
      /// the next tangent gets a new one (GMRES needed over half its
      /// allowance).
      bool kept_factorisation = false, refresh_factorisation = false;

      const SolverParameters &parameters;
      MPI_Comm                comm;
      /// Set by setup(): Linear solver = auto chooses by the model's size.
      bool        use_direct = false;
      bool        use_gmres  = false;
      std::string direct_package;
      /// Whether some ply material or interface law makes the tangent
      /// unsymmetric (GMRES, else CG).
      const bool                                    unsymmetric;
      unsigned int                                  degree = 1;
      std::vector<double>                           modes;
      const dealii::TrilinosWrappers::SparseMatrix *matrix = nullptr;
      /// Direct: kept across tangents, so a tangent of the same sparsity
      /// pattern reuses the symbolic factorisation.
      std::unique_ptr<DirectFactorisation>                       direct_solver;
      std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> amg;
      /// Preconditioner = two-level: made per mesh by setup().
      std::unique_ptr<TwoLevelPreconditioner<dim>> two_level;
    };
  } // namespace solver
} // namespace plyfrac

#endif
