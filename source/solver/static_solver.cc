#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/line_search.h>
#include <plyfrac/solver/static_solver.h>
#include <plyfrac/solver/tangent_solver.h>

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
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

      VectorType u, du, f_int, f_ext, residual, v, lift, f_lift;
      for (VectorType *x :
           {&u, &du, &f_int, &f_ext, &residual, &v, &lift, &f_lift})
        model.initialize_vector(*x);

      AffineConstraints<double> homogeneous, inhomogeneous;
      model.make_constraints(0., homogeneous, true);
      TrilinosWrappers::SparseMatrix K;
      TangentSolver<dim>             linear(prm,
                                model.tangent_may_be_unsymmetric(),
                                model.comm);
      linear.setup(model);

      double     W_ext = 0., W_int = 0.;
      VectorType f_ext_old, f_int_old;
      model.initialize_vector(f_ext_old);
      model.initialize_vector(f_int_old);
      VectorType u_old;
      model.initialize_vector(u_old);
      // Solver/Static/Stabilisation: spring stiffness (N/mm) per free DoF,
      // set at the first assembly; zero on constrained DoFs.
      VectorType spring;
      model.initialize_vector(spring);
      bool spring_set = false;

      summary.linear_solver = linear.name();

      // Diagnostic: every residual and cut-back (Solver/Static/Newton log).
      const bool debug_newton = prm.newton_log;
      // Softening interface points keep their loading/unloading branch
      // within a step unless the converged state contradicts it
      // (relative hysteresis on the largest opening); a step whose
      // branches flip more often than this is cut back.
      {
        discretization::Formulation formulation;
        formulation.hold_softening_branches = true;
        model.set_formulation(formulation);
      }
      const double             branch_tolerance  = 1e-8;
      const unsigned int       max_branch_rounds = 10;
      unsigned int             branch_rounds     = 0;
      MaterialUpdateStatistics material_statistics;
      double                   t_current   = 0.;
      auto                     residual_of = [&](const double t) {
        u.update_ghost_values();
        material_statistics = model.internal_force(u, f_int);
        model.external_force(t, f_ext);
        u.zero_out_ghost_values();
        for (const auto i : model.space->locally_owned_dofs)
          residual(i) = f_int(i) - f_ext(i) + spring(i) * (u(i) - u_old(i));
      };
      // The stabilisation springs on the diagonal of the tangent.
      auto assemble_tangent = [&]() {
        u.update_ghost_values();
        model.assemble_stiffness(u, homogeneous, K);
        if (prm.stabilisation > 0.)
          {
            if (!spring_set)
              {
                for (const auto i : model.space->locally_owned_dofs)
                  spring(i) =
                    homogeneous.is_constrained(i)
                      ? 0.
                      : prm.stabilisation * std::abs(K.diag_element(i));
                spring_set = true;
              }
            for (const auto i : model.space->locally_owned_dofs)
              if (spring(i) != 0.)
                K.add(i, i, spring(i));
            K.compress(VectorOperation::add);
          }
      };
      // Norm of the residual on the free DoFs.
      auto free_residual_norm = [&]() {
        double sum = 0.;
        for (const auto i : model.space->locally_owned_dofs)
          if (!homogeneous.is_constrained(i))
            sum += residual(i) * residual(i);
        return std::sqrt(Utilities::MPI::sum(sum, model.comm));
      };

      // The trial iterate of the line search: u = u_base + alpha du, its
      // residual and norm (backtracking_line_search()).
      VectorType u_base;
      model.initialize_vector(u_base);
      // In path following the load factor moves along: t = t_base + alpha
      // dt_line (dt_line = 0 under load control).
      double t_base = 0., dt_line = 0.;
      auto   trial_norm = [&](const double alpha) {
        u = u_base;
        u.add(alpha, du);
        if (dt_line != 0.)
          t_current = t_base + alpha * dt_line;
        residual_of(t_current);
        const double r = free_residual_norm();
        return (material_statistics.n_failed > 0 || !std::isfinite(r))
                   ? std::numeric_limits<double>::infinity()
                   : r;
      };
      // Returns the accepted alpha.
      auto line_search = [&](const double norm) {
        u_base = u;
        return backtracking_line_search(norm,
                                        prm.line_search_halvings,
                                        trial_norm);
      };

      // Force scale of the Newton tolerance: the largest force norm of the
      // run so far (a fully separated body carries almost no force).
      double reference = 0.;
      Timer  assembly_timer, linear_timer;
      // Each nominal load step is reached by one or more increments: an
      // increment whose Newton, Krylov or return-map solve fails is undone
      // and halved (at most Max cut-backs times in a row); after a quick
      // convergence the increment grows again, up to the nominal step.
      const double nominal        = prm.end_time / prm.load_steps;
      double       increment_size = nominal, t_done = 0.;

      // Crack-opening path following (Solver/Static/Path following): c .
      // u is the mean opening of the process zone; an increment prescribes
      // its growth, opening_per_step per nominal load step (scaled with the
      // increment), and the load factor t is solved for.
      VectorType opening;
      model.initialize_vector(opening);
      double opening_per_step = prm.opening_increment;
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
      model.initialize_vector(load_point_vector);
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

      // Shared by the load-controlled and the path-following Newton.
      // Stops the increment if a return map failed in the last residual.
      auto check_material_points = [&](const unsigned int step,
                                       const double       t,
                                       const unsigned int iteration) {
        if (material_statistics.n_failed == 0)
          return;
        std::ostringstream s;
        s << "load step " << step << " (t = " << t << " s), Newton iteration "
          << iteration << ": " << material_statistics.n_failed
          << " material point(s) failed; the first: "
          << material_statistics.failure
          << ". Use more Solver/Static/Load steps";
        throw RunError(s.str());
      };
      // -residual on the free DoFs (only they carry a residual to be
      // removed); updates the force scale of the tolerance.
      auto free_rhs = [&]() {
        reference =
          std::max({reference, f_int.l2_norm(), f_ext.l2_norm(), 1e-300});
        VectorType rhs(residual);
        for (const auto i : model.space->locally_owned_dofs)
          if (homogeneous.is_constrained(i))
            rhs(i) = 0.;
        rhs *= -1.;
        return rhs;
      };
      // Active set of the softening interface points after a converged
      // iteration: true if every held branch is the law's own choice at
      // the converged jumps; otherwise the branches are switched (Newton
      // goes on), and the increment stops after max_branch_rounds.
      auto branches_settled = [&](const unsigned int step,
                                  const double       t,
                                  const unsigned int iteration) {
        const unsigned int changed =
          model.update_held_branches(branch_tolerance, debug_newton);
        if (changed == 0)
          return true;
        if (debug_newton)
          std::cerr << "step " << step << " it " << iteration << ": " << changed
                    << " interface point(s) change branch" << std::endl;
        if (++branch_rounds > max_branch_rounds)
          {
            std::ostringstream s;
            s << "the loading/unloading branches of " << changed
              << " softening interface point(s) did not settle at load step "
              << step << " (t = " << t << " s) after " << max_branch_rounds
              << " rounds; use more Solver/Static/Load steps";
            throw RunError(s.str());
          }
        return false;
      };

      // One increment of crack-opening path following from the converged
      // (u, t_done): Newton on [r(u, t) = 0, c . u = c . u_old + d_opening]
      // by bordering (two solves with the tangent per iteration: K a = -r,
      // K b = -dr/dt); returns the load factor reached. Throws RunError
      // like the load-controlled Newton.
      auto path_increment = [&](const unsigned int   step,
                                const double         d_opening,
                                unsigned int        &iteration,
                                unsigned int        &linear_iterations,
                                std::vector<double> &residual_norms) {
        const double target = opening * u_old + d_opening;
        double       t_path = t_done;
        VectorType   rate, a, b, rhs_b, f_plus, f_minus;
        for (VectorType *x : {&rate, &a, &b, &rhs_b, &f_plus, &f_minus})
          model.initialize_vector(*x);
        const double h = nominal;
        // Rate of the Dirichlet values and loads per unit load factor, at
        // the start of the increment (a difference over one nominal step:
        // exact for linear histories; it enters only the tangent of the
        // bordered system, so the converged state does not depend on it).
        {
          VectorType g_plus(u), g_now(u);
          model.apply_dirichlet_values(t_path + h, g_plus);
          model.apply_dirichlet_values(t_path, g_now);
          rate = g_plus;
          rate -= g_now;
          rate /= h;
          model.hanging_constraints.distribute(rate);
          model.external_force(t_path + h, f_plus);
          model.external_force(t_path, f_minus);
        }
        for (iteration = 0;; ++iteration)
          {
            residual_of(t_path);
            check_material_points(step, t_path, iteration);
            const VectorType rhs  = free_rhs();
            const double     norm = rhs.l2_norm();
            residual_norms.push_back(norm);
            if (debug_newton)
              std::cerr << "step " << step << " path t " << t_path << " it "
                        << iteration << " |r| " << norm << std::endl;
            if (!std::isfinite(norm) || !std::isfinite(t_path))
              throw RunError("the static solver's residual or load factor is "
                             "not a number at load step " +
                             std::to_string(step) + " (path following)");
            if (iteration > 0 && norm <= prm.newton_tolerance * reference)
              {
                if (branches_settled(step, t_path, iteration))
                  break;
                continue;
              }
            if (iteration >= prm.max_newton_iterations)
              {
                std::ostringstream m;
                m << "Newton-Raphson did not converge at load step " << step
                  << " (path following, t = " << t_path << " s): residual "
                  << norm << " N after " << iteration << " iterations";
                throw RunError(m.str());
              }


            assembly_timer.start();
            assemble_tangent();
            rate.update_ghost_values();
            model.tangent_action(u, rate, f_lift);
            u.zero_out_ghost_values();
            rate.zero_out_ghost_values();
            assembly_timer.stop();
            // K b = -(K rate - d f_ext / dt) on the free DoFs.
            for (const auto i : model.space->locally_owned_dofs)
              rhs_b(i) = homogeneous.is_constrained(i)
                           ? 0.
                           : -(f_lift(i) - (f_plus(i) - f_minus(i)) / h);
            rhs_b.compress(VectorOperation::insert);

            linear_timer.start();
            model.profiler.start(Profiler::Phase::linear_solve);
            a = 0.;
            b = 0.;
            linear.factorise(K);
            linear_iterations +=
              linear.solve(a, rhs, norm, true, step, iteration);
            linear_iterations += linear.solve(b,
                                              rhs_b,
                                              std::max(rhs_b.l2_norm(), 1e-300),
                                              false,
                                              step,
                                              iteration);
            linear_timer.stop();
            model.profiler.stop(Profiler::Phase::linear_solve);
            homogeneous.distribute(a);
            homogeneous.distribute(b);

            VectorType response(b);
            response += rate;
            const double slope = opening * response;
            if (!(std::abs(slope) > 0.) || !std::isfinite(slope))
              throw RunError(
                "path following at load step " + std::to_string(step) +
                (load_point
                   ? ": the load point's displacement does not respond to "
                     "the load"
                   : ": the process zone's opening does not respond to the "
                     "load"));
            const double dt = (target - opening * u - opening * a) / slope;
            du              = a;
            du.add(dt, response);
            if (iteration == 0)
              {
                // The first iteration carries the increment of the
                // constraint: take it whole.
                u += du;
                t_path += dt;
              }
            else
              {
                // Line search on (du, dt): the constraint holds after the
                // first iteration and c . du = 0, so any alpha keeps it.
                t_base  = t_path;
                dt_line = dt;
                t_path += line_search(norm) * dt;
                dt_line = 0.;
              }
            model.apply_dirichlet_values(t_path, u);
          }
        if (t_path < 0. && load_point)
          collapsed = true;
        else if (t_path < 0.)
          throw RunError("path following at load step " + std::to_string(step) +
                         " unloaded past the initial state (t < 0)");
        return t_path;
      };
      const unsigned int max_increments_per_step = 1000;

      // Report of the converged state (u, t) of load step @p step.
      auto step_report = [&](const unsigned int         step,
                             const double               t,
                             const unsigned int         iterations,
                             const unsigned int         linear,
                             const std::vector<double> &residual_norms) {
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
        r.plastic_points    = material_statistics.n_plastic;
        r.newton_residuals  = residual_norms;
        r.external_work     = W_ext;
        r.applied_load      = model.applied_load(t);
        r.reactions         = model.reactions(residual);
        r.newton_iterations = iterations;
        r.linear_iterations = linear;
        r.progress          = double(step) / prm.load_steps;
        if (load_point)
          {
            r.has_load_point          = true;
            r.load_point_displacement = load_point_vector * u;
          }
        return r;
      };


      // A report with the probes and the (ghosted) displacement.
      auto full_report = [&](const unsigned int         step,
                             const double               t,
                             const bool                 last,
                             const unsigned int         iterations,
                             const unsigned int         linear,
                             const std::vector<double> &residual_norms) {
        StepReport<dim> r =
          step_report(step, t, iterations, linear, residual_norms);
        r.last = last;
        u.update_ghost_values();
        r.probes = model.probe_values(u);
        observer.report(model, r, u, v);
        u.zero_out_ghost_values();
      };

      // The initial state (after the input checks above).
      if (observer.wants_report(0, 0., false))
        {
          residual_of(0.);
          full_report(0, 0., false, 0, 0, {});
        }

      for (unsigned int step = 1; step <= prm.load_steps; ++step)
        {
          const double        t_step    = prm.end_time * step / prm.load_steps;
          double              t         = t_done;
          unsigned int        iteration = 0, linear_iterations = 0;
          unsigned int        cuts = 0;
          std::vector<double> residual_norms;
          unsigned int        increments_in_step = 0;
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
              t = std::min(t_done + increment_size, t_step);
              if (t_step - t < 1e-9 * nominal)
                t = t_step;
              t_current = t;
              u_old     = u;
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
              // The step's Dirichlet increment enters through the first Newton
              // iteration (lifting with the tangent of the converged state), so
              // no iterate carries the whole increment in the boundary cells.
              lift = u;
              model.apply_dirichlet_values(t, lift);
              lift -= u;
              model.hanging_constraints.distribute(lift);
              const bool lifting = lift.linfty_norm() > 0.;


              iteration         = 0;
              linear_iterations = 0;
              branch_rounds     = 0;
              residual_norms.clear();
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
                      t = path_increment(
                        step, d, iteration, linear_iterations, residual_norms);
                      t_current = t;
                      if (collapsed)
                        {
                          u = u_old;
                          model.reset_material_state();
                          t         = t_done;
                          t_current = t_done;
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
                      t         = path_increment(step,
                                         d_opening,
                                         iteration,
                                         linear_iterations,
                                         residual_norms);
                      t_current = t;
                      if (t > t_step + 0.25 * nominal && overshoots < 3)
                        {
                          // Far past the end of the step: redo the
                          // increment with the opening scaled to land near
                          // t_step. A smaller overshoot ends the step
                          // there (t_done >= t_step).
                          u = u_old;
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
                  bool residual_current = following;
                  for (; !following; ++iteration)
                    {
                      if (!residual_current)
                        residual_of(t);
                      residual_current = false;
                      check_material_points(step, t, iteration);
                      VectorType rhs       = free_rhs();
                      const bool predictor = (iteration == 0 && lifting);
                      if (predictor)
                        {
                          u.update_ghost_values();
                          lift.update_ghost_values();
                          model.tangent_action(u, lift, f_lift);
                          u.zero_out_ghost_values();
                          lift.zero_out_ghost_values();
                          for (const auto i : model.space->locally_owned_dofs)
                            if (!homogeneous.is_constrained(i))
                              rhs(i) -= f_lift(i);
                        }
                      const double norm = rhs.l2_norm();
                      residual_norms.push_back(norm);
                      if (debug_newton)
                        std::cerr << "step " << step << " t " << t << " it "
                                  << iteration << " |r| " << norm << " plastic "
                                  << material_statistics.n_plastic << std::endl;
                      if (!std::isfinite(norm))
                        throw RunError(
                          "the static solver's residual is not a number "
                          "at load step " +
                          std::to_string(step));
                      if (!predictor &&
                          norm <= prm.newton_tolerance * reference)
                        {
                          if (branches_settled(step, t, iteration))
                            break;
                          continue;
                        }
                      if (iteration >= prm.max_newton_iterations)
                        {
                          std::ostringstream s;
                          s << "Newton-Raphson did not converge at load step "
                            << step << " (t = " << t << " s): residual " << norm
                            << " N after " << iteration
                            << " iterations, tolerance "
                            << prm.newton_tolerance * reference
                            << " N; use more Solver/Static/Load steps";
                          throw RunError(s.str());
                        }

                      assembly_timer.start();
                      assemble_tangent();
                      u.zero_out_ghost_values();
                      assembly_timer.stop();

                      linear_timer.start();
                      model.profiler.start(Profiler::Phase::linear_solve);
                      du = 0.;
                      linear.factorise(K);
                      linear_iterations +=
                        linear.solve(du, rhs, norm, true, step, iteration);
                      linear_timer.stop();
                      model.profiler.stop(Profiler::Phase::linear_solve);
                      homogeneous.distribute(du);
                      if (predictor)
                        {
                          u += du;
                          u += lift;
                          continue;
                        }
                      line_search(norm);
                      residual_current = true;
                    }
                }
              catch (const RunError &e)
                {
                  assembly_timer.stop();
                  linear_timer.stop();
                  model.profiler.stop(Profiler::Phase::linear_solve);
                  if (debug_newton)
                    std::cerr << "cut-back: " << e.what() << std::endl;
                  if (cuts >= prm.max_cutbacks)
                    throw RunError(std::string(e.what()) + " (after " +
                                   std::to_string(cuts) +
                                   " cut-backs of the load increment)");
                  u.zero_out_ghost_values();
                  u = u_old;
                  model.reset_material_state();
                  increment_size *= 0.5;
                  ++cuts;
                  ++summary.cutbacks;
                  continue;
                }
              model.commit_material_state();
              model.insert_cracks();
              overshoots = 0;
              if (spring_set)
                {
                  VectorType force(u);
                  force -= u_old;
                  force.scale(spring);
                  const double load = f_ext.l2_norm();
                  if (load > 0.)
                    summary.max_stabilisation_ratio =
                      std::max(summary.max_stabilisation_ratio,
                               force.l2_norm() / load);
                }
              summary.newton_iterations += iteration;
              summary.linear_iterations += linear_iterations;
              ++summary.increments;
              if (load_point)
                control_done = load_point_vector * u;
              t_done = t;
              if (iteration <= 4)
                increment_size = std::min(2. * increment_size, nominal);

              // Work of the loads and supports, and of the internal forces
              // (trapezoidal in the load).
              VectorType increment(u);
              increment -= u_old;
              W_ext += 0.5 * (increment * f_ext + increment * f_ext_old);
              // Work of the reactions on prescribed displacements
              // (trapezoidal).
              {
                double work = 0.;
                for (const auto &d : model.owned_dirichlet_dofs())
                  work += 0.5 * increment.local_element(d.first) *
                          (residual.local_element(d.first) +
                           f_int_old.local_element(d.first) -
                           f_ext_old.local_element(d.first));
                W_ext += Utilities::MPI::sum(work, model.comm);
              }
              W_int += 0.5 * (increment * f_int + increment * f_int_old);
              f_ext_old = f_ext;
              f_int_old = f_int;
              // Increments of path following inside the step (a snap-back
              // lies between two nominal steps) go to the statistics too.
              if (following && step_unfinished())
                {
                  StepReport<dim> r = step_report(
                    step, t, iteration, linear_iterations, residual_norms);
                  r.increment = increments_in_step;
                  u.update_ghost_values();
                  r.probes = model.probe_values(u);
                  u.zero_out_ghost_values();
                  observer.report_increment(model, r);
                }
            }
          summary.steps = step;
          if (collapsed)
            {
              residual_of(t_done);
              observer.message(
                "the load fell to zero at load step " + std::to_string(step) +
                ": the structure carries no load (collapse); the run ends "
                "at its last converged state");
              if (observer.wants_report(step, t_done, true))
                full_report(step,
                            t_done,
                            true,
                            iteration,
                            linear_iterations,
                            residual_norms);
              break;
            }
          {
            const std::string warning = model.fe_failure_warning(t);
            if (!warning.empty())
              observer.message(warning);
          }

          const bool last = (step == prm.load_steps);
          if (observer.wants_report(step, t, last))
            full_report(
              step, t, last, iteration, linear_iterations, residual_norms);

          // Split cells ahead of cracks; the history and u move along.
          if (!last && model.refine_ahead_of_cracks(step, {&u}))
            {
              u.zero_out_ghost_values();
              for (VectorType *x : {&du,
                                    &f_int,
                                    &f_ext,
                                    &residual,
                                    &v,
                                    &f_ext_old,
                                    &u_old,
                                    &lift,
                                    &f_lift,
                                    &spring})
                model.initialize_vector(*x);
              model.initialize_vector(f_int_old);
              // The springs are set again at the next assembly.
              spring_set = false;
              setup_load_point();
              model.make_constraints(0., homogeneous, true);
              K.clear();
              linear.setup(model);
              residual_of(t);
              model.commit_material_state();
              model.insert_cracks();
              f_int_old = f_int;
              f_ext_old = f_ext;
              ++summary.refinements;
              summary.n_dofs = model.space->dof_handler.n_dofs();
              observer.message(
                "Refined ahead of cracks after load step " +
                std::to_string(step) + ": " +
                std::to_string(model.triangulation.n_global_active_cells()) +
                " cells");
            }
        }
      summary.wall_seconds_assembly = assembly_timer.wall_time();
      summary.wall_seconds_linear   = linear_timer.wall_time();
      model.set_formulation(discretization::Formulation());
      return summary;
    }



    template StaticSummary
    run_static<2>(SolidModel<2> &, StepObserver<2> &);
    template StaticSummary
    run_static<3>(SolidModel<3> &, StepObserver<3> &);
  } // namespace solver
} // namespace plyfrac
