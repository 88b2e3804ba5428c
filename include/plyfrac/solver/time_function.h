#ifndef plyfrac_solver_time_function_h
#define plyfrac_solver_time_function_h

#include <deal.II/base/function_parser.h>

#include <memory>
#include <string>

namespace plyfrac
{
  namespace solver
  {
    /**
     * A load factor versus time t (s), parsed from one text:
     *  - "constant"                      1
     *  - "ramp(T)"                       t/T up to t = T, then 1
     *  - "triangle(t_peak, t_end)"       0 -> 1 at t_peak -> 0 at t_end
     *  - "smoothstep(T)"                 (1 - cos(pi t/T))/2 up to T, then 1
     *  - any other text: a muparser expression in t, e.g. "sin(2e5*t)".
     */
    class TimeFunction
    {
    public:
      /// Throws std::invalid_argument with a readable message.
      explicit TimeFunction(const std::string &text = "constant");

      double
      value(const double t) const;

      /// True if the factor may change in time (not "constant").
      bool
      depends_on_time() const;

      /// value(t) up to @p t_turn (s); beyond it the straight continuation
      /// with the slope just before @p t_turn: the history as path
      /// following sees it past a turn (PathFollowing).
      double
      value_continued(const double t, const double t_turn) const;

      /// True if the factor never both rises and falls over [0, @p t_end]
      /// (s), sampled at 4001 times.
      bool
      monotonic(const double t_end) const;

    private:
      enum class Kind
      {
        constant,
        ramp,
        triangle,
        smoothstep,
        expression
      } kind;
      double                                     t1 = 1., t2 = 1.;
      std::shared_ptr<dealii::FunctionParser<1>> expression;
    };
  } // namespace solver
} // namespace plyfrac

#endif
