#ifndef plyfrac_solver_increment_control_h
#define plyfrac_solver_increment_control_h

#include <plyfrac/base/input_error.h>

#include <algorithm>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /**
     * The size of the load increments of a static run: each nominal load
     * step (T / N) is reached by one or more increments; an increment whose
     * solve fails is undone and halved (at most Solver/Static/Max cut-backs
     * times within a load step), and after a quick convergence (at most
     * four Newton iterations) the increment doubles again, up to the
     * nominal step.
     */
    class IncrementControl
    {
    public:
      IncrementControl(const double nominal, const unsigned int max_cutbacks)
          : nominal(nominal)
          , max_cutbacks(max_cutbacks)
          , current(nominal)
      {}

      /// The nominal step (s) and the size of the next increment (s).
      double
      nominal_step() const
      {
        return nominal;
      }

      double
      size() const
      {
        return current;
      }

      /// A new load step: its cut-backs count from zero.
      void
      start_step()
      {
        cuts = 0;
      }

      /// The increment failed with @p failure: halve the next one, or
      /// rethrow the failure (with the count) after Max cut-backs.
      void
      cut_back(const RunError &failure)
      {
        if (cuts >= max_cutbacks)
          throw RunError(std::string(failure.what()) + " (after " +
                         std::to_string(cuts) +
                         " cut-backs of the load increment)");
        current *= 0.5;
        ++cuts;
        ++total;
      }

      /// The increment converged in @p newton_iterations.
      /// Halve the increment to redo it finer (not a failure: no cut-back
      /// counted) if it is larger than the nominal step / @p divisions;
      /// returns whether it was halved.
      bool
      refine(const unsigned int divisions)
      {
        if (current <= nominal / divisions * (1. + 1e-12))
          return false;
        current *= 0.5;
        ++refinements;
        return true;
      }

      unsigned int
      n_refinements() const
      {
        return refinements;
      }

      void
      converged(const unsigned int newton_iterations)
      {
        if (newton_iterations <= 4)
          current = std::min(2. * current, nominal);
      }

      /// Cut-backs of the run.
      unsigned int
      n_cutbacks() const
      {
        return total;
      }

      /// The increment size and the counts, for a checkpoint.
      std::vector<double>
      state() const
      {
        return {current, double(total), double(refinements)};
      }

      /// A restart: what state() gave.
      void
      restore(const std::vector<double> &state)
      {
        current     = state.at(0);
        total       = state.at(1);
        refinements = state.at(2);
      }

    private:
      const double       nominal;
      const unsigned int max_cutbacks;
      double             current;
      unsigned int       cuts        = 0;
      unsigned int       total       = 0;
      unsigned int       refinements = 0;
    };
  } // namespace solver
} // namespace plyfrac

#endif
