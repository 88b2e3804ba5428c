#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/increment_control.h>
#include <plyfrac/solver/newton.h>
#include <plyfrac/solver/static_solver.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    template <int dim>
    StaticSummary
    run_static(SolidModel<dim> &model, StepObserver<dim> &observer)
    {
      const SolverParameters &prm = model.parameters.solver;
      StaticSummary           summary;
      summary.n_dofs = model.space->dof_handler.n_dofs();
      {
        discretization::Formulation formulation;
        formulation.hold_softening_branches = true;
        model.set_formulation(formulation);
      }
      NewtonSolver<dim> newton(model, prm);
      VectorType       &u   = newton.u;
      summary.linear_solver = newton.linear_solver_name();

      // The velocity of the reports (zero) and the Dirichlet increment.
      VectorType v, lift;
      double     W_ext = 0., W_int = 0.;
      VectorType f_ext_old, f_int_old;
      for (VectorType *x : {&v, &lift, &f_ext_old, &f_int_old})
        model.initialize_vector(*x);

      // Diagnostic: every residual and cut-back (Solver/Static/Newton log).
      const bool debug_newton = prm.newton_log;
      // Each nominal load step is reached by one or more increments
      // (IncrementControl).
      IncrementControl increments(prm.end_time / prm.load_steps,
                                  prm.max_cutbacks);
      const double     nominal = increments.nominal_step();
      double           t_done  = 0.;

      // Crack-opening path following (Solver/Static/Path following): c .
      // u is the mean opening of the process zone; an increment prescribes
      // its growth, opening_per_step per nominal load step (scaled with the
      // increment), and the load factor t is solved for.
      VectorType opening;
      double     opening_per_step = prm.opening_increment;
      // Load-point control (Path following = load point): the same
      // bordered Newton with c . u the load point's displacement, c =
      // (f_ext(T) - f_ext(0)) / |F(T) - F(0)| (the mean displacement of a
      // uniform patch load's faces along the load); each load step
      // advances it by a fixed amount.
      const bool   load_point    = prm.load_point_control;
      const double control_total = prm.load_point_displacement;
      double       control_done  = 0.;
      // Load-point control: the load fell to zero (the increment found no
      // state with a positive load factor): the structure has collapsed
      // and the run ends at the last converged state.
      bool       collapsed = false;
      VectorType load_point_vector;
      // Once a process zone exists (softening interface points or crack
      // bands in the plies), load-point control hands over to its opening,
      // as in crack-opening path following, so Newton follows the
      // snap-back of brittle fracture; the load steps still end where the
      // load point reaches its nominal displacement.
      // (Again after every refinement: the vectors follow the mesh.)
      const auto setup_load_point = [&]() {
        model.initialize_vector(load_point_vector);
        model.initialize_vector(opening);
        if (!load_point)
          return;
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
      };
      setup_load_point();
      // Increments in a row redone because they overshot the end of their
      // load step by more than a quarter step (after three, the overshoot
      // is accepted: near a snap-through the load factor may not respond
      // to the opening, and load control could not follow there).
      unsigned int overshoots = 0;

      // One increment of path following from the converged (u, t_done)
      // with the constraint opening . u = opening . u_old + d_opening.
      const auto path_increment = [&](const unsigned int step,
                                      const double       d_opening,
                                      NewtonCounters    &counters) {
        const double target = opening * newton.u_old + d_opening;
        const double t      = newton.solve_bordered(
          step, t_done, nominal, opening, target, load_point, counters);
        if (t < 0. && load_point)
          collapsed = true;
        else if (t < 0.)
          throw RunError("path following at load step " + std::to_string(step) +
                         " unloaded past the initial state (t < 0)");
        return t;
      };
      const unsigned int max_increments_per_step = 1000;

      // Report of the converged state (u, t) of load step @p step.
      auto step_report = [&](const unsigned int    step,
                             const double          t,
                             const NewtonCounters &counters) {
        StepReport<dim> r;
        r.step                = step;
        r.time                = t;
        r.internal_energy     = W_int;
        r.dissipated_energy   = model.dissipated_energy();
        r.tied_points         = model.n_tied_points();
        const auto interfaces = model.interface_statistics();
        r.delaminated_area    = interfaces.delaminated_area;
        r.damaged_area        = interfaces.damaged_area;
        r.opened_crack_area   = interfaces.opened_crack_area;
        if (model.has_material_history())
          r.cracked_area = model.cracked_area_by_ply();
        r.plastic_points    = newton.material_statistics.n_plastic;
        r.newton_residuals  = counters.residual_norms;
        r.external_work     = W_ext;
        r.applied_load      = model.applied_load(t);
        r.reactions         = model.reactions(newton.residual);
        r.newton_iterations = counters.iterations;
        r.linear_iterations = counters.linear_iterations;
        r.progress          = double(step) / prm.load_steps;
        if (load_point)
          {
            r.has_load_point          = true;
            r.load_point_displacement = load_point_vector * u;
          }
        return r;
      };

      // A report with the probes and the (ghosted) displacement.
      auto full_report = [&](const unsigned int    step,
                             const double          t,
                             const bool            last,
                             const NewtonCounters &counters) {
        StepReport<dim> r = step_report(step, t, counters);
        r.last            = last;
        u.update_ghost_values();
        r.probes = model.probe_values(u);
        observer.report(model, r, u, v);
        u.zero_out_ghost_values();
      };

      // Work of the loads and supports, and of the internal forces, over
      // the increment just converged (trapezoidal in the load).
      const auto add_increment_work = [&]() {
        VectorType increment(u);
        increment -= newton.u_old;
        W_ext += 0.5 * (increment * newton.f_ext + increment * f_ext_old);
        // Work of the reactions on prescribed displacements.
        double work = 0.;
        for (const auto &d : model.owned_dirichlet_dofs())
          work += 0.5 * increment.local_element(d.first) *
                  (newton.residual.local_element(d.first) +
                   f_int_old.local_element(d.first) -
                   f_ext_old.local_element(d.first));
        W_ext += Utilities::MPI::sum(work, model.comm);
        W_int += 0.5 * (increment * newton.f_int + increment * f_int_old);
        f_ext_old = newton.f_ext;
        f_int_old = newton.f_int;
      };

      // The initial state (after the input checks above).
      if (observer.wants_report(0, 0., false))
        {
          newton.evaluate_residual(0.);
          full_report(0, 0., false, NewtonCounters());
        }

      for (unsigned int step = 1; step <= prm.load_steps; ++step)
        {
          const double   t_step = prm.end_time * step / prm.load_steps;
          double         t      = t_done;
          NewtonCounters counters;
          increments.start_step();
          unsigned int increments_in_step = 0;
          const double control_step = control_total * step / prm.load_steps;
          // The step ends at t_step, or with load-point control where the
          // load point reaches control_step.
          const auto step_unfinished = [&]() {
            if (load_point)
              return (control_step - control_done) * control_total >
                     1e-9 * control_total * control_total / prm.load_steps;
            return t_done < t_step - 1e-12 * prm.end_time;
          };
          while (step_unfinished())
            {
              const double increment_size = increments.size();
              t = std::min(t_done + increment_size, t_step);
              if (t_step - t < 1e-9 * nominal)
                t = t_step;
              newton.u_old = u;
              if (++increments_in_step > max_increments_per_step)
                throw RunError(
                  "path following did not reach the end of load step " +
                  std::to_string(step) + " in " +
                  std::to_string(max_increments_per_step) + " increments");
              bool   following       = false;
              double softening_range = 0.;
              bool   zone            = false;
              if (load_point)
                {
                  following = true;
                  // The process zone: softening interface points, else
                  // crack bands (scale: their mean strain along the
                  // plastic flow).
                  double scale = 0.;
                  zone = model.process_zone_opening(opening, &scale) > 0.;
                  if (!zone && model.process_zone_strain(opening) > 0.)
                    {
                      zone  = true;
                      scale = std::abs(opening * u);
                    }
                  if (zone && !(opening_per_step > 0.))
                    opening_per_step = scale / 20.;
                  if (zone && prm.opening_increment == 0.)
                    opening_per_step =
                      std::clamp(opening_per_step, scale / 200., scale);
                }
              else if (prm.path_following &&
                       model.process_zone_opening(opening, &softening_range) >
                         0.)
                {
                  // Automatic: a twentieth of the zone's softening range
                  // per nominal step to start with; adapted after each
                  // increment, within 1/200 and 1/5 of that range.
                  if (!(opening_per_step > 0.))
                    opening_per_step = softening_range / 20.;
                  if (prm.opening_increment == 0.)
                    opening_per_step = std::clamp(opening_per_step,
                                                  softening_range / 200.,
                                                  softening_range / 5.);
                  following = opening_per_step > 0.;
                }
              // The step's Dirichlet increment enters through the first
              // Newton iteration (solve_load_controlled()).
              lift = u;
              model.apply_dirichlet_values(t, lift);
              lift -= u;
              model.hanging_constraints.distribute(lift);

              counters = NewtonCounters();
              try
                {
                  if (load_point)
                    {
                      // The zone's growth, or the load point's, not past
                      // the end of the step.
                      double d = opening_per_step * increment_size / nominal;
                      if (!zone)
                        {
                          opening = load_point_vector;
                          d = control_total / prm.load_steps * increment_size /
                              nominal;
                          if (std::abs(d) >
                              std::abs(control_step - control_done))
                            d = control_step - control_done;
                        }
                      t = path_increment(step, d, counters);
                      if (collapsed)
                        {
                          u = newton.u_old;
                          model.reset_material_state();
                          t = t_done;
                          break;
                        }
                      // Aim the next zone increment at about one nominal
                      // step of the load point.
                      const double moved =
                        std::abs(load_point_vector * u - control_done);
                      // A zone increment that throws the load point far
                      // beyond its nominal step has lost the path (the
                      // zone's opening no longer measures the softening):
                      // never accepted, cut back like a failed Newton.
                      const double nominal_move =
                        std::abs(control_total) / prm.load_steps;
                      if (zone && moved > 50. * nominal_move)
                        throw RunError(
                          "path following at load step " +
                          std::to_string(step) +
                          ": the process zone's increment moved the load "
                          "point by " +
                          std::to_string(moved) +
                          " mm, more than 50 times "
                          "its nominal step of " +
                          std::to_string(nominal_move) +
                          " mm; use more Solver/Static/Load steps");
                      if (zone && moved > 0.)
                        opening_per_step =
                          std::clamp(d * std::abs(control_total) /
                                       prm.load_steps / moved,
                                     0.5 * opening_per_step,
                                     2. * opening_per_step);
                      if (debug_newton)
                        std::cerr << "load point: zone " << zone << " d " << d
                                  << " moved " << moved << " next "
                                  << opening_per_step << " size "
                                  << increment_size / nominal << std::endl;
                    }
                  else if (following)
                    {
                      const double d_opening =
                        opening_per_step * increment_size / nominal;
                      t = path_increment(step, d_opening, counters);
                      if (t > t_step + 0.25 * nominal && overshoots < 3)
                        {
                          // Far past the end of the step: redo the
                          // increment with the opening scaled to land near
                          // t_step. A smaller overshoot ends the step
                          // there (t_done >= t_step).
                          u = newton.u_old;
                          model.reset_material_state();
                          opening_per_step *=
                            std::max(0.05,
                                     0.98 * (t_step - t_done) / (t - t_done));
                          ++overshoots;
                          continue;
                        }
                      // Aim the next increment at about one load increment
                      // of t where the path is stable.
                      if (t > t_done)
                        opening_per_step =
                          std::clamp(d_opening * nominal / (t - t_done),
                                     0.5 * opening_per_step,
                                     2. * opening_per_step);
                    }
                  else
                    newton.solve_load_controlled(step, t, lift, counters);
                }
              catch (const RunError &e)
                {
                  newton.undo_increment();
                  if (debug_newton)
                    std::cerr << "cut-back: " << e.what() << std::endl;
                  increments.cut_back(e);
                  continue;
                }
              model.commit_material_state();
              model.insert_cracks();
              overshoots = 0;
              summary.max_stabilisation_ratio =
                std::max(summary.max_stabilisation_ratio,
                         newton.stabilisation_ratio());
              summary.newton_iterations += counters.iterations;
              summary.linear_iterations += counters.linear_iterations;
              ++summary.increments;
              if (load_point)
                control_done = load_point_vector * u;
              t_done = t;
              increments.converged(counters.iterations);
              add_increment_work();
              // Increments of path following inside the step (a snap-back
              // lies between two nominal steps) go to the statistics too.
              if (following && step_unfinished())
                {
                  StepReport<dim> r = step_report(step, t, counters);
                  r.increment       = increments_in_step;
                  u.update_ghost_values();
                  r.probes = model.probe_values(u);
                  u.zero_out_ghost_values();
                  observer.report_increment(model, r);
                }
            }
          summary.steps = step;
          if (collapsed)
            {
              newton.evaluate_residual(t_done);
              observer.message(
                "the load fell to zero at load step " + std::to_string(step) +
                ": the structure carries no load (collapse); the run ends "
                "at its last converged state");
              if (observer.wants_report(step, t_done, true))
                full_report(step, t_done, true, counters);
              break;
            }
          {
            const std::string warning = model.fe_failure_warning(t);
            if (!warning.empty())
              observer.message(warning);
          }

          const bool last = (step == prm.load_steps);
          if (observer.wants_report(step, t, last))
            full_report(step, t, last, counters);

          // Split cells ahead of cracks; the history and u move along.
          if (!last && model.refine_ahead_of_cracks(step, {&u}))
            {
              u.zero_out_ghost_values();
              newton.reinit();
              for (VectorType *x : {&v, &lift, &f_ext_old, &f_int_old})
                model.initialize_vector(*x);
              setup_load_point();
              newton.evaluate_residual(t);
              model.commit_material_state();
              model.insert_cracks();
              f_int_old = newton.f_int;
              f_ext_old = newton.f_ext;
              ++summary.refinements;
              summary.n_dofs = model.space->dof_handler.n_dofs();
              observer.message(
                "Refined ahead of cracks after load step " +
                std::to_string(step) + ": " +
                std::to_string(model.triangulation.n_global_active_cells()) +
                " cells");
            }
        }
      summary.cutbacks              = increments.n_cutbacks();
      summary.wall_seconds_assembly = newton.assembly_seconds();
      summary.wall_seconds_linear   = newton.linear_seconds();
      model.set_formulation(discretization::Formulation());
      return summary;
    }



    template StaticSummary
    run_static<2>(SolidModel<2> &, StepObserver<2> &);
    template StaticSummary
    run_static<3>(SolidModel<3> &, StepObserver<3> &);
  } // namespace solver
} // namespace plyfrac
