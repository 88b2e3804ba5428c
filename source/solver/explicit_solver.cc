#include <plyfrac/base/input_error.h>
#include <plyfrac/contact/surface_contact.h>
#include <plyfrac/solver/damping.h>
#include <plyfrac/solver/explicit_solver.h>
#include <plyfrac/solver/load_point_control.h>
#include <plyfrac/solver/stable_time_step.h>

#include <deal.II/base/timer.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <sstream>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    template <int dim>
    ExplicitSummary
    run_explicit(SolidModel<dim>   &model,
                 StepObserver<dim> &observer,
                 RestartData       *restart)
    {
      const StateRecord      *resumed = restart ? &restart->state : nullptr;
      const SolverParameters &prm     = model.parameters.solver;
      ExplicitSummary         summary;
      {
        discretization::Formulation formulation;
        formulation.secant_face_symmetry = true;
        formulation.objective_face_terms = true;
        model.set_formulation(formulation);
      }
      VectorType M = model.lumped_mass();
      M *= prm.mass_scaling;
      contact::SurfaceContact<dim> contact(model.contact_context());
      contact.reinit();
      // The stable step of the model alone: the contact part is added
      // again when opened DE faces join the search.
      double model_critical = 0.;
      if (resumed)
        {
          model_critical = resumed->get("model_critical");
          summary.estimated_critical_time_step =
            resumed->get("estimated_critical_time_step");
        }
      else
        summary.estimated_critical_time_step =
          estimate_critical_time_step(model, contact, M, model_critical);
      bool   opened_faces_changed = false;
      double dt                   = prm.time_step > 0.
                                      ? prm.time_step
                                      : prm.safety_factor * summary.estimated_critical_time_step;
      if (!resumed && prm.time_step > summary.estimated_critical_time_step &&
          !prm.allow_unstable_time_step)
        {
          std::ostringstream s;
          s << "the time step " << prm.time_step
            << " s exceeds the stable step estimated for this model, "
            << summary.estimated_critical_time_step
            << " s (power iteration on M^-1 K, contact included): lower it, "
               "set it to 0 (Safety factor times the estimate), or set "
               "Solver/Explicit/Allow unstable time step = true";
          throw InputError("Solver/Explicit", "Time step", s.str());
        }
      if (!resumed && prm.time_step > summary.estimated_critical_time_step)
        {
          std::ostringstream s;
          s << "Warning: the time step " << prm.time_step
            << " s exceeds the estimated stable step "
            << summary.estimated_critical_time_step << " s";
          observer.message(s.str());
        }
      summary.time_step = dt;
      unsigned int n_steps =
        std::max<unsigned int>(1, std::ceil(prm.end_time / dt - 1e-9));
      dt                      = prm.end_time / n_steps;
      summary.time_step       = dt;
      summary.first_time_step = dt;

      VectorType u, u_old, f_contact, f_contact_old, v, a, f_int, f_int_old,
        f_ext, f_ext_old, f_damp, residual, du, v_full;
      // Work vectors, re-created on every mesh change; u and v carry the
      // state and are transferred instead.
      const std::vector<VectorType *> work = {&u_old,
                                              &a,
                                              &f_int,
                                              &f_int_old,
                                              &f_ext,
                                              &f_ext_old,
                                              &f_damp,
                                              &residual,
                                              &du,
                                              &v_full,
                                              &f_contact,
                                              &f_contact_old};
      model.initialize_vector(u);
      model.initialize_vector(v);
      for (VectorType *x : work)
        model.initialize_vector(*x);
      // The vectors of a checkpoint, in this order.
      const std::vector<VectorType *> saved = {
        &u, &v, &a, &f_int, &f_ext, &f_contact, &contact.search_displacement()};
      if (restart)
        {
          for (unsigned int i = 0; i < saved.size(); ++i)
            *saved[i] = restart->vectors.at(i);
          contact.restore_state(*resumed);
        }

      ExplicitDamping<dim>  damping(model, prm, M);
      LoadPointControl<dim> control(model, prm);
      summary.load_point_control = control.active();

      // Initial state: at rest, Dirichlet values of t = 0.
      double t = 0.;
      model.apply_dirichlet_values(t, u);
      model.hanging_constraints.distribute(u);

      // Finite kinematics: a St Venant-Kirchhoff cell stretched by lambda
      // is about lambda^2 stiffer, its highest frequency lambda times
      // higher; the step estimated at the start is checked against that
      // bound every step (doc/theory/kinematics.md).
      // The stable step of the undeformed stiffness (contact and
      // refinement renew it), and, with an automatic step (Time step = 0),
      // a shorter stable step the stretch asks for (0: none).
      double     undeformed_critical = summary.estimated_critical_time_step;
      double     stretch_critical    = 0.;
      bool       stretch_adapted     = false;
      const auto check_stretched_time_step =
        [&](const double stretch, const unsigned int step, const double time) {
          const double stable = undeformed_critical / stretch;
          if (prm.allow_unstable_time_step)
            return;
          // Automatic step: shortened (renew_time_step() after this step)
          // before it reaches the bound; never lengthened again.
          if (prm.time_step == 0.)
            {
              if (dt > prm.safety_factor * stable * (1. + 1e-12))
                stretch_critical = stable;
              return;
            }
          if (!(dt > stable))
            return;
          std::ostringstream s;
          s << "explicit step " << step << " (t = " << time
            << " s): finite kinematics: a cell is stretched by " << stretch
            << " (its largest principal stretch), which raises the highest "
               "frequency about as much; the stable step is now about "
            << stable << " s, below the time step " << dt
            << " s. Lower Solver/Explicit/Time step (to about "
            << prm.safety_factor * stable
            << " s), or set it to 0: the automatic step follows the "
               "stretch. Nothing of this step was written.";
          throw RunError(s.str());
        };
      // Internal forces with the return map at every material point; the
      // history is committed every step (explicit: no iterations).
      unsigned int plastic_points = 0;
      // Inverted cells = erode: cells eroded so far and their elastic
      // energy at erosion (mJ).
      unsigned int eroded_cells  = 0;
      double       eroded_energy = 0.;
      auto compute_forces = [&](const double time, const unsigned int step) {
        u.update_ghost_values();
        const MaterialUpdateStatistics statistics =
          model.internal_force(u, f_int);
        if (statistics.n_eroded > 0)
          {
            eroded_cells += statistics.n_eroded;
            eroded_energy += statistics.eroded_energy;
            // The first erosions one by one, then every tenth.
            if (eroded_cells <= 10 ||
                eroded_cells / 10 != (eroded_cells - statistics.n_eroded) / 10)
              observer.message(
                "Eroded at explicit step " + std::to_string(step) +
                " (t = " + Utilities::to_string(time) +
                " s): " + std::to_string(statistics.n_eroded) +
                " inverted cell(s), the first " + statistics.first_erosion +
                "; " + std::to_string(eroded_cells) + " eroded so far");
          }
        if (statistics.n_failed > 0)
          {
            std::ostringstream s;
            s << "explicit step " << step << " (t = " << time
              << " s): " << statistics.n_failed
              << " material point(s) failed; the first: " << statistics.failure
              << ". Lower Solver/Explicit/Safety factor or Time step. "
                 "Nothing of this step was written.";
            throw RunError(s.str());
          }
        check_stretched_time_step(statistics.largest_stretch, step, time);
        model.commit_material_state();
        model.insert_cracks();
        if (contact.update_opened_faces())
          opened_faces_changed = true;
        plastic_points = statistics.n_plastic;
        model.external_force(control.active() ? 0. : time, f_ext);
        if (contact.active())
          {
            f_contact = 0.;
            contact.add(
              discretization::Evaluation::explicit_residual(u, dt, f_contact));
          }
      };
      unsigned int n_local = u.locally_owned_size();
      const auto  &weight  = model.energy_weights();
      // Acceleration on free DoFs; Dirichlet DoFs follow their prescribed
      // motion (their reaction enters the energy through the residual).
      auto compute_acceleration = [&]() {
        for (unsigned int k = 0; k < n_local; ++k)
          {
            const double r = f_int.local_element(k) + f_damp.local_element(k) -
                             f_ext.local_element(k) -
                             f_contact.local_element(k);
            residual.local_element(k) = r;
            a.local_element(k) =
              model.is_dirichlet_local(k) ? 0. : -r / M.local_element(k);
          }
        model.hanging_constraints.distribute(a);
        // The load factor that keeps the load point on its path at the
        // next step (the time of that step is t + dt).
        if (control.active())
          control.apply(t + dt, dt, u, v, a, f_ext, residual);
      };

      control.setup(M, 1.);
      if (!resumed)
        {
          compute_forces(t, 0);
          f_damp = 0.;
          compute_acceleration();
        }
      // Initial velocity v_0: the stored half-step velocity is
      // v_{-1/2} = v_0 - dt / 2 a_0.
      double E_0 = contact.impactor_kinetic_energy(0.);
      if (!resumed && model.parameters.loading.initial_velocity)
        {
          VectorType v0;
          model.initialize_vector(v0);
          VectorTools::interpolate(model.space->mapping,
                                   model.space->dof_handler,
                                   *model.parameters.loading.initial_velocity,
                                   v0);
          for (const auto &d : model.owned_dirichlet_dofs())
            v0.local_element(d.first) = 0.;
          model.hanging_constraints.distribute(v0);
          double e0 = 0.;
          for (unsigned int k = 0; k < n_local; ++k)
            {
              v.local_element(k) =
                v0.local_element(k) - 0.5 * dt * a.local_element(k);
              e0 += 0.5 * weight[k] * M.local_element(k) * v0.local_element(k) *
                    v0.local_element(k);
            }
          E_0 += dealii::Utilities::MPI::sum(e0, model.comm);
        }

      // Energies (mJ), integrated with the trapezoidal rule.
      double E_int = 0., W_ext = 0., W_damp = 0., E_kin = E_0, W_contact = 0.;
      // One pass over the owned DoFs and one reduction per step: the
      // increments of E_int, W_ext (loads and supports), W_damp, and the
      // kinetic energy of the free DoFs with the full-step velocity
      // v_n = v_{n-1/2} + dt/2 a_n.
      auto update_energies = [&]() {
        double local[5] = {0., 0., 0., 0., 0.}, global[5];
        for (unsigned int k = 0; k < n_local; ++k)
          {
            const double w  = weight[k];
            const double du = u.local_element(k) - u_old.local_element(k);
            local[0] += 0.5 * w * du *
                        (f_int.local_element(k) + f_int_old.local_element(k));
            local[1] += 0.5 * w * du *
                        (f_ext.local_element(k) + f_ext_old.local_element(k));
            if (model.is_dirichlet_local(k)) // reaction work, trapezoidal
              local[1] +=
                0.5 * du *
                (residual.local_element(k) + f_int_old.local_element(k) +
                 f_damp.local_element(k) - f_ext_old.local_element(k));
            local[2] += w * du * f_damp.local_element(k);
            local[4] +=
              0.5 * w * du *
              (f_contact.local_element(k) + f_contact_old.local_element(k));
            // Prescribed DoFs move as they are told: their kinetic energy
            // is supplied from outside, not by the reactions' work (an
            // impulsive start would otherwise break the balance).
            if (!model.is_dirichlet_local(k))
              {
                const double v_n =
                  v.local_element(k) + 0.5 * dt * a.local_element(k);
                local[3] += 0.5 * w * M.local_element(k) * v_n * v_n;
              }
          }
        dealii::Utilities::MPI::sum(local, model.comm, global);
        E_int += global[0];
        W_ext += global[1];
        W_damp += global[2];
        E_kin = global[3] + contact.impactor_kinetic_energy(dt);
        W_contact += global[4];
      };

      double max_work = 0., max_energy = 0.;
      bool   negative_work_warned = false;
      auto   make_report = [&](const unsigned int step, const bool last) {
        StepReport<dim> r;
        r.step            = step;
        r.time            = t;
        r.time_step       = dt;
        r.kinetic_energy  = E_kin;
        r.internal_energy = E_int;
        r.external_work   = W_ext;
        r.damping_work    = W_damp;
        r.contact_energy  = -(W_contact + contact.impactor_work());
        r.initial_energy  = E_0;
        r.eroded_cells    = eroded_cells;
        r.eroded_energy   = eroded_energy;
        r.progress        = t / prm.end_time;
        r.last            = last;
        return r;
      };

      auto full_report = [&](StepReport<dim> &r) {
        r.applied_load =
          model.applied_load(control.active() ? control.load_factor() : t);
        if (control.active())
          {
            r.has_load_point          = true;
            r.load_point_displacement = control.displacement(u);
          }
        r.dissipated_energy   = model.dissipated_energy();
        const auto interfaces = model.interface_statistics();
        r.delaminated_area    = interfaces.delaminated_area;
        r.damaged_area        = interfaces.damaged_area;
        r.opened_crack_area   = interfaces.opened_crack_area;
        if (model.has_material_history())
          r.cracked_area = model.cracked_area_by_ply();
        r.plastic_points   = plastic_points;
        r.reactions        = model.reactions(residual);
        r.pinned_reactions = model.pinned_reactions(residual);
        r.tied_points      = model.n_tied_points();
        if (contact.active())
          {
            const contact::ContactStatistics<dim> &c = contact.statistics();
            r.has_contact                            = true;
            r.friction_dissipation                   = c.friction_dissipation;
            r.contact_forces                         = c.force;
            r.impactor_force                         = c.impactor_force;
            r.impactor_center                        = c.impactor_center;
            r.contact_searches                       = c.n_searches;
            r.contact_pairs                          = c.n_pairs;
            r.late_contact_pairs                     = c.n_late_pairs;
            r.contact_points                         = c.n_points_in_contact;
            r.slipping_points                        = c.n_slipping_points;
          }
        if (observer.wants_fields() || r.last)
          {
            u.update_ghost_values();
            r.fields = std::make_shared<const CellFields>(model.cell_fields(u));
            if (!model.parameters.finite_kinematics() &&
                r.fields->max_rotation > prm.rotation_warning)
              observer.message("Warning: a cell rotates by " +
                               std::to_string(r.fields->max_rotation) +
                               " degrees at t = " + std::to_string(t) +
                               " s; plyfrac's kinematics are small-strain");
          }
        u.update_ghost_values();
        r.probes = model.probe_values(u);
        // Full-step velocity for output.
        v_full = v;
        v_full.add(0.5 * dt, a);
        for (const auto &d : model.owned_dirichlet_dofs())
          v_full.local_element(d.first) = v.local_element(d.first);
        v_full.update_ghost_values();
        observer.report(model, r, u, v_full);
        v_full.zero_out_ghost_values();
      };

      if (!resumed)
        {
          StepReport<dim> r0 = make_report(0, false);
          if (observer.wants_report(0, t, false))
            full_report(r0);
        }

      // After a change of the stable step to @p critical (s) at @p step:
      // the remaining steps, equal and no longer than before.
      const auto renew_time_step = [&](const double       critical,
                                       const unsigned int step,
                                       const bool         undeformed = true) {
        if (undeformed)
          {
            undeformed_critical = critical;
            summary.estimated_critical_time_step =
              std::min(summary.estimated_critical_time_step, critical);
          }
        const double dt_new =
          prm.time_step > 0. ? prm.time_step : prm.safety_factor * critical;
        const unsigned int left = std::max<unsigned int>(
          1, std::ceil((prm.end_time - t) / std::min(dt, dt_new) - 1e-9));
        n_steps             = step + left;
        const double dt_old = dt;
        dt                  = (prm.end_time - t) / left;
        if (std::abs(dt - dt_old) > 1e-12 * dt_old)
          ++summary.time_step_changes;
        summary.time_step = std::min(summary.time_step, dt);
      };

      // The step before (the velocity update of a variable step).
      double dt_previous = dt;
      // Largest load factor so far (load-point control).
      double peak_factor = 0.;
      // Load factor after the low-pass filter of the quasi-static control.
      double filtered_load = 0.;
      // Every scalar the loop carries from step to step: the checkpoint's
      // record, and the restart from one.
      unsigned int first_step   = 1;
      const auto   record_state = [&](StateRecord &r, const unsigned int step) {
        r.set_text("solver", "explicit");
        r.set("step", step);
        r.set("n_steps", n_steps);
        r.set("t", t);
        r.set("dt", dt);
        r.set("dt_previous", dt_previous);
        r.set("energies", {E_0, E_int, W_ext, W_damp, E_kin, W_contact});
        r.set("max_work", max_work);
        r.set("max_energy", max_energy);
        r.set("negative_work_warned", negative_work_warned);
        r.set("peak_factor", peak_factor);
        r.set("filtered_load", filtered_load);
        r.set("load_factor", control.load_factor());
        r.set("undeformed_critical", undeformed_critical);
        r.set("stretch_adapted", stretch_adapted);
        // Set by the forces computed again after a refinement, for the
        // next step.
        r.set("stretch_critical", stretch_critical);
        r.set("opened_faces_changed", opened_faces_changed);
        r.set("eroded_cells", eroded_cells);
        r.set("eroded_energy", eroded_energy);
        r.set("plastic_points", plastic_points);
        r.set("model_critical", model_critical);
        r.set("estimated_critical_time_step",
              summary.estimated_critical_time_step);
        r.set("summary",
              {summary.time_step,
               summary.first_time_step,
               double(summary.time_step_changes),
               summary.max_relative_energy_error,
               double(summary.refinements),
               summary.peak_load,
               summary.peak_load_point_displacement,
               summary.kinetic_ratio_at_peak});
      };
      if (resumed)
        {
          const StateRecord &r = *resumed;
          if (r.get_text("solver") != "explicit")
            throw RunError("the checkpoint was written by a static run; "
                           "it cannot resume an explicit one");
          first_step                         = r.get_unsigned("step") + 1;
          n_steps                            = r.get_unsigned("n_steps");
          t                                  = r.get("t");
          dt                                 = r.get("dt");
          dt_previous                        = r.get("dt_previous");
          const std::vector<double> energies = r.get_vector("energies");
          E_0                                = energies.at(0);
          E_int                              = energies.at(1);
          W_ext                              = energies.at(2);
          W_damp                             = energies.at(3);
          E_kin                              = energies.at(4);
          W_contact                          = energies.at(5);
          max_work                           = r.get("max_work");
          max_energy                         = r.get("max_energy");
          negative_work_warned = r.get_bool("negative_work_warned");
          peak_factor          = r.get("peak_factor");
          filtered_load        = r.get("filtered_load");
          control.restore_load_factor(r.get("load_factor"));
          undeformed_critical         = r.get("undeformed_critical");
          stretch_adapted             = r.get_bool("stretch_adapted");
          stretch_critical            = r.get("stretch_critical");
          opened_faces_changed        = r.get_bool("opened_faces_changed");
          eroded_cells                = r.get_unsigned("eroded_cells");
          eroded_energy               = r.get("eroded_energy");
          plastic_points              = r.get_unsigned("plastic_points");
          const std::vector<double> s = r.get_vector("summary");
          summary.time_step           = s.at(0);
          summary.first_time_step     = s.at(1);
          summary.time_step_changes   = s.at(2);
          summary.max_relative_energy_error    = s.at(3);
          summary.refinements                  = s.at(4);
          summary.peak_load                    = s.at(5);
          summary.peak_load_point_displacement = s.at(6);
          summary.kinetic_ratio_at_peak        = s.at(7);
          observer.message("Resumed from the checkpoint of step " +
                           std::to_string(first_step - 1) +
                           " (t = " + Utilities::to_string(t) + " s)");
        }
      Timer timer;
      timer.start();
      for (unsigned int step = first_step; step <= n_steps; ++step)
        {
          const double t_new = (step == n_steps) ? prm.end_time : t + dt;
          u.zero_out_ghost_values();
          u_old         = u;
          f_int_old     = f_int;
          f_ext_old     = f_ext;
          f_contact_old = f_contact;
          // Half-step velocity (central difference with a variable step:
          // v_{n+1/2} = v_{n-1/2} + (dt_{n-1/2} + dt_{n+1/2}) / 2 a_n) and
          // new displacement.
          v.add(0.5 * (dt_previous + dt), a);
          dt_previous = dt;
          u.add(dt, v);
          contact.advance_impactor(dt);
          model.apply_dirichlet_values(t_new, u);
          for (const auto &d : model.owned_dirichlet_dofs())
            v.local_element(d.first) =
              (u.local_element(d.first) - u_old.local_element(d.first)) / dt;
          model.hanging_constraints.distribute(u);
          model.hanging_constraints.distribute(v);
          t = t_new;

          compute_forces(t, step);
          // Damping force from the half-step velocity.
          damping.force(v, f_damp);
          compute_acceleration();
          update_energies();

          // Load-point control: track the peak, stop at the collapse.
          bool collapsed = false;
          if (control.active())
            {
              const double raw = control.load_factor();
              filtered_load =
                prm.load_filter_time > 0.
                  ? filtered_load + std::min(1., dt / prm.load_filter_time) *
                                      (raw - filtered_load)
                  : raw;
              // Past the ramp, kinetic energy comparable to the internal
              // energy means the structure no longer follows its load
              // quasi-statically.
              const bool dynamic = prm.kinetic_energy_limit > 0. &&
                                   t > prm.load_point_ramp_time &&
                                   E_kin > prm.kinetic_energy_limit * E_int;
              if (!dynamic && filtered_load > peak_factor)
                {
                  peak_factor       = filtered_load;
                  summary.peak_load = model.applied_load(peak_factor).norm();
                  summary.peak_load_point_displacement =
                    control.displacement(u);
                  summary.kinetic_ratio_at_peak =
                    E_int > 0. ? E_kin / E_int : 0.;
                }
              // Not during the first tenth of the path, where the load
              // starts from zero.
              const bool unloaded =
                prm.collapse_fraction > 0. && peak_factor > 0. &&
                std::abs(control.path(t)) >
                  0.1 * std::abs(prm.explicit_load_point_displacement) &&
                filtered_load < prm.collapse_fraction * peak_factor;
              collapsed = dynamic || unloaded;
              if (collapsed)
                {
                  summary.collapsed = true;
                  std::ostringstream m;
                  if (dynamic)
                    m << "the kinetic energy reached "
                      << 100. * prm.kinetic_energy_limit
                      << " % of the internal energy at step " << step
                      << " (t = " << t
                      << " s): the structure fails dynamically (collapse); "
                         "the quasi-static run ends here";
                  else
                    m << "the load fell below " << 100. * prm.collapse_fraction
                      << " % of its peak at step " << step << " (t = " << t
                      << " s): the structure carries no load (collapse); the "
                         "run ends here";
                  observer.message(m.str());
                }
            }
          const bool      last       = (step == n_steps) || collapsed;
          StepReport<dim> r          = make_report(step, last);
          const double    mechanical = r.kinetic_energy + r.internal_energy;
          max_work = std::max(max_work, std::abs(W_ext) + E_0);
          if (!std::isfinite(mechanical) ||
              (step > 10 && mechanical > prm.energy_growth_limit * max_work &&
               mechanical > 1e-12))
            {
              std::ostringstream s;
              s << "explicit time integration became unstable at step " << step
                << " (t = " << t << " s): the kinetic plus internal "
                << "energy " << mechanical << " mJ exceeds "
                << prm.energy_growth_limit << " times the work put in ("
                << max_work << " mJ). The time step " << dt
                << " s is larger than the stable step (estimated "
                << summary.estimated_critical_time_step
                << " s by power iteration): lower Solver/Explicit/Safety "
                   "factor or Solver/Explicit/Time step. Nothing of this "
                   "step was written.";
              throw RunError(s.str());
            }
          max_energy = std::max(
            {max_energy, r.kinetic_energy, r.internal_energy, max_work});
          if (max_energy > 0.)
            summary.max_relative_energy_error =
              std::max(summary.max_relative_energy_error,
                       r.energy_error() / max_energy);
          observer.after_step(r);
          if (observer.wants_report(step, t, last))
            {
              full_report(r);
              // Checked on report steps only (a global sum over the cells).
              const std::string warning = model.fe_failure_warning(t);
              if (!warning.empty())
                observer.message(warning);
              if (!negative_work_warned && E_int < -0.01 * max_energy)
                {
                  negative_work_warned = true;
                  std::ostringstream m;
                  m << "Warning: the internal work is negative (" << E_int
                    << " mJ at t = " << t
                    << " s): the internal forces put energy into the model, "
                       "which no stable material does. In a DE region this "
                       "comes from the faces of fully softened cells (see "
                       "doc/cases/plate_impact.md); energies and "
                       "displacements past this time are not physical";
                  observer.message(m.str());
                }
            }

          if (collapsed)
            {
              n_steps = step;
              break;
            }
          // Finite kinematics: the stretch asks for a shorter step.
          if (!last && stretch_critical > 0.)
            {
              if (!stretch_adapted)
                observer.message(
                  "Finite kinematics: the time step follows the stretch of "
                  "the cells from t = " +
                  Utilities::to_string(t) + " s on (stable step about " +
                  Utilities::to_string(stretch_critical) + " s)");
              renew_time_step(stretch_critical, step, false);
              stretch_critical = 0.;
              stretch_adapted  = true;
            }
          // Opened DE faces joined the search: the stable step with their
          // contact penalty (the next step on).
          if (!last && opened_faces_changed)
            {
              opened_faces_changed = false;
              renew_time_step(with_contact(model_critical, contact, M), step);
            }
          // Split cells ahead of cracks: u and v move to the new mesh, the
          // forces and the stable step are computed again.
          if (!last && model.refine_ahead_of_cracks(step, {&u, &v}))
            {
              u.zero_out_ghost_values();
              v.zero_out_ghost_values();
              for (VectorType *x : work)
                model.initialize_vector(*x);
              n_local = u.locally_owned_size();
              M       = model.lumped_mass();
              M *= prm.mass_scaling;
              control.setup(M, 1.);
              contact.reinit();
              renew_time_step(
                estimate_critical_time_step(model, contact, M, model_critical),
                step);
              compute_forces(t, step);
              compute_acceleration();
              ++summary.refinements;
              std::ostringstream m;
              m << "Refined ahead of cracks after step " << step << ": "
                << model.triangulation.n_global_active_cells()
                << " cells, time step " << dt << " s";
              observer.message(m.str());
            }
          // A checkpoint of the state at the end of this step.
          if (!last && observer.checkpoint_due(step, t))
            {
              const std::string file = observer.begin_checkpoint();
              std::vector<const VectorType *> vectors(saved.begin(),
                                                      saved.end());
              model.save_checkpoint(file, vectors);
              StateRecord state;
              record_state(state, step);
              contact.save_state(state);
              if (observer.finish_checkpoint(state))
                throw RunStopped();
            }
        }
      timer.stop();
      summary.steps                 = n_steps;
      summary.final_time            = t;
      summary.wall_seconds_stepping = timer.wall_time();
      return summary;
    }



    template ExplicitSummary
    run_explicit<2>(SolidModel<2> &, StepObserver<2> &, RestartData *);
    template ExplicitSummary
    run_explicit<3>(SolidModel<3> &, StepObserver<3> &, RestartData *);
  } // namespace solver
} // namespace plyfrac
