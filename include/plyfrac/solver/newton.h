#ifndef plyfrac_solver_newton_h
#define plyfrac_solver_newton_h

#include <plyfrac/solver/solid_model.h>
#include <plyfrac/solver/tangent_solver.h>

#include <deal.II/base/timer.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /// What one Newton solve of an increment took.
    struct NewtonCounters
    {
      /// Newton iterations (the converged iterate's index).
      unsigned int iterations = 0;
      /// Krylov iterations (1 per direct solve).
      unsigned int linear_iterations = 0;
      /// The norm of the free residual (N) at each iteration.
      std::vector<double> residual_norms;
    };

    /**
     * The Newton-Raphson of a static increment, reusable by any driver
     * (doc/theory/foundation.md, "Static solver"). It owns the state of the
     * solve: the displacement u (mm) and its last converged value u_old, the
     * internal and external forces, the residual r = f_int(u) - f_ext(t) + k_s
     * (u - u_old) with the stabilisation springs k_s (N/mm, Solver/Static/
     * Stabilisation), the tangent and its TangentSolver. Two solves:
     *
     * - solve_load_controlled(): Newton on r(u, t) = 0 at a fixed t, the
     *   Dirichlet increment lifted with the converged tangent in the first
     *   iteration, an Armijo line search from the second on;
     * - solve_bordered(): Newton on [r(u, t) = 0, c . u = target] for (u,
     *   t), by bordering (two solves with the tangent per iteration), the
     *   path-following step of crack-opening and load-point control.
     *
     * Both stop at |r| <= Newton tolerance times the largest force norm of
     * the run so far, and only once every held branch of the softening
     * interface points is the law's own choice at the converged jumps (the
     * branch loop: a switched branch continues Newton, at most ten rounds).
     * They throw RunError, naming the load step, the iteration and the
     * cause (a failed return map, NaN, no convergence, an unsettled active
     * set, a singular bordered system); the caller undoes the increment
     * (undo_increment()) and cuts it back (IncrementControl).
     */
    template <int dim>
    class NewtonSolver
    {
    public:
      NewtonSolver(SolidModel<dim> &model, const SolverParameters &parameters);

      /// Vectors, constraints and linear solver on the model's current mesh
      /// (called by the constructor; again after each refinement, with u
      /// transferred by the caller). The springs are set again at the next
      /// tangent.
      void
      reinit();

      /**
       * The residual at load factor @p t (s): f_int(u) (trial states
       * updated), f_ext(t), r. The material statistics of the update are in
       * material_statistics.
       */
      void
      evaluate_residual(const double t);

      /// Newton on r(u, t) = 0 from u; @p lift: the increment of the
      /// Dirichlet values (mm, hanging constraints distributed) or zero.
      void
      solve_load_controlled(const unsigned int step,
                            const double       t,
                            const VectorType  &lift,
                            NewtonCounters    &counters);

      /**
       * Newton on [r(u, t) = 0, @p c . u = @p target] from u at the
       * converged load factor @p t_start, by bordering: K a = -r, K b =
       * -dr/dt, with dr/dt from the Dirichlet and load rates over one
       * nominal step @p h (exact for linear histories; it enters only the
       * bordered tangent). The first iteration takes the constraint's
       * increment whole, the next ones a line search on (du, dt).
       * @p load_point names the constraint in a failure. Returns t.
       */
      double
      solve_bordered(const unsigned int step,
                     const double       t_start,
                     const double       h,
                     const VectorType  &c,
                     const double       target,
                     const bool         load_point,
                     NewtonCounters    &counters);

      /// Back to the converged state of the last increment (u = u_old,
      /// the model's trial states reset), after a RunError of a solve.
      void
      undo_increment();

      /// The largest stabilisation spring force over the external force of
      /// the increment just converged (0 without springs).
      double
      stabilisation_ratio() const;

      /// Wall time (s) spent assembling the tangent and in linear solves.
      double
      assembly_seconds() const
      {
        return assembly_timer.wall_time();
      }

      double
      linear_seconds() const
      {
        return linear_timer.wall_time();
      }

      /// The direct solver's factorisation (counters, times), else null.
      const DirectFactorisation *
      direct_factorisation() const
      {
        return linear.direct_factorisation();
      }

      /// The linear solver's name (TangentSolver::name()).
      std::string
      linear_solver_name() const
      {
        return linear.name();
      }

      /// Displacement (mm; ghosts zeroed outside the solves) and its value
      /// at the last converged increment.
      VectorType u, u_old;
      /// f_int(u), f_ext(t) and r of the last evaluate_residual() (N).
      VectorType f_int, f_ext, residual;
      /// Homogeneous Dirichlet and hanging-node constraints.
      dealii::AffineConstraints<double> homogeneous;
      /// The material updates of the last residual.
      MaterialUpdateStatistics material_statistics;

    private:
      void
      assemble_tangent();

      double
      free_residual_norm() const;

      /// -r on the free DoFs; updates the force scale of the tolerance.
      VectorType
      free_rhs();

      /// The Armijo line search along du from u (see
      /// backtracking_line_search()); the load factor moves along with t =
      /// @p t_base + alpha @p dt (dt = 0 under load control). Returns alpha.
      double
      line_search(const double norm, const double t_base, const double dt);

      void
      check_material_points(const unsigned int step,
                            const double       t,
                            const unsigned int iteration) const;

      /// What the residual norm of an iteration says.
      enum class Progress
      {
        /// Below the tolerance, and every held branch settled.
        converged,
        /// Below the tolerance, but some branch changed: iterate again
        /// without a solve.
        branches_changed,
        /// Not yet: solve and update.
        iterate
      };

      /// The convergence test of both solves (@p may_converge: false for
      /// an iterate that is not yet admissible, the lift or the first
      /// bordered iteration); throws RunError after Max Newton iterations.
      Progress
      check_convergence(const unsigned int step,
                        const double       t,
                        const unsigned int iteration,
                        const double       norm,
                        const bool         may_converge,
                        const bool         bordered);

      /// The branch loop: true if no held branch changed.
      bool
      branches_settled(const unsigned int step,
                       const double       t,
                       const unsigned int iteration);

      SolidModel<dim>        &model;
      const SolverParameters &prm;

      dealii::TrilinosWrappers::SparseMatrix K;
      /// After K: a factorisation (MUMPS) refers to K until it is gone.
      TangentSolver<dim> linear;
      VectorType         du, f_lift, u_base, spring;
      bool               spring_set = false;

      /// Force scale of the tolerance (N): the largest force norm so far.
      double reference = 0.;
      /// Rounds of the branch loop in the current solve.
      unsigned int branch_rounds = 0;

      dealii::Timer assembly_timer, linear_timer;
    };
  } // namespace solver
} // namespace plyfrac

#endif
