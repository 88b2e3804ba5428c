#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/path_following.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;



    template <int dim>
    PathFollowing<dim>::PathFollowing(SolidModel<dim>        &model,
                                      const SolverParameters &parameters)
        : model(model)
        , prm(parameters)
        , load_point(parameters.load_point_control)
        , control_total(parameters.load_point_displacement)
        , nominal(parameters.end_time / parameters.load_steps)
        , opening_per_step(parameters.opening_increment)
    {
      if (prm.path_following)
        {
          first_loading =
            model.parameters.loading.first_loading_steps(prm.end_time,
                                                         prm.load_steps);
          segment_start.resize(prm.load_steps, 0.);
          for (unsigned int k = 1; k < prm.load_steps; ++k)
            segment_start[k] = first_loading[k - 1] && first_loading[k]
                                 ? segment_start[k - 1]
                                 : k * nominal;
        }
      setup();
    }



    template <int dim>
    void
    PathFollowing<dim>::setup()
    {
      model.initialize_vector(load_point_vector);
      model.initialize_vector(opening);
      have_last_accepted = false;
      if (!load_point)
        return;
      // The last accepted state, for the first zone increment (load point
      // control only).
      model.initialize_vector(last_accepted);
      model.initialize_vector(last_increment);
      VectorType f_start;
      model.initialize_vector(f_start);
      model.external_force(prm.end_time, load_point_vector);
      model.external_force(0., f_start);
      load_point_vector -= f_start;
      const double total =
        (model.applied_load(prm.end_time) - model.applied_load(0.)).norm();
      if (!(total > 0.))
        throw InputError("Solver/Static",
                         "Path following",
                         "'load point' needs a load (subsection Loads) "
                         "that changes with t");
      load_point_vector /= total;
      opening = load_point_vector;
    }



    template <int dim>
    bool
    PathFollowing<dim>::step_unfinished(const unsigned int step,
                                        const double       t_done,
                                        const double       t_step) const
    {
      if (load_point)
        {
          const double control_step = control_total * step / prm.load_steps;
          return (control_step - control_done) * control_total >
                 1e-9 * control_total * control_total / prm.load_steps;
        }
      return t_done < t_step - 1e-12 * prm.end_time;
    }



    template <int dim>
    double
    PathFollowing<dim>::first_zone_opening(const double scale) const
    {
      // The zone's opening grows at least as fast against the load point
      // once it softens as it did along the last (stiffer) increment, so
      // this rate times one nominal step does not throw the load point
      // past its step.
      const double moved = std::abs(load_point_vector * last_increment);
      if (have_last_accepted && moved > 0.)
        {
          const double rate = std::abs(opening * last_increment) / moved;
          const double estimate =
            rate * std::abs(control_total) / prm.load_steps;
          if (estimate > 0.)
            return estimate;
        }
      return scale / 20.;
    }



    template <int dim>
    bool
    PathFollowing<dim>::plan_increment(const VectorType  &u,
                                       const unsigned int step)
    {
      zone = false;
      if (load_point)
        {
          // The process zone: softening interface points, else crack bands
          // (scale: their mean strain along the plastic flow).
          double scale = 0.;
          zone         = model.process_zone_opening(u, opening, &scale) > 0.;
          if (!zone && model.process_zone_strain(opening) > 0.)
            {
              zone  = true;
              scale = std::abs(opening * u);
            }
          if (zone && !(opening_per_step > 0.))
            opening_per_step = first_zone_opening(scale);
          // The cap (a twentieth of the zone's scale per increment) keeps
          // an increment from moving the load point far past its step when
          // the zone first opens (issue 24: with a cap of one whole scale
          // an ENF peaked 9 % high and repeated states).
          if (zone && prm.opening_increment == 0.)
            opening_per_step =
              std::clamp(opening_per_step, scale / 200., scale / 20.);
          return true;
        }
      double softening_range = 0.;
      if (prm.path_following && step >= 1 && step <= first_loading.size() &&
          first_loading[step - 1] &&
          model.process_zone_opening(u, opening, &softening_range) > 0.)
        {
          if (!(opening_per_step > 0.))
            opening_per_step = softening_range / 20.;
          if (prm.opening_increment == 0.)
            opening_per_step = std::clamp(opening_per_step,
                                          softening_range / 200.,
                                          softening_range / 5.);
          if (prm.newton_log)
            std::cerr << "crack opening: zone softening range "
                      << softening_range << " mm, opening per step "
                      << opening_per_step << " mm" << std::endl;
          return opening_per_step > 0.;
        }
      return false;
    }



    template <int dim>
    double
    PathFollowing<dim>::bordered_increment(NewtonSolver<dim> &newton,
                                           const unsigned int step,
                                           const double       t_done,
                                           const double       d_opening,
                                           NewtonCounters    &counters)
    {
      const double target = opening * newton.u_old + d_opening;
      const double t      = newton.solve_bordered(
        step, t_done, nominal, opening, target, load_point, counters);
      if (t < 0. && load_point)
        collapsed = true;
      else if (t < 0.)
        throw RunError("path following at load step " + std::to_string(step) +
                       " unloaded past the initial state (t < 0)");
      else if (!load_point && step >= 1 && step <= segment_start.size() &&
               t < segment_start[step - 1] - 1e-9 * nominal)
        throw RunError("path following at load step " + std::to_string(step) +
                       " unloaded past the start of its first loading (t = " +
                       std::to_string(t) + " s < " +
                       std::to_string(segment_start[step - 1]) + " s)");
      return t;
    }



    template <int dim>
    typename PathFollowing<dim>::Outcome
    PathFollowing<dim>::solve_increment(NewtonSolver<dim> &newton,
                                        const unsigned int step,
                                        const double       t_done,
                                        const double       t_step,
                                        const double       increment_size,
                                        double            &t,
                                        NewtonCounters    &counters)
    {
      const VectorType &u = newton.u;
      if (load_point)
        {
          // The zone's growth, or the load point's, not past the end of
          // the step.
          const double control_step = control_total * step / prm.load_steps;
          double       d = opening_per_step * increment_size / nominal;
          if (!zone)
            {
              opening = load_point_vector;
              d = control_total / prm.load_steps * increment_size / nominal;
              if (std::abs(d) > std::abs(control_step - control_done))
                d = control_step - control_done;
            }
          t = bordered_increment(newton, step, t_done, d, counters);
          if (collapsed)
            {
              newton.u = newton.u_old;
              model.reset_material_state();
              t = t_done;
              return Outcome::collapsed;
            }
          // A zone increment that throws the load point far beyond its
          // nominal step has lost the path (the zone's opening no longer
          // measures the softening): never accepted, cut back like a failed
          // Newton.
          const double moved = std::abs(load_point_vector * u - control_done);
          const double nominal_move = std::abs(control_total) / prm.load_steps;
          if (zone && moved > 50. * nominal_move)
            throw RunError("path following at load step " +
                           std::to_string(step) +
                           ": the process zone's increment moved the load "
                           "point by " +
                           std::to_string(moved) +
                           " mm, more than 50 times "
                           "its nominal step of " +
                           std::to_string(nominal_move) +
                           " mm; use more Solver/Static/Load steps");
          // Aim the next zone increment at about one nominal step of the
          // load point.
          if (zone && moved > 0.)
            opening_per_step =
              std::clamp(d * std::abs(control_total) / prm.load_steps / moved,
                         0.5 * opening_per_step,
                         2. * opening_per_step);
          if (prm.newton_log)
            std::cerr << "load point: zone " << zone << " d " << d << " moved "
                      << moved << " next " << opening_per_step << " size "
                      << increment_size / nominal << std::endl;
          return Outcome::converged;
        }

      const double d_opening = opening_per_step * increment_size / nominal;
      // At a turn of the history at the step's end the bordered Newton
      // sees the loads continue straight past it; a state past the turn
      // is not taken: the turn is reached load controlled instead (the
      // crack is stable up to it, since it needed more load to open by d).
      const bool turn_at_end =
        step < first_loading.size() && !first_loading[step];
      if (turn_at_end)
        model.continue_histories_after(t_step);
      try
        {
          t = bordered_increment(newton, step, t_done, d_opening, counters);
        }
      catch (...)
        {
          model.continue_histories_after(
            std::numeric_limits<double>::infinity());
          throw;
        }
      model.continue_histories_after(std::numeric_limits<double>::infinity());
      if (turn_at_end && t > t_step + 1e-9 * nominal)
        {
          newton.u = newton.u_old;
          model.reset_material_state();
          return Outcome::to_step_end;
        }
      if (t > t_step + 0.25 * nominal && overshoots < 3)
        {
          // Far past the end of the step: redo the increment with the
          // opening scaled to land near t_step. A smaller overshoot ends the
          // step there.
          newton.u = newton.u_old;
          model.reset_material_state();
          opening_per_step *=
            std::max(0.05, 0.98 * (t_step - t_done) / (t - t_done));
          ++overshoots;
          return Outcome::redo;
        }
      // Aim the next increment at about one load increment of t where the
      // path is stable.
      if (t > t_done)
        opening_per_step = std::clamp(d_opening * nominal / (t - t_done),
                                      0.5 * opening_per_step,
                                      2. * opening_per_step);
      else if (prm.target_newton_iterations > 0)
        // A snap-back: longer increments while Newton converges fast.
        opening_per_step *= std::clamp(double(prm.target_newton_iterations) /
                                         std::max(counters.iterations, 1u),
                                       0.5,
                                       2.);
      if (prm.newton_log)
        std::cerr << "crack opening: d " << d_opening << " t " << t_done
                  << " -> " << t << " Newton " << counters.iterations
                  << " next " << opening_per_step << std::endl;
      return Outcome::converged;
    }



    template <int dim>
    void
    PathFollowing<dim>::accept(const VectorType &u)
    {
      overshoots = 0;
      if (!load_point)
        return;
      control_done = load_point_vector * u;
      if (have_last_accepted)
        {
          last_increment = u;
          last_increment -= last_accepted;
        }
      last_accepted      = u;
      have_last_accepted = true;
    }



    template class PathFollowing<2>;
    template class PathFollowing<3>;
  } // namespace solver
} // namespace plyfrac
