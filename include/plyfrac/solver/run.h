#ifndef plyfrac_solver_run_h
#define plyfrac_solver_run_h

#include <plyfrac/solver/explicit_solver.h>
#include <plyfrac/solver/static_solver.h>

namespace plyfrac
{
  namespace solver
  {
    /// What a run did: the figures of the driver that Solver/Type chose.
    struct RunSummary
    {
      SolverType      type = SolverType::static_implicit;
      ExplicitSummary explicit_run;
      StaticSummary   static_run;
    };

    /**
     * The run dispatch: advance @p model (set up) with the driver of its
     * Solver/Type, explicit dynamics (run_explicit()) or quasi-static load
     * stepping (run_static()), reporting every step to @p observer. A new
     * solver is one driver file and one case here (doc/architecture.md).
     * With @p restart the run continues from a checkpoint.
     */
    template <int dim>
    RunSummary
    run(SolidModel<dim>   &model,
        StepObserver<dim> &observer,
        RestartData       *restart = nullptr);
  } // namespace solver
} // namespace plyfrac

#endif
