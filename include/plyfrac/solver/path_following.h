#ifndef plyfrac_solver_path_following_h
#define plyfrac_solver_path_following_h

#include <plyfrac/solver/newton.h>

namespace plyfrac
{
  namespace solver
  {
    /**
     * The path-following policy of a static run (Solver/Static/Path
     * following; doc/theory/foundation.md, "Static solver"): which increments
     * are solved by the bordered Newton (NewtonSolver::solve_bordered()) with
     * which constraint c . u = c . u_old + d, and how d adapts.
     *
     * - Crack opening: once a process zone of softening interface points
     *   exists, c . u is its mean opening; d starts at a twentieth of the
     *   zone's softening range per nominal step and adapts after each
     *   increment to about one load increment of t (within 1/200 and 1/5 of
     *   that range); an increment that overshoots the end of its load step
     *   by more than a quarter step is redone with a scaled d (three times
     *   in a row at most).
     * - Load point: c = (f_ext(T) - f_ext(0)) / |F(T) - F(0)| (the mean
     *   displacement of the load's points along the load) advances by
     *   Solver/Static/Load point displacement / Load steps per step; once a
     *   process zone exists (softening interface points or crack bands), c
     *   hands over to its opening, aimed at about one nominal step of the
     *   load point, so Newton follows the snap-back of brittle fracture.
     *   When the load factor falls below zero the structure has collapsed
     *   and the run ends at the last converged state.
     *
     * Crack opening follows first loading only: steps that unload, close
     * or reload up to the earlier maximum of the load level are load
     * controlled (elastic there, or in contact), so an open, close and
     * reopen history can be run (each turn on a step end).
     *
     * Without either, every increment is load controlled.
     */
    template <int dim>
    class PathFollowing
    {
    public:
      PathFollowing(SolidModel<dim> &model, const SolverParameters &parameters);

      /// The vectors on the model's current mesh (again after every
      /// refinement). Throws InputError if load-point control has no load
      /// that changes with t.
      void
      setup();

      /// True with Path following = load point.
      bool
      load_point_control() const
      {
        return load_point;
      }

      /// True once the load fell to zero (Outcome::collapsed).
      bool
      has_collapsed() const
      {
        return collapsed;
      }

      /// The load point's displacement c . @p u (mm).
      double
      load_point_displacement(const VectorType &u) const
      {
        return load_point_vector * u;
      }

      /// True while load step @p step is not done: t_done short of its end
      /// t_step, or with load-point control the load point short of its
      /// nominal displacement.
      bool
      step_unfinished(const unsigned int step,
                      const double       t_done,
                      const double       t_step) const;

      /// Choose the control of the next increment of load step @p step from
      /// the converged state @p u; returns true if it is solved by the
      /// bordered Newton.
      bool
      plan_increment(const VectorType &u, const unsigned int step);

      /// What a bordered increment came to.
      enum class Outcome
      {
        /// Converged at the load factor returned.
        converged,
        /// Overshot its load step: redo it (the model is reset).
        redo,
        /// The load fell to zero: the run ends at the converged state.
        collapsed,
        /// Passed the end of a step at which the load history turns (the
        /// model is reset): solve load controlled to the step's end.
        to_step_end
      };

      /**
       * Solve the increment planned by plan_increment() from the converged
       * (u_old, @p t_done) of load step @p step (ending at @p t_step) with
       * the increment size @p increment_size (s): returns the outcome and
       * sets @p t. Throws RunError like the Newton solves (the caller cuts
       * back).
       */
      Outcome
      solve_increment(NewtonSolver<dim> &newton,
                      const unsigned int step,
                      const double       t_done,
                      const double       t_step,
                      const double       increment_size,
                      double            &t,
                      NewtonCounters    &counters);

      /// The increment with its final state @p u was accepted.
      void
      accept(const VectorType &u);

      /// The vectors a checkpoint keeps: the last accepted state and the
      /// last increment (mm).
      std::vector<VectorType *>
      state_vectors()
      {
        return {&last_accepted, &last_increment};
      }

      /// The scalars a checkpoint keeps: the zone's opening increment, the
      /// control done, the overshoots, whether a state was accepted and
      /// whether the structure collapsed.
      std::vector<double>
      state() const
      {
        return {opening_per_step,
                control_done,
                double(overshoots),
                have_last_accepted ? 1. : 0.,
                collapsed ? 1. : 0.};
      }

      /// A restart: what state() gave.
      void
      restore(const std::vector<double> &state)
      {
        opening_per_step   = state.at(0);
        control_done       = state.at(1);
        overshoots         = state.at(2);
        have_last_accepted = state.at(3) != 0.;
        collapsed          = state.at(4) != 0.;
      }

    private:
      /// The first zone increment's opening (mm): the zone's opening per
      /// load point move along the last increment times one nominal step,
      /// else a twentieth of the zone's @p scale (mm).
      double
      first_zone_opening(const double scale) const;

      double
      bordered_increment(NewtonSolver<dim> &newton,
                         const unsigned int step,
                         const double       t_done,
                         const double       d_opening,
                         NewtonCounters    &counters);

      SolidModel<dim>        &model;
      const SolverParameters &prm;
      const bool              load_point;
      /// Solver/Static/Load point displacement (mm).
      const double control_total;
      const double nominal;
      /// c of the current increment (mm/mm) and the load point's c.
      VectorType opening, load_point_vector;
      /// d per nominal load step (mm).
      double opening_per_step;
      /// The load point's displacement at the last accepted increment.
      double control_done = 0.;
      /// The last accepted state and the increment that led to it (mm):
      /// when a process zone first appears, its opening per load point
      /// move along that increment sizes the first zone increment.
      VectorType last_accepted, last_increment;
      bool       have_last_accepted = false;
      /// Crack opening: per load step (entry step - 1), whether it is first
      /// loading (LoadingParameters::first_loading_steps(); the others are
      /// load controlled), and the start (s) of the run of first-loading
      /// steps it belongs to, below which a snap-back may not go.
      std::vector<bool>   first_loading;
      std::vector<double> segment_start;
      /// Increments in a row redone after an overshoot.
      unsigned int overshoots = 0;
      /// The plan of the current increment (load point: a process zone
      /// exists).
      bool zone      = false;
      bool collapsed = false;
    };
  } // namespace solver
} // namespace plyfrac

#endif
