#ifndef plyfrac_solver_explicit_solver_h
#define plyfrac_solver_explicit_solver_h

#include <plyfrac/solver/step_observer.h>

namespace plyfrac
{
  namespace solver
  {
    /// Figures of an explicit run.
    struct ExplicitSummary
    {
      unsigned int steps     = 0;
      double       time_step = 0.;
      /// Stable step estimated by power iteration (s), before the safety
      /// factor.
      double estimated_critical_time_step = 0.;
      double wall_seconds_stepping        = 0.;
      double max_relative_energy_error    = 0.;
      double final_time                   = 0.;
      /// Refinement batches done (Solver/Refinement).
      unsigned int refinements = 0;
    };

    /**
     * Central-difference explicit dynamics with a lumped mass:
     * v_{n+1/2} = v_{n-1/2} + dt a_n, u_{n+1} = u_n + dt v_{n+1/2},
     * a_{n+1} = M^{-1} (f_ext - f_int(u_{n+1}) - C v_{n+1/2}) with Rayleigh
     * damping C = alpha M + beta K. Energies are integrated with the
     * trapezoidal rule. Throws RunError when the energy grows without
     * bound (unstable step) or becomes NaN, before anything invalid is
     * reported.
     */
    template <int dim>
    ExplicitSummary
    run_explicit(SolidModel<dim> &model, StepObserver<dim> &observer);

    /**
     * Stable time step (s) of central differences: 2 / sqrt(lambda_max) of
     * M^{-1} K, lambda_max from @p power_iterations power iterations and
     * raised by a margin that covers the iteration's under-estimate; with
     * Rayleigh damping beta the step is reduced accordingly.
     */
    template <int dim>
    double
    estimate_critical_time_step(const SolidModel<dim> &model,
                                const unsigned int     power_iterations);
  } // namespace solver
} // namespace plyfrac

#endif
