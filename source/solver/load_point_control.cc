#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/load_point_control.h>

namespace plyfrac
{
  namespace solver
  {
    template <int dim>
    LoadPointControl<dim>::LoadPointControl(SolidModel<dim>        &model,
                                            const SolverParameters &parameters)
        : model(model)
        , target(parameters.explicit_load_point_displacement)
        , ramp_time(parameters.load_point_ramp_time)
        , end_time(parameters.end_time)
    {}



    template <int dim>
    void
    LoadPointControl<dim>::setup(const VectorType &M,
                                 const double      load_factor_range)
    {
      if (!active())
        return;
      VectorType f_start;
      model.initialize_vector(f_start);
      model.initialize_vector(g);
      model.external_force(load_factor_range, g);
      model.external_force(0., f_start);
      g -= f_start;
      const double total =
        (model.applied_load(load_factor_range) - model.applied_load(0.)).norm();
      if (!(total > 0.))
        throw InputError("Solver/Explicit/Quasi-static",
                         "Load point displacement",
                         "needs a load (subsection Loads) that changes with "
                         "t");
      c = g;
      c /= total;
      g /= load_factor_range;
      // Prescribed DoFs do not move with the loads.
      model.zero_dirichlet(c);
      response = g;
      for (unsigned int k = 0; k < response.locally_owned_size(); ++k)
        response.local_element(k) = model.is_dirichlet_local(k)
                                      ? 0.
                                      : g.local_element(k) / M.local_element(k);
      model.hanging_constraints.distribute(response);
      c_response = c * response;
      if (!(c_response > 0.))
        throw InputError("Solver/Explicit/Quasi-static",
                         "Load point displacement",
                         "the loads act on prescribed DoFs only: their "
                         "load point cannot be driven");
    }



    template <int dim>
    double
    LoadPointControl<dim>::path(const double t) const
    {
      // Velocity rising linearly over the ramp, then constant; the path
      // reaches the target at End time.
      const double length = end_time - 0.5 * ramp_time;
      const double s =
        t < ramp_time ? 0.5 * t * t / ramp_time : t - 0.5 * ramp_time;
      return target * s / length;
    }



    template <int dim>
    void
    LoadPointControl<dim>::apply(const double      t_next,
                                 const double      dt,
                                 const VectorType &u,
                                 const VectorType &v,
                                 VectorType       &a,
                                 VectorType       &f_ext,
                                 VectorType       &residual)
    {
      const double predicted = c * u + dt * (c * v) + dt * dt * (c * a);
      lambda = (path(t_next) - predicted) / (dt * dt * c_response);
      a.add(lambda, response);
      f_ext.add(lambda, g);
      residual.add(-lambda, g);
    }



    template <int dim>
    double
    LoadPointControl<dim>::displacement(const VectorType &u) const
    {
      return c * u;
    }



    template class LoadPointControl<2>;
    template class LoadPointControl<3>;
  } // namespace solver
} // namespace plyfrac
