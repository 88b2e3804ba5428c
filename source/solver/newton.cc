#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/line_search.h>
#include <plyfrac/solver/newton.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      /// Softening interface points keep their loading/unloading branch
      /// within an increment unless the converged state contradicts it
      /// (relative hysteresis on the largest opening); an increment whose
      /// branches flip more often than this is cut back.
      constexpr double       branch_tolerance  = 1e-8;
      constexpr unsigned int max_branch_rounds = 10;
    } // namespace



    template <int dim>
    NewtonSolver<dim>::NewtonSolver(SolidModel<dim>        &model,
                                    const SolverParameters &parameters)
        : model(model)
        , prm(parameters)
        , linear(parameters, model.tangent_may_be_unsymmetric(), model.comm)
    {
      model.initialize_vector(u);
      reinit();
    }



    template <int dim>
    void
    NewtonSolver<dim>::reinit()
    {
      for (VectorType *x :
           {&du, &f_int, &f_ext, &residual, &f_lift, &u_old, &u_base, &spring})
        model.initialize_vector(*x);
      spring_set = false;
      model.make_constraints(0., homogeneous, true);
      // The factorisation refers to K's matrix: released before it goes.
      linear.release();
      K.clear();
      linear.setup(model);
    }



    template <int dim>
    void
    NewtonSolver<dim>::evaluate_residual(const double t)
    {
      u.update_ghost_values();
      material_statistics = model.internal_force(u, f_int);
      model.external_force(t, f_ext);
      u.zero_out_ghost_values();
      for (const auto i : model.space->locally_owned_dofs)
        residual(i) = f_int(i) - f_ext(i) + spring(i) * (u(i) - u_old(i));
    }



    template <int dim>
    void
    NewtonSolver<dim>::assemble_tangent()
    {
      u.update_ghost_values();
      model.assemble_stiffness(u, homogeneous, K);
      if (prm.stabilisation > 0.)
        {
          // The springs on the diagonal, set at the first tangent.
          if (!spring_set)
            {
              for (const auto i : model.space->locally_owned_dofs)
                spring(i) = homogeneous.is_constrained(i)
                              ? 0.
                              : prm.stabilisation * std::abs(K.diag_element(i));
              spring_set = true;
            }
          for (const auto i : model.space->locally_owned_dofs)
            if (spring(i) != 0.)
              K.add(i, i, spring(i));
          K.compress(VectorOperation::add);
        }
    }



    template <int dim>
    double
    NewtonSolver<dim>::free_residual_norm() const
    {
      double sum = 0.;
      for (const auto i : model.space->locally_owned_dofs)
        if (!homogeneous.is_constrained(i))
          sum += residual(i) * residual(i);
      return std::sqrt(Utilities::MPI::sum(sum, model.comm));
    }



    template <int dim>
    VectorType
    NewtonSolver<dim>::free_rhs()
    {
      reference =
        std::max({reference, f_int.l2_norm(), f_ext.l2_norm(), 1e-300});
      VectorType rhs(residual);
      for (const auto i : model.space->locally_owned_dofs)
        if (homogeneous.is_constrained(i))
          rhs(i) = 0.;
      rhs *= -1.;
      return rhs;
    }



    template <int dim>
    double
    NewtonSolver<dim>::line_search(const double norm,
                                   const double t_base,
                                   const double dt)
    {
      u_base = u;
      // Finite kinematics: the residual norm is no merit function of a
      // geometrically nonlinear step (the first Newton step of a slender
      // beam raises it by orders of magnitude and the next ones converge
      // quadratically), so a step is halved only where it fails (a failed
      // return map, an inverted cell, NaN).
      const bool only_failures = model.parameters.finite_kinematics();
      return backtracking_line_search(
        norm, prm.line_search_halvings, [&](const double alpha) {
          u = u_base;
          u.add(alpha, du);
          evaluate_residual(t_base + alpha * dt);
          const double r = free_residual_norm();
          if (material_statistics.n_failed > 0 || !std::isfinite(r))
            return std::numeric_limits<double>::infinity();
          return only_failures ? 0. : r;
        });
    }



    template <int dim>
    void
    NewtonSolver<dim>::check_material_points(const unsigned int step,
                                             const double       t,
                                             const unsigned int iteration) const
    {
      if (material_statistics.n_failed == 0)
        return;
      std::ostringstream s;
      s << "load step " << step << " (t = " << t << " s), Newton iteration "
        << iteration << ": " << material_statistics.n_failed
        << " material point(s) failed; the first: "
        << material_statistics.failure << ". Use more Solver/Static/Load steps";
      throw RunError(s.str());
    }



    template <int dim>
    bool
    NewtonSolver<dim>::branches_settled(const unsigned int step,
                                        const double       t,
                                        const unsigned int iteration)
    {
      const unsigned int changed =
        model.update_held_branches(branch_tolerance, prm.newton_log);
      if (changed == 0)
        return true;
      if (prm.newton_log)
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
    }



    template <int dim>
    typename NewtonSolver<dim>::Progress
    NewtonSolver<dim>::check_convergence(const unsigned int step,
                                         const double       t,
                                         const unsigned int iteration,
                                         const double       norm,
                                         const bool         may_converge,
                                         const bool         bordered)
    {
      const double tolerance = prm.newton_tolerance * reference;
      if (may_converge && norm <= tolerance)
        return branches_settled(step, t, iteration)
                 ? Progress::converged
                 : Progress::branches_changed;
      if (iteration >= prm.max_newton_iterations)
        {
          std::ostringstream s;
          s << "Newton-Raphson did not converge at load step " << step << " ("
            << (bordered ? "path following, " : "") << "t = " << t
            << " s): residual " << norm << " N after " << iteration
            << " iterations, tolerance " << tolerance
            << " N; use more Solver/Static/Load steps";
          throw RunError(s.str());
        }
      return Progress::iterate;
    }



    template <int dim>
    void
    NewtonSolver<dim>::solve_load_controlled(const unsigned int step,
                                             const double       t,
                                             const VectorType  &lift,
                                             NewtonCounters    &counters)
    {
      branch_rounds                  = 0;
      const bool    lifting          = lift.linfty_norm() > 0.;
      bool          residual_current = false;
      unsigned int &iteration        = counters.iterations;
      for (iteration = 0;; ++iteration)
        {
          if (!residual_current)
            evaluate_residual(t);
          residual_current = false;
          check_material_points(step, t, iteration);
          VectorType rhs       = free_rhs();
          const bool predictor = (iteration == 0 && lifting);
          if (predictor)
            {
              // The Dirichlet increment with the tangent of the converged
              // state: no iterate carries it whole in the boundary cells.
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
          counters.residual_norms.push_back(norm);
          if (prm.newton_log)
            std::cerr << "step " << step << " t " << t << " it " << iteration
                      << " |r| " << norm << " plastic "
                      << material_statistics.n_plastic << std::endl;
          if (!std::isfinite(norm))
            throw RunError("the static solver's residual is not a number "
                           "at load step " +
                           std::to_string(step));
          const Progress progress =
            check_convergence(step, t, iteration, norm, !predictor, false);
          if (progress == Progress::converged)
            break;
          if (progress == Progress::branches_changed)
            continue;

          assembly_timer.start();
          assemble_tangent();
          u.zero_out_ghost_values();
          assembly_timer.stop();

          linear_timer.start();
          model.profiler.start(Profiler::Phase::linear_solve);
          du = 0.;
          linear.factorise(K);
          counters.linear_iterations +=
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
          line_search(norm, t, 0.);
          residual_current = true;
        }
    }



    template <int dim>
    double
    NewtonSolver<dim>::solve_bordered(const unsigned int step,
                                      const double       t_start,
                                      const double       h,
                                      const VectorType  &c,
                                      const double       target,
                                      const bool         load_point,
                                      NewtonCounters    &counters)
    {
      branch_rounds     = 0;
      double     t_path = t_start;
      VectorType rate, a, b, rhs_b, f_plus, f_minus;
      for (VectorType *x : {&rate, &a, &b, &rhs_b, &f_plus, &f_minus})
        model.initialize_vector(*x);
      // Rate of the Dirichlet values and loads per unit load factor at the
      // start of the increment (a difference over one nominal step).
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
      unsigned int &iteration = counters.iterations;
      for (iteration = 0;; ++iteration)
        {
          evaluate_residual(t_path);
          check_material_points(step, t_path, iteration);
          const VectorType rhs  = free_rhs();
          const double     norm = rhs.l2_norm();
          counters.residual_norms.push_back(norm);
          if (prm.newton_log)
            std::cerr << "step " << step << " path t " << t_path << " it "
                      << iteration << " |r| " << norm << std::endl;
          if (!std::isfinite(norm) || !std::isfinite(t_path))
            throw RunError("the static solver's residual or load factor is "
                           "not a number at load step " +
                           std::to_string(step) + " (path following)");
          const Progress progress = check_convergence(
            step, t_path, iteration, norm, iteration > 0, true);
          if (progress == Progress::converged)
            break;
          if (progress == Progress::branches_changed)
            continue;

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
          counters.linear_iterations +=
            linear.solve(a, rhs, norm, true, step, iteration);
          counters.linear_iterations +=
            linear.solve(b,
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
          const double slope = c * response;
          if (!(std::abs(slope) > 0.) || !std::isfinite(slope))
            throw RunError(
              "path following at load step " + std::to_string(step) +
              (load_point
                 ? ": the load point's displacement does not respond to "
                   "the load"
                 : ": the process zone's opening does not respond to the "
                   "load"));
          const double dt = (target - c * u - c * a) / slope;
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
            // Line search on (du, dt): the constraint holds after the
            // first iteration and c . du = 0, so any alpha keeps it.
            t_path += line_search(norm, t_path, dt) * dt;
          model.apply_dirichlet_values(t_path, u);
        }
      return t_path;
    }



    template <int dim>
    void
    NewtonSolver<dim>::undo_increment()
    {
      assembly_timer.stop();
      linear_timer.stop();
      model.profiler.stop(Profiler::Phase::linear_solve);
      u.zero_out_ghost_values();
      u = u_old;
      model.reset_material_state();
    }



    template <int dim>
    double
    NewtonSolver<dim>::stabilisation_ratio() const
    {
      if (!spring_set)
        return 0.;
      VectorType force(u);
      force -= u_old;
      force.scale(spring);
      const double load = f_ext.l2_norm();
      return load > 0. ? force.l2_norm() / load : 0.;
    }



    template class NewtonSolver<2>;
    template class NewtonSolver<3>;
  } // namespace solver
} // namespace plyfrac
