#ifndef plyfrac_solver_load_point_control_h
#define plyfrac_solver_load_point_control_h

#include <plyfrac/solver/solid_model.h>

namespace plyfrac
{
  namespace solver
  {
    /**
     * Displacement control of the loads in explicit dynamics
     * (Solver/Explicit/Quasi-static/Load point displacement). The load
     * point is c . u with c = G / |G|, G = f_ext(T) - f_ext(0) the loads'
     * change over the load factor range [0, T] (the static solver's load
     * point: for a uniform patch load the mean displacement of its faces
     * along the load, mm). Its path delta(t) (mm) rises with a velocity
     * that grows linearly over the ramp time and is constant after it.
     *
     * At every step the load factor lambda enters the force as f_ext(0) +
     * lambda g, g = G / T; the central-difference update u_{n+1} = u_n + dt
     * v_{n-1/2} + dt^2 M^{-1} (f - f_int) is linear in lambda, so
     * c . u_{n+1} = delta(t_{n+1}) gives lambda in closed form.
     */
    template <int dim>
    class LoadPointControl
    {
    public:
      LoadPointControl(SolidModel<dim>        &model,
                       const SolverParameters &parameters);

      bool
      active() const
      {
        return target != 0.;
      }

      /// Load vectors and the load point's response M^{-1} g to the
      /// current mesh and masses @p M (t); call again after refinement.
      void
      setup(const VectorType &M, const double load_factor_range);

      /// Prescribed load point displacement at time @p t (mm).
      double
      path(const double t) const;

      /**
       * Choose the load factor for the step to @p t_next: on entry @p a is
       * the acceleration (mm/s^2) with f_ext(0) only, @p f_ext = f_ext(0),
       * @p residual = f_int + f_damp - f_ext; on exit the loads lambda g
       * are added to all three.
       */
      void
      apply(const double      t_next,
            const double      dt,
            const VectorType &u,
            const VectorType &v,
            VectorType       &a,
            VectorType       &f_ext,
            VectorType       &residual);

      /// The load factor of the last step (the histories' argument t).
      double
      load_factor() const
      {
        return lambda;
      }

      /// A restart: the load factor of the checkpoint's last step.
      void
      restore_load_factor(const double load_factor)
      {
        lambda = load_factor;
      }

      /// The load point's displacement c . u (mm).
      double
      displacement(const VectorType &u) const;

    private:
      SolidModel<dim> &model;
      const double     target;
      const double     ramp_time;
      const double     end_time;
      /// Unit load point vector c, loads per unit load factor g and the
      /// acceleration response M^{-1} g on free DoFs.
      VectorType c, g, response;
      /// c . M^{-1} g (1/t/mm ... per unit load factor).
      double c_response = 0.;
      double lambda     = 0.;
    };
  } // namespace solver
} // namespace plyfrac

#endif
