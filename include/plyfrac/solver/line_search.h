#ifndef plyfrac_solver_line_search_h
#define plyfrac_solver_line_search_h

namespace plyfrac
{
  namespace solver
  {
    /**
     * Backtracking line search of a Newton step (Solver/Static/Line search
     * halvings): @p trial(alpha) sets the iterate u_base + alpha du,
     * evaluates its residual and returns the residual norm (N; infinity if
     * the evaluation failed). alpha = 1, 1/2, ... (at most @p halvings
     * halvings) until the norm falls below (1 - 1e-4 alpha) @p norm, the
     * norm before the step (Armijo); if none does, the alpha of the
     * smallest norm. The iterate (and the trial states of the model) are
     * left at the returned alpha.
     */
    template <typename Trial>
    double
    backtracking_line_search(const double       norm,
                             const unsigned int halvings,
                             const Trial       &trial)
    {
      double best_alpha = 1., best = trial(1.), alpha = 1.;
      if (!(best > (1. - 1e-4) * norm))
        return 1.;
      for (unsigned int halving = 0; halving < halvings; ++halving)
        {
          alpha *= 0.5;
          const double r = trial(alpha);
          if (!(r > (1. - 1e-4 * alpha) * norm))
            return alpha;
          if (r < best)
            {
              best       = r;
              best_alpha = alpha;
            }
        }
      if (best_alpha != alpha)
        trial(best_alpha);
      return best_alpha;
    }
  } // namespace solver
} // namespace plyfrac

#endif
