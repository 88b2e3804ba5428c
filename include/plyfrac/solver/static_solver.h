#ifndef plyfrac_solver_static_solver_h
#define plyfrac_solver_static_solver_h

#include <plyfrac/solver/step_observer.h>

#include <string>

namespace plyfrac
{
  namespace solver
  {
    /// Figures of a static run.
    struct StaticSummary
    {
      unsigned int steps             = 0;
      unsigned int newton_iterations = 0;
      unsigned int linear_iterations = 0;
      unsigned int n_dofs            = 0;
      /// Load increments solved (more than steps after cut-backs).
      unsigned int increments = 0;
      /// Increments undone and halved after a failed solve.
      unsigned int cutbacks = 0;
      /// Refinement batches done (Solver/Refinement).
      unsigned int refinements = 0;
      /// The Krylov method used: "CG" or "GMRES".
      std::string linear_solver;
      double      wall_seconds_linear   = 0.;
      double      wall_seconds_assembly = 0.;
      /// Direct solver: symbolic and numeric factorisations (a symbolic
      /// one per sparsity pattern) and their wall times (s), and the wall
      /// time of its solves (s).
      unsigned int symbolic_factorisations = 0, numeric_factorisations = 0;
      /// Direct solver: tangents with the values of the last factorisation
      /// (not factorised again).
      unsigned int reused_factorisations = 0;
      /// Tangent assemblies and their wall time (s) per assembly: in all,
      /// per locally owned cell (bulk plies) and per DE face (us).
      unsigned int tangent_assemblies = 0;
      double       us_per_assembly = 0., us_per_cell = 0., us_per_face = 0.;
      /// Direct solver with Factorisation reuse: solves by GMRES on a kept
      /// factorisation, and their iterations in all.
      unsigned int preconditioned_solves = 0, preconditioned_iterations = 0;
      double       wall_seconds_symbolic = 0., wall_seconds_numeric = 0.,
             wall_seconds_direct_solves = 0.;
      /// Solver/Static/Stabilisation: the largest norm of the spring
      /// forces at a converged increment over the norm of the external
      /// forces (dimensionless).
      double max_stabilisation_ratio = 0.;
    };

    /**
     * Quasi-static load stepping: at each step t_k = k T / N the Dirichlet
     * values and loads of t_k are applied and Newton-Raphson iterates
     * K_t du = f_ext - f_int(u) until the residual falls below the
     * tolerance. K_t is the consistent tangent (D_ct of the ply material at
     * the current iterate, from the converged history of the last step), so
     * Checkpoints (issue 22) are written at the end of the load steps the
     * observer asks for; with @p restart the run continues from one.
     * Newton converges quadratically; the Krylov solve is CG, or
     * right-preconditioned GMRES when the tangent may be unsymmetric, with
     * Trilinos ML AMG whose near null space is the rigid-body modes. The
     * material history is committed once a step converges. Throws RunError
     * when Newton, the Krylov solver or a return map does not converge,
     * naming the step, the iteration and the cause.
     */
    template <int dim>
    StaticSummary
    run_static(SolidModel<dim>   &model,
               StepObserver<dim> &observer,
               RestartData       *restart = nullptr);

    /// The vectors of a static checkpoint: u, the loads and internal forces
    /// of the last increment, and path following's last accepted state and
    /// increment.
    constexpr unsigned int n_static_checkpoint_vectors = 5;
  } // namespace solver
} // namespace plyfrac

#endif
