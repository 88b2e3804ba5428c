#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/explicit_solver.h>

#include <deal.II/base/timer.h>

#include <cmath>
#include <sstream>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      /// Sum of a_i b_i w_i over owned DoFs that are not hanging-node
      /// constrained, over all ranks.
      template <int dim>
      double
      free_dot(const SolidModel<dim> &model,
               const VectorType      &a,
               const VectorType      &b,
               const VectorType      *weight = nullptr)
      {
        double sum = 0.;
        for (const auto i : model.space->locally_owned_dofs)
          if (!model.hanging_constraints.is_constrained(i))
            sum += a(i) * b(i) * (weight ? (*weight)(i) : 1.);
        return Utilities::MPI::sum(sum, model.comm);
      }

      /// Same, only over Dirichlet DoFs.
      template <int dim>
      double
      dirichlet_dot(const SolidModel<dim> &model,
                    const VectorType      &a,
                    const VectorType      &b)
      {
        double sum = 0.;
        for (const auto i : model.space->locally_owned_dofs)
          if (model.is_dirichlet(i))
            sum += a(i) * b(i);
        return Utilities::MPI::sum(sum, model.comm);
      }
    } // namespace



    template <int dim>
    double
    estimate_critical_time_step(const SolidModel<dim> &model,
                                const unsigned int     power_iterations)
    {
      // The Rayleigh quotient of the power iteration approaches lambda_max
      // from below; 1.1 lambda covers its under-estimate after a few dozen
      // iterations (checked against a converged iteration in the tests).
      const double lambda =
        1.1 * model.max_eigenvalue_estimate(power_iterations);
      const double omega = std::sqrt(lambda);
      const double xi    = 0.5 * model.parameters.solver.rayleigh_beta * omega;
      return 2. / omega * (std::sqrt(1. + xi * xi) - xi);
    }



    template <int dim>
    ExplicitSummary
    run_explicit(SolidModel<dim> &model, StepObserver<dim> &observer)
    {
      const SolverParameters &prm = model.parameters.solver;
      ExplicitSummary         summary;
      summary.estimated_critical_time_step =
        estimate_critical_time_step(model, prm.power_iterations);
      double dt = prm.time_step > 0.
                    ? prm.time_step
                    : prm.safety_factor * summary.estimated_critical_time_step;
      if (prm.time_step > summary.estimated_critical_time_step)
        {
          std::ostringstream s;
          s << "Warning: the time step " << prm.time_step
            << " s exceeds the estimated stable step "
            << summary.estimated_critical_time_step << " s";
          observer.message(s.str());
        }
      summary.time_step = dt;
      const unsigned int n_steps =
        std::max<unsigned int>(1, std::ceil(prm.end_time / dt - 1e-9));
      dt                = prm.end_time / n_steps;
      summary.time_step = dt;

      const VectorType &M = model.lumped_mass();
      VectorType u, u_old, v, a, f_int, f_int_old, f_ext, f_ext_old, f_damp,
        residual, du, v_full, kv;
      for (VectorType *x : {&u,
                            &u_old,
                            &v,
                            &a,
                            &f_int,
                            &f_int_old,
                            &f_ext,
                            &f_ext_old,
                            &f_damp,
                            &residual,
                            &du,
                            &v_full,
                            &kv})
        model.initialize_vector(*x);

      // Initial state: at rest, Dirichlet values of t = 0.
      double t = 0.;
      model.apply_dirichlet_values(t, u);
      model.hanging_constraints.distribute(u);

      auto compute_forces = [&](const double time) {
        u.update_ghost_values();
        model.internal_force(u, f_int);
        model.external_force(time, f_ext);
      };
      // Acceleration on free DoFs; Dirichlet DoFs follow their prescribed
      // motion (a from the second difference is not needed for the balance,
      // their reaction enters through the residual).
      auto compute_acceleration = [&]() {
        for (const auto i : model.space->locally_owned_dofs)
          residual(i) = f_int(i) + f_damp(i) - f_ext(i);
        for (const auto i : model.space->locally_owned_dofs)
          a(i) = model.is_dirichlet(i) ? 0. : -residual(i) / M(i);
        model.hanging_constraints.distribute(a);
      };

      compute_forces(t);
      f_damp = 0.;
      compute_acceleration();

      double E_int = 0., W_ext = 0., W_damp = 0.;
      double max_energy = 0., max_energy_seen = 0.;
      auto   make_report = [&](const unsigned int step, const bool last) {
        StepReport<dim> r;
        r.step      = step;
        r.time      = t;
        r.time_step = dt;
        // Full-step velocity v_n = v_{n-1/2} + dt/2 a_n.
        v_full = v;
        v_full.add(0.5 * dt, a);
        model.zero_dirichlet(v_full);
        for (const auto i : model.space->locally_owned_dofs)
          if (model.is_dirichlet(i))
            v_full(i) = v(i);
        r.kinetic_energy  = 0.5 * free_dot(model, v_full, v_full, &M);
        r.internal_energy = E_int;
        r.external_work   = W_ext;
        r.damping_work    = W_damp;
        r.progress        = t / prm.end_time;
        r.last            = last;
        return r;
      };

      auto full_report = [&](StepReport<dim> &r) {
        r.applied_load = model.applied_load(t);
        r.reactions    = model.reactions(residual);
        u.update_ghost_values();
        r.probes = model.probe_values(u);
        v_full.update_ghost_values();
        observer.report(model, r, u, v_full);
        v_full.zero_out_ghost_values();
      };

      {
        StepReport<dim> r0 = make_report(0, false);
        if (observer.wants_report(0, t, false))
          full_report(r0);
      }

      Timer timer;
      timer.start();
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          const double t_new = step * dt;
          u.zero_out_ghost_values();
          u_old     = u;
          f_int_old = f_int;
          f_ext_old = f_ext;
          // Half-step velocity and new displacement.
          v.add(dt, a);
          u.add(dt, v);
          model.apply_dirichlet_values(t_new, u);
          for (const auto i : model.space->locally_owned_dofs)
            if (model.is_dirichlet(i))
              v(i) = (u(i) - u_old(i)) / dt;
          model.hanging_constraints.distribute(u);
          model.hanging_constraints.distribute(v);
          t = t_new;

          compute_forces(t);
          // Damping force from the half-step velocity.
          f_damp = 0.;
          if (prm.rayleigh_alpha > 0. || prm.rayleigh_beta > 0.)
            {
              for (const auto i : model.space->locally_owned_dofs)
                f_damp(i) = prm.rayleigh_alpha * M(i) * v(i);
              if (prm.rayleigh_beta > 0.)
                {
                  v.update_ghost_values();
                  model.internal_force(v, kv);
                  v.zero_out_ghost_values();
                  f_damp.add(prm.rayleigh_beta, kv);
                }
            }
          compute_acceleration();

          // Energy increments (trapezoidal); the supports' work enters
          // through the residual on Dirichlet DoFs.
          du = u;
          du -= u_old;
          E_int +=
            0.5 * (free_dot(model, du, f_int) + free_dot(model, du, f_int_old));
          W_ext +=
            0.5 * (free_dot(model, du, f_ext) + free_dot(model, du, f_ext_old));
          W_ext += dirichlet_dot(model, du, residual);
          W_damp += free_dot(model, du, f_damp);

          const bool      last       = (step == n_steps);
          StepReport<dim> r          = make_report(step, last);
          const double    mechanical = r.kinetic_energy + r.internal_energy;
          max_energy = std::max(max_energy, std::abs(W_ext) + 1e-300);
          if (!std::isfinite(mechanical) ||
              (step > 10 &&
               mechanical > prm.energy_growth_limit * max_energy + 1e-300 &&
               mechanical > 1e-12))
            {
              std::ostringstream s;
              s << "explicit time integration became unstable at step " << step
                << " (t = " << t << " s): the kinetic plus internal "
                << "energy " << mechanical << " mJ exceeds "
                << prm.energy_growth_limit << " times the work put in ("
                << max_energy << " mJ). The time step " << dt
                << " s is larger than the stable step (estimated "
                << summary.estimated_critical_time_step
                << " s by power iteration): lower Solver/Explicit/Safety "
                   "factor or Solver/Explicit/Time step. Nothing of this "
                   "step was written.";
              throw RunError(s.str());
            }
          max_energy_seen    = std::max({max_energy_seen,
                                         r.kinetic_energy,
                                         r.internal_energy,
                                         std::abs(W_ext),
                                         1e-300});
          const double scale = max_energy_seen;
          summary.max_relative_energy_error =
            std::max(summary.max_relative_energy_error,
                     r.energy_error() / scale);
          observer.after_step(r);
          if (observer.wants_report(step, t, last))
            {
              const CellFields fields = model.cell_fields(u);
              if (fields.max_rotation > prm.rotation_warning)
                observer.message("Warning: a cell rotates by " +
                                 std::to_string(fields.max_rotation) +
                                 " degrees at t = " + std::to_string(t) +
                                 " s; plyfrac's kinematics are small-strain");
              full_report(r);
            }
        }
      timer.stop();
      summary.steps                 = n_steps;
      summary.final_time            = t;
      summary.wall_seconds_stepping = timer.wall_time();
      return summary;
    }



    template ExplicitSummary
    run_explicit<2>(SolidModel<2> &, StepObserver<2> &);
    template ExplicitSummary
    run_explicit<3>(SolidModel<3> &, StepObserver<3> &);
    template double
    estimate_critical_time_step<2>(const SolidModel<2> &, const unsigned int);
    template double
    estimate_critical_time_step<3>(const SolidModel<3> &, const unsigned int);
  } // namespace solver
} // namespace plyfrac
