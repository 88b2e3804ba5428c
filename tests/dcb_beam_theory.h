// The load-opening curve of the small IM7/8552 DCB of tests.h
// (small_dcb_text(); 1 mm arms, a0 = 12 mm, 1 mm wide) reduced to the
// figures that modified beam theory predicts (mpi/dcb, application/dcb_3d).
#ifndef plyfrac_tests_dcb_beam_theory_h
#define plyfrac_tests_dcb_beam_theory_h

#include <plyfrac/solver/step_observer.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "tests.h"

namespace plyfrac_tests
{
  namespace dcb_beam_theory
  {
    /// IM7/8552 E11 (MPa), arm thickness H, width b, starter crack a0
    /// (mm), G_Ic (N/mm); E11 I (N mm^2) and chi H (mm, chi = 2.0216 from
    /// E11, E22, G13).
    const double E11 = 171420., H = 1., b = 1., a0 = 12., Gc = 0.277;
    const double EI = E11 * b * H * H * H / 12., chiH = 2.0216 * H;
    /// sqrt(G_c b E11 I) (N mm).
    const double root = std::sqrt(Gc * b * EI);

    /// What a run's reports give.
    struct Curve
    {
      /// Secant stiffness (N/mm) at the last state at or below 0.2 mm of
      /// opening, and that opening (mm).
      double stiffness = 0., delta_elastic = 0.;
      double peak = 0.;
      /// Mean of load / beam theory's load over the states beyond 0.75 mm
      /// of opening, and their number.
      double       mean_ratio    = 0.;
      unsigned int n_propagation = 0;
      /// Crack advance (mm) from the compliance of the last state, and
      /// its opening (mm).
      double advance = 0., last_opening = 0.;
    };

    /// Reduce @p reports with the opening and load of a report.
    template <int dim>
    Curve
    reduce(const std::vector<plyfrac::solver::StepReport<dim>> &reports,
           const std::function<double(const plyfrac::solver::StepReport<dim> &)>
             &opening_of,
           const std::function<double(const plyfrac::solver::StepReport<dim> &)>
             &load_of)
    {
      Curve  c;
      double ratio_sum = 0.;
      for (const auto &r : reports)
        {
          const double delta = opening_of(r), P = load_of(r);
          if (delta <= 0.2 + 1e-9 && delta > c.delta_elastic)
            {
              c.delta_elastic = delta;
              c.stiffness     = P / delta;
            }
          c.peak = std::max(c.peak, P);
          if (delta > 0.75)
            {
              const double lever = std::sqrt(3. * delta * EI / (2. * root));
              ratio_sum += P / (root / lever);
              ++c.n_propagation;
            }
        }
      c.mean_ratio   = ratio_sum / std::max(c.n_propagation, 1u);
      c.last_opening = opening_of(reports.back());
      const double C = c.last_opening / load_of(reports.back());
      c.advance      = std::cbrt(1.5 * EI * C) - chiH - a0;
      return c;
    }

    /// Beam theory's elastic stiffness 3 E11 I / (2 (a0 + chi H)^3) (N/mm)
    /// and peak sqrt(G_c b E11 I) / (a0 + chi H) (N).
    inline double
    elastic_stiffness()
    {
      return 3. * EI / (2. * std::pow(a0 + chiH, 3));
    }
    inline double
    peak_load()
    {
      return root / (a0 + chiH);
    }

    /**
     * The checks against beam theory: the elastic stiffness (within
     * @p stiffness_tolerance, printed to @p stiffness_digits), the peak
     * (3 %), the crack advance, the dissipated energy @p dissipated (mJ)
     * against G_c b x advance (2 %), and the mean load on the propagation
     * branch (5 %).
     */
    inline void
    check_curve(const Curve       &c,
                const double       dissipated,
                const double       stiffness_tolerance,
                const unsigned int stiffness_digits)
    {
      check("elastic stiffness taken at 0.15-0.2 mm of opening",
            c.delta_elastic > 0.15);
      // Path following may end a step a little beyond it (t >= t_step).
      check("the run reaches 0.9 mm of opening",
            c.last_opening >= 0.9 - 1e-9 && c.last_opening < 0.95);
      check_relative("elastic stiffness (N/mm)",
                     c.stiffness,
                     elastic_stiffness(),
                     stiffness_tolerance,
                     stiffness_digits);
      check_relative("peak load = sqrt(G_c b E11 I) / (a0 + chi H) (N)",
                     c.peak,
                     peak_load(),
                     0.03,
                     3);
      check_range(
        "crack advance from the compliance (mm)", c.advance, 1., 10., 2);
      check_relative("dissipated energy = G_c b x crack advance (mJ)",
                     dissipated,
                     Gc * b * c.advance,
                     0.02,
                     3);
      check("propagation states recorded", c.n_propagation >= 10);
      check_relative("mean load / beam theory on the propagation branch",
                     c.mean_ratio,
                     1.,
                     0.05,
                     2);
    }
  } // namespace dcb_beam_theory
} // namespace plyfrac_tests

#endif
