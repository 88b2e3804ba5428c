#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/increment_control.h>
#include <plyfrac/solver/newton.h>
#include <plyfrac/solver/path_following.h>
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
    run_static(SolidModel<dim>   &model,
               StepObserver<dim> &observer,
               RestartData       *restart)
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

      // Which increments follow the path, and how (PathFollowing).
      PathFollowing<dim> path(model, prm);
      const bool         load_point              = path.load_point_control();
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
        r.pinned_reactions  = model.pinned_reactions(newton.residual);
        r.newton_iterations = counters.iterations;
        r.linear_iterations = counters.linear_iterations;
        r.progress          = double(step) / prm.load_steps;
        if (load_point)
          {
            r.has_load_point          = true;
            r.load_point_displacement = path.load_point_displacement(u);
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

      // The vectors and scalars of a checkpoint, in this order.
      std::vector<VectorType *> saved = {&u, &f_ext_old, &f_int_old};
      for (VectorType *x : path.state_vectors())
        saved.push_back(x);
      const auto record_state = [&](StateRecord &r, const unsigned int step) {
        r.set_text("solver", "static");
        r.set("step", step);
        r.set("t", t_done);
        r.set("work", {W_ext, W_int});
        r.set("increments", increments.state());
        r.set("path", path.state());
        r.set("summary",
              {double(summary.newton_iterations),
               double(summary.linear_iterations),
               double(summary.increments),
               double(summary.refinements),
               summary.max_stabilisation_ratio});
      };
      unsigned int first_step = 1;
      if (restart)
        {
          const StateRecord &r = restart->state;
          if (r.get_text("solver") != "static")
            throw RunError("the checkpoint was written by an explicit run; "
                           "it cannot resume a static one");
          for (unsigned int i = 0; i < saved.size(); ++i)
            if (saved[i]->size() == restart->vectors.at(i).size())
              *saved[i] = restart->vectors.at(i);
          u.zero_out_ghost_values();
          first_step = r.get_unsigned("step") + 1;
          t_done     = r.get("t");
          W_ext      = r.get_vector("work").at(0);
          W_int      = r.get_vector("work").at(1);
          increments.restore(r.get_vector("increments"));
          path.restore(r.get_vector("path"));
          const std::vector<double> s     = r.get_vector("summary");
          summary.newton_iterations       = s.at(0);
          summary.linear_iterations       = s.at(1);
          summary.increments              = s.at(2);
          summary.refinements             = s.at(3);
          summary.max_stabilisation_ratio = s.at(4);
          summary.steps                   = first_step - 1;
          observer.message("Resumed from the checkpoint of load step " +
                           std::to_string(first_step - 1) +
                           " (t = " + Utilities::to_string(t_done) + ")");
        }
      // The initial state (after the input checks above).
      else if (observer.wants_report(0, 0., false))
        {
          newton.evaluate_residual(0.);
          full_report(0, 0., false, NewtonCounters());
        }

      for (unsigned int step = first_step; step <= prm.load_steps; ++step)
        {
          const double   t_step = prm.end_time * step / prm.load_steps;
          double         t      = t_done;
          NewtonCounters counters;
          increments.start_step();
          unsigned int increments_in_step = 0;
          while (path.step_unfinished(step, t_done, t_step))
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
              const bool following = path.plan_increment(u, step);
              // The step's Dirichlet increment enters through the first
              // Newton iteration (solve_load_controlled()).
              lift = u;
              model.apply_dirichlet_values(t, lift);
              lift -= u;
              model.hanging_constraints.distribute(lift);

              counters = NewtonCounters();
              try
                {
                  if (following)
                    {
                      const auto outcome = path.solve_increment(newton,
                                                                step,
                                                                t_done,
                                                                t_step,
                                                                increment_size,
                                                                t,
                                                                counters);
                      if (outcome == PathFollowing<dim>::Outcome::collapsed)
                        break;
                      if (outcome == PathFollowing<dim>::Outcome::redo)
                        continue;
                      if (outcome == PathFollowing<dim>::Outcome::to_step_end)
                        {
                          t    = t_step;
                          lift = u;
                          model.apply_dirichlet_values(t, lift);
                          lift -= u;
                          model.hanging_constraints.distribute(lift);
                          counters = NewtonCounters();
                          newton.solve_load_controlled(step, t, lift, counters);
                        }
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
              // Failed faces closing into contact or opening within the
              // increment: redo it in halves, so that the trapezoidal work
              // of the step spans little of the kink.
              if (!following && prm.contact_substeps > 1 &&
                  model.interface_contact_changes() > 0 &&
                  increments.refine(prm.contact_substeps))
                {
                  newton.undo_increment();
                  if (debug_newton)
                    std::cerr << "contact state changes: the increment is "
                                 "redone in halves"
                              << std::endl;
                  continue;
                }
              model.commit_material_state();
              model.insert_cracks();
              path.accept(u);
              summary.max_stabilisation_ratio =
                std::max(summary.max_stabilisation_ratio,
                         newton.stabilisation_ratio());
              summary.newton_iterations += counters.iterations;
              summary.linear_iterations += counters.linear_iterations;
              ++summary.increments;
              t_done = t;
              increments.converged(counters.iterations);
              add_increment_work();
              // Increments of path following inside the step (a snap-back
              // lies between two nominal steps) go to the statistics too.
              if (following && path.step_unfinished(step, t_done, t_step))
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
          if (path.has_collapsed())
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
          observer.after_step(step_report(step, t, counters));
          if (observer.wants_report(step, t, last))
            full_report(step, t, last, counters);

          // Split cells ahead of cracks; the history and u move along.
          if (!last && model.refine_ahead_of_cracks(step, {&u}))
            {
              u.zero_out_ghost_values();
              newton.reinit();
              for (VectorType *x : {&v, &lift, &f_ext_old, &f_int_old})
                model.initialize_vector(*x);
              path.setup();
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
          // A checkpoint of the state at the end of this load step.
          if (!last && observer.checkpoint_due(step, t_done))
            {
              const std::string file = observer.begin_checkpoint();
              model.save_checkpoint(
                file,
                std::vector<const VectorType *>(saved.begin(), saved.end()));
              StateRecord state;
              record_state(state, step);
              if (observer.finish_checkpoint(state))
                throw RunStopped();
            }
        }
      summary.cutbacks              = increments.n_cutbacks();
      summary.wall_seconds_assembly = newton.assembly_seconds();
      summary.wall_seconds_linear   = newton.linear_seconds();
      {
        const auto &a              = model.tangent_assembly_time();
        summary.tangent_assemblies = a.assemblies;
        if (a.assemblies > 0)
          {
            summary.us_per_assembly = 1e6 * a.total_seconds / a.assemblies;
            if (a.cells > 0)
              summary.us_per_cell =
                1e6 * a.bulk_seconds / (double(a.assemblies) * a.cells);
            if (a.faces > 0)
              summary.us_per_face =
                1e6 * a.face_seconds / (double(a.assemblies) * a.faces);
          }
      }
      if (const DirectFactorisation *direct = newton.direct_factorisation())
        {
          summary.symbolic_factorisations   = direct->n_symbolic();
          summary.numeric_factorisations    = direct->n_numeric();
          summary.reused_factorisations     = direct->n_reused();
          summary.preconditioned_solves     = direct->preconditioned_solves;
          summary.preconditioned_iterations = direct->preconditioned_iterations;
          summary.wall_seconds_symbolic     = direct->symbolic_seconds;
          summary.wall_seconds_numeric      = direct->numeric_seconds;
          summary.wall_seconds_direct_solves = direct->solve_seconds;
        }
      model.set_formulation(discretization::Formulation());
      return summary;
    }



    template StaticSummary
    run_static<2>(SolidModel<2> &, StepObserver<2> &, RestartData *);
    template StaticSummary
    run_static<3>(SolidModel<3> &, StepObserver<3> &, RestartData *);
  } // namespace solver
} // namespace plyfrac
