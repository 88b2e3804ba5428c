#include <plyfrac/base/error_text.h>
#include <plyfrac/base/stream_capture.h>
#include <plyfrac/solver/time_function.h>

#include <deal.II/base/point.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    namespace
    {
      /// The numbers inside "name(a, b)", or false if @p text is not that.
      bool
      match_call(const std::string   &text,
                 const std::string   &name,
                 std::vector<double> &arguments)
      {
        const std::string t = dealii::Utilities::trim(text);
        if (t.rfind(name + "(", 0) != 0 || t.back() != ')')
          return false;
        const std::string inside =
          t.substr(name.size() + 1, t.size() - name.size() - 2);
        try
          {
            arguments = dealii::Utilities::string_to_double(
              dealii::Utilities::split_string_list(inside));
          }
        catch (...)
          {
            throw std::invalid_argument("cannot read the arguments of '" + t +
                                        "'");
          }
        return true;
      }
    } // namespace



    TimeFunction::TimeFunction(const std::string &text)
    {
      std::vector<double> a;
      const std::string   t = dealii::Utilities::trim(text);
      if (t == "constant" || t.empty())
        kind = Kind::constant;
      else if (match_call(t, "ramp", a))
        {
          if (a.size() != 1 || !(a[0] > 0.))
            throw std::invalid_argument("ramp(T) needs one time T > 0 (s)");
          kind = Kind::ramp;
          t1   = a[0];
        }
      else if (match_call(t, "smoothstep", a))
        {
          if (a.size() != 1 || !(a[0] > 0.))
            throw std::invalid_argument("smoothstep(T) needs one time T > 0 "
                                        "(s)");
          kind = Kind::smoothstep;
          t1   = a[0];
        }
      else if (match_call(t, "triangle", a))
        {
          if (a.size() != 2 || !(a[0] > 0.) || !(a[1] > a[0]))
            throw std::invalid_argument("triangle(t_peak, t_end) needs "
                                        "0 < t_peak < t_end (s)");
          kind = Kind::triangle;
          t1   = a[0];
          t2   = a[1];
        }
      else
        {
          kind       = Kind::expression;
          expression = std::make_shared<dealii::FunctionParser<1>>(1);
          // muParser's own dump of a parse error goes to std::cerr: only
          // its reason, in our message.
          StreamCapture muted;
          try
            {
              expression->initialize("t", t, {});
              expression->value(dealii::Point<1>(0.));
            }
          catch (const std::exception &e)
            {
              throw std::invalid_argument(
                "'" + t +
                "' is neither constant, ramp(T), triangle(t_peak, t_end), "
                "smoothstep(T) nor a valid expression in t (" +
                parser_error_reason(e.what()) + ")");
            }
        }
    }



    double
    TimeFunction::value(const double t) const
    {
      switch (kind)
        {
          case Kind::constant:
            return 1.;
          case Kind::ramp:
            return std::min(std::max(t / t1, 0.), 1.);
          case Kind::smoothstep:
            return t <= 0.   ? 0.
                   : t >= t1 ? 1.
                             : 0.5 * (1. - std::cos(M_PI * t / t1));
          case Kind::triangle:
            if (t <= 0. || t >= t2)
              return 0.;
            return t < t1 ? t / t1 : (t2 - t) / (t2 - t1);
          case Kind::expression:
            return expression->value(dealii::Point<1>(t));
        }
      return 0.;
    }



    bool
    TimeFunction::depends_on_time() const
    {
      return kind != Kind::constant;
    }



    double
    TimeFunction::value_continued(const double t, const double t_turn) const
    {
      if (!(t > t_turn))
        return value(t);
      const double dt    = 1e-7 * std::max(1., std::abs(t_turn));
      const double slope = (value(t_turn) - value(t_turn - dt)) / dt;
      return value(t_turn) + slope * (t - t_turn);
    }



    bool
    TimeFunction::monotonic(const double t_end) const
    {
      // Sampled: a reversal shorter than t_end / 4000 goes unseen.
      const unsigned int  n = 4000;
      std::vector<double> h(n + 1);
      double              largest = 0.;
      for (unsigned int i = 0; i <= n; ++i)
        {
          h[i]    = value(t_end * i / n);
          largest = std::max(largest, std::abs(h[i]));
        }
      const double tolerance = 1e-12 * largest;
      bool         rises = false, falls = false;
      for (unsigned int i = 0; i < n; ++i)
        {
          rises = rises || h[i + 1] > h[i] + tolerance;
          falls = falls || h[i + 1] < h[i] - tolerance;
        }
      return !(rises && falls);
    }
  } // namespace solver
} // namespace plyfrac
