#include <plyfrac/solver/run.h>

namespace plyfrac
{
  namespace solver
  {
    template <int dim>
    RunSummary
    run(SolidModel<dim>   &model,
        StepObserver<dim> &observer,
        RestartData       *restart)
    {
      RunSummary summary;
      summary.type = model.parameters.solver.type;
      switch (summary.type)
        {
          case SolverType::explicit_dynamics:
            summary.explicit_run = run_explicit(model, observer, restart);
            break;
          case SolverType::static_implicit:
            summary.static_run = run_static(model, observer, restart);
            break;
        }
      return summary;
    }



    template RunSummary
    run<2>(SolidModel<2> &, StepObserver<2> &, RestartData *);
    template RunSummary
    run<3>(SolidModel<3> &, StepObserver<3> &, RestartData *);
  } // namespace solver
} // namespace plyfrac
