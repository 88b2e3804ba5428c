#ifndef plyfrac_solver_explicit_solver_h
#define plyfrac_solver_explicit_solver_h

#include <plyfrac/solver/stable_time_step.h>
#include <plyfrac/solver/step_observer.h>

namespace plyfrac
{
  namespace solver
  {
    /// Figures of an explicit run.
    struct ExplicitSummary
    {
      unsigned int steps = 0;
      /// The smallest time step of the run (s), and the first.
      double time_step       = 0.;
      double first_time_step = 0.;
      /// How often the step was changed during the run (refinement, opened
      /// faces, stretch, contact).
      unsigned int time_step_changes = 0;
      /// Stable step estimated by power iteration (s), before the safety
      /// factor.
      double estimated_critical_time_step = 0.;
      double wall_seconds_stepping        = 0.;
      double max_relative_energy_error    = 0.;
      double final_time                   = 0.;
      /// Refinement batches done (Solver/Refinement).
      unsigned int refinements = 0;
      /// Quasi-static load-point control (Solver/Explicit/Quasi-static):
      /// the largest load (N) and the load point's displacement there (mm).
      bool   load_point_control           = false;
      double peak_load                    = 0.;
      double peak_load_point_displacement = 0.;
      /// Kinetic / internal energy at the peak (dimensionless): a few per
      /// cent at most in a quasi-static run.
      double kinetic_ratio_at_peak = 0.;
      /// The load fell below Collapse fraction of its peak.
      bool collapsed = false;
    };

    /**
     * Central-difference explicit dynamics with a lumped mass:
     * v_{n+1/2} = v_{n-1/2} + dt a_n, u_{n+1} = u_n + dt v_{n+1/2},
     * a_{n+1} = M^{-1} (f_ext - f_int(u_{n+1}) - C v_{n+1/2}) with Rayleigh
     * damping C = alpha M + beta K. Energies are integrated with the
     * trapezoidal rule. With Solver/Explicit/Quasi-static/Load point
     * displacement the load factor lambda_n of the loads is the one for
     * which the central-difference update puts the load point on its path:
     * c . u_{n+1} = delta(t_{n+1}), i.e. lambda_n = (delta - c . u*) /
     * (dt^2 c . M^{-1} g) with u* the update without the loads' change g =
     * df_ext/dlambda and c = g / |G| (the static solver's load point); the
     * run ends when the load collapses after its peak. Throws RunError when the
     * energy grows without bound (unstable step) or becomes NaN, before
     * anything invalid is reported.
     *
     * Checkpoints (issue 22): at the end of the steps the observer asks for
     * (StepObserver::checkpoint_due()) the model, the vectors and every
     * scalar of the loop are saved; with @p restart the run continues from
     * such a checkpoint (the model set up from it) as if it had not
     * stopped. Throws RunStopped after a checkpoint a signal asked for.
     */
    template <int dim>
    ExplicitSummary
    run_explicit(SolidModel<dim>   &model,
                 StepObserver<dim> &observer,
                 RestartData       *restart = nullptr);

    /// The vectors of an explicit checkpoint: u, v_{n-1/2}, a, f_int,
    /// f_ext, f_contact and the displacement of the last contact search.
    constexpr unsigned int n_explicit_checkpoint_vectors = 7;
  } // namespace solver
} // namespace plyfrac

#endif
