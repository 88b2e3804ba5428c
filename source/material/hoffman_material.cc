#include <plyfrac/material/crack_direction.h>
#include <plyfrac/material/hoffman_material.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace plyfrac
{
  namespace material
  {
    namespace
    {
      const double sqrt_2_3 = std::sqrt(2. / 3.);

      /// One iterate (dlambda, dkappa) of the local Newton solve.
      struct Iterate
      {
        double  dlambda = 0.;
        double  dkappa  = 0.;
        double  s       = 1.;
        double  ds      = 0.;
        Matrix6 Q;
        Vector6 sigma;
        Vector6 a;
        double  norm_a = 0.;
        double  seq    = 0.;
        Vector6 n_eq;
        double  r1 = 0.;
        double  r2 = 0.;
      };

      /**
       * Algorithmic tangent D_ct of the return map at iterate @p x
       * (doc/theory/material.md, section 4), from linearising (C^-1 + dlambda
       * P) sigma + dlambda s p = e, r1 = 0, r2 = 0; at dlambda = 0 (Q = C) the
       * tangent of continued softening from a point on its surface.
       */
      Matrix6
      algorithmic_tangent(const Iterate &x, const Matrix6 &P, const Vector6 &p)
      {
        const Vector6   Qa  = x.Q * x.a;
        const Vector6   Qp  = x.Q * p;
        const Vector6   PQa = P * Qa;
        const Vector6   PQp = P * Qp;
        const double    c   = sqrt_2_3 * x.dlambda / x.norm_a;
        Eigen::Matrix2d M;
        M(0, 0) = x.a.dot(Qa);
        M(0, 1) = x.ds * (x.dlambda * x.a.dot(Qp) - x.sigma.dot(p) + 2. * x.s);
        M(1, 0) = -sqrt_2_3 * x.norm_a + c * x.a.dot(PQa);
        M(1, 1) = 1. + c * x.ds * (x.dlambda * x.a.dot(PQp) - x.a.dot(p));
        Eigen::Matrix<double, 2, 6> rhs;
        rhs.row(0) = Qa.transpose();                  // a^T Q (Q symmetric)
        rhs.row(1) = c * (x.Q * P * x.a).transpose(); // c a^T P Q
        const Eigen::Matrix<double, 2, 6> L = M.inverse() * rhs;
        return x.Q - Qa * L.row(0) - x.dlambda * x.ds * Qp * L.row(1);
      }
    } // namespace



    PlyStrengths
    PlyStrengths::scaled(const double factor) const
    {
      PlyStrengths s = *this;
      for (double *v :
           {&s.Xt, &s.Xc, &s.Yt, &s.Yc, &s.Zt, &s.Zc, &s.S12, &s.S23, &s.S31})
        *v *= factor;
      return s;
    }



    void
    PlyStrengths::check() const
    {
      const std::pair<const char *, double> entries[] = {{"Xt", Xt},
                                                         {"Xc", Xc},
                                                         {"Yt", Yt},
                                                         {"Yc", Yc},
                                                         {"Zt", Zt},
                                                         {"Zc", Zc},
                                                         {"S12", S12},
                                                         {"S23", S23},
                                                         {"S31", S31}};
      for (const auto &e : entries)
        if (!(e.second > 0.) || !std::isfinite(e.second))
          throw std::invalid_argument(std::string("The strength ") + e.first +
                                      " must be a positive number of MPa.");
    }



    double
    FractureEnergies::of(const FailureMode mode) const
    {
      switch (mode)
        {
          case FailureMode::fibre_tension:
            return fibre_tension;
          case FailureMode::fibre_compression:
            return fibre_compression;
          case FailureMode::matrix_compression:
            return matrix_compression;
          case FailureMode::shear:
            return shear;
          default:
            return matrix_tension;
        }
    }



    HoffmanMaterial::HoffmanMaterial(const HoffmanParameters &parameters)
        : parameters(parameters)
    {
      const PlyStrengths &f = parameters.strengths;
      f.check();
      C = parameters.elastic.stiffness();
      S = parameters.elastic.compliance();

      // Hoffman coefficients (seed eq. 1 in the normalised form, sigma0 = 1):
      // C1 (s2-s3)^2 + C2 (s3-s1)^2 + C3 (s1-s2)^2 + C4 s1 + C5 s2 + C6 s3
      //   + s23^2/S23^2 + s31^2/S31^2 + s12^2/S12^2 = 1.
      const double x = 1. / (f.Xt * f.Xc), y = 1. / (f.Yt * f.Yc),
                   z  = 1. / (f.Zt * f.Zc);
      const double C1 = 0.5 * (y + z - x), C2 = 0.5 * (z + x - y),
                   C3 = 0.5 * (x + y - z);
      P.setZero();
      P(0, 0) = 2. * (C2 + C3);
      P(1, 1) = 2. * (C1 + C3);
      P(2, 2) = 2. * (C1 + C2);
      P(0, 1) = P(1, 0) = -2. * C3;
      P(1, 2) = P(2, 1) = -2. * C1;
      P(0, 2) = P(2, 0) = -2. * C2;
      // Each shear stress with its own strength (doc/theory/material.md,
      // section 1, correction 1).
      P(3, 3) = 2. / (f.S12 * f.S12);
      P(4, 4) = 2. / (f.S23 * f.S23);
      P(5, 5) = 2. / (f.S31 * f.S31);
      p.setZero();
      p[0] = 1. / f.Xt - 1. / f.Xc;
      p[1] = 1. / f.Yt - 1. / f.Yc;
      p[2] = 1. / f.Zt - 1. / f.Zc;

      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
        P.topLeftCorner<3, 3>());
      if (eig.eigenvalues().minCoeff() <
          -1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff())
        throw std::invalid_argument(
          "The Hoffman surface with these strengths Xt, Xc, Yt, Yc, Zt, Zc "
          "is not convex (P0 indefinite); check the normal strengths.");
      if (!(parameters.residual_softening > 0. &&
            parameters.residual_softening < 1.))
        throw std::invalid_argument(
          "The residual softening factor must lie in (0, 1).");

      for (unsigned int m = 0; m < 7; ++m)
        w_star[m] = 0.;
      const FailureMode modes[5] = {FailureMode::fibre_tension,
                                    FailureMode::fibre_compression,
                                    FailureMode::matrix_tension,
                                    FailureMode::matrix_compression,
                                    FailureMode::shear};
      for (const FailureMode mode : modes)
        {
          Vector6 sigma = Vector6::Zero();
          switch (mode)
            {
              case FailureMode::fibre_tension:
                sigma[0] = f.Xt;
                break;
              case FailureMode::fibre_compression:
                sigma[0] = -f.Xc;
                break;
              case FailureMode::matrix_tension:
                sigma[1] = f.Yt;
                break;
              case FailureMode::matrix_compression:
                sigma[1] = -f.Yc;
                break;
              default:
                sigma[3] = f.S12;
            }
          const Vector6 a = flow_direction(sigma, 1.);
          w_star[static_cast<unsigned int>(mode)] =
            sigma.dot(a) / (sqrt_2_3 * a.norm());
        }
      w_star[0] =
        w_star[static_cast<unsigned int>(FailureMode::matrix_tension)];
      w_star[6] = w_star[0];

      // update_elastic() takes s_n = 1 + H kappa_n at kappa_n = 0: the
      // hardening branch, or (peak at kappa = 0) s_peak (1 - 0 / kappa_u),
      // the same number while every mode's kappa_u is positive and finite.
      pristine_softening_is_hardening =
        !parameters.softening || parameters.kappa_peak > 0.;
      if (parameters.softening && parameters.kappa_peak == 0.)
        {
          pristine_softening_is_hardening = true;
          for (const FailureMode mode : modes)
            {
              const double G = parameters.fracture_energies.of(mode);
              const double w = work_per_kappa(mode);
              if (!(G > 0. && std::isfinite(G) && w > 0. && std::isfinite(w)))
                pristine_softening_is_hardening = false;
            }
        }
    }



    Matrix6
    HoffmanMaterial::elastic_stiffness() const
    {
      return C;
    }



    double
    HoffmanMaterial::failure_index(const Vector6 &stress) const
    {
      return 0.5 * stress.dot(P * stress) + stress.dot(p);
    }



    double
    HoffmanMaterial::yield_function(const Vector6 &stress, const double s) const
    {
      return 0.5 * stress.dot(P * stress) + s * stress.dot(p) - s * s;
    }



    double
    HoffmanMaterial::equivalent_stress(const Vector6 &stress) const
    {
      const double l = stress.dot(p);
      const double D = l * l + 2. * stress.dot(P * stress);
      return 0.5 * (l + std::sqrt(std::max(D, 0.)));
    }



    Vector6
    HoffmanMaterial::flow_direction(const Vector6 &stress, const double s) const
    {
      return P * stress + s * p;
    }



    FailureMode
    HoffmanMaterial::select_failure_mode(const Vector6 &stress) const
    {
      const PlyStrengths &f = parameters.strengths;
      const double        r_fibre =
        (stress[0] >= 0. ? stress[0] / f.Xt : -stress[0] / f.Xc);
      const double r_t2          = (stress[1] >= 0. ? stress[1] / f.Yt : 0.),
                   r_t3          = (stress[2] >= 0. ? stress[2] / f.Zt : 0.);
      const double r_c2          = (stress[1] < 0. ? -stress[1] / f.Yc : 0.),
                   r_c3          = (stress[2] < 0. ? -stress[2] / f.Zc : 0.);
      const double r_tension     = std::max(r_t2, r_t3),
                   r_compression = std::max(r_c2, r_c3);
      const double r_shear       = std::sqrt(std::pow(stress[3] / f.S12, 2) +
                                       std::pow(stress[4] / f.S23, 2) +
                                       std::pow(stress[5] / f.S31, 2));
      FailureMode  mode          = (stress[0] >= 0. ? FailureMode::fibre_tension
                                                    : FailureMode::fibre_compression);
      double       r             = r_fibre;
      if (r_tension > r)
        {
          r    = r_tension;
          mode = FailureMode::matrix_tension;
        }
      if (r_compression > r)
        {
          r    = r_compression;
          mode = FailureMode::matrix_compression;
        }
      if (r_shear > r)
        mode = FailureMode::shear;
      return mode;
    }



    double
    HoffmanMaterial::work_per_kappa(const FailureMode mode) const
    {
      return w_star[static_cast<unsigned int>(mode)];
    }



    double
    HoffmanMaterial::strength(const FailureMode mode) const
    {
      const PlyStrengths &f = parameters.strengths;
      switch (mode)
        {
          case FailureMode::fibre_tension:
            return f.Xt;
          case FailureMode::fibre_compression:
            return f.Xc;
          case FailureMode::matrix_compression:
            return f.Yc;
          case FailureMode::shear:
            return f.S12;
          default:
            return f.Yt;
        }
    }



    double
    HoffmanMaterial::modulus(const FailureMode mode) const
    {
      switch (mode)
        {
          case FailureMode::fibre_tension:
          case FailureMode::fibre_compression:
            return 1. / S(0, 0);
          case FailureMode::shear:
            return 1. / S(3, 3);
          default:
            return 1. / S(1, 1);
        }
    }



    double
    HoffmanMaterial::max_characteristic_length(const FailureMode mode) const
    {
      if (!parameters.softening)
        return std::numeric_limits<double>::infinity();
      const double f = strength(mode);
      return 2. * modulus(mode) * parameters.fracture_energies.of(mode) /
             (f * f);
    }



    std::pair<double, double>
    HoffmanMaterial::softening_factor(const double      kappa,
                                      const FailureMode mode,
                                      const double      h) const
    {
      const double H = parameters.hardening_modulus;
      if (!parameters.softening)
        return {1. + H * kappa, H};
      const double kp = parameters.kappa_peak;
      if (kappa < kp)
        return {1. + H * kappa, H};
      const double s_peak  = 1. + H * kp;
      const double kappa_u = 2. * parameters.fracture_energies.of(mode) /
                             (h * work_per_kappa(mode) * s_peak);
      const double s = s_peak * (1. - (kappa - kp) / kappa_u);
      if (s <= parameters.residual_softening)
        return {parameters.residual_softening, 0.};
      return {s, -s_peak / kappa_u};
    }



    void
    HoffmanMaterial::finish_state(MaterialState &state,
                                  const double   s,
                                  const double   h) const
    {
      (void)h;
      state.softening     = s;
      state.failure_index = failure_index(state.stress);
      if (parameters.softening && state.kappa >= parameters.kappa_peak &&
          state.failure_mode != 0)
        {
          const double s_peak =
            1. + parameters.hardening_modulus * parameters.kappa_peak;
          state.fracture_indicator =
            std::min(1.,
                     std::max(0.,
                              (s_peak - s) /
                                (s_peak - parameters.residual_softening)));
        }
      else
        state.fracture_indicator = 0.;
      state.cracked = state.cracked || state.fracture_indicator >=
                                         parameters.crack_limit - 1e-12;
    }



    Matrix6
    HoffmanMaterial::softening_tangent(const Vector6    &sigma,
                                       const double      s,
                                       const FailureMode mode,
                                       const double      kappa,
                                       const double      h) const
    {
      Iterate x;
      x.s      = s;
      x.ds     = softening_factor(kappa, mode, h).second;
      x.Q      = C;
      x.sigma  = sigma;
      x.a      = P * sigma + s * p;
      x.norm_a = x.a.norm();
      return algorithmic_tangent(x, P, p);
    }



    MaterialResponse
    HoffmanMaterial::return_map(const Vector6       &total_strain_ply,
                                const MaterialState &old_state,
                                MaterialState       &new_state,
                                const double         h,
                                std::vector<double> *residual_history) const
    {
      MaterialResponse  response;
      const Vector6     e        = total_strain_ply - old_state.plastic_strain;
      const Vector6     sigma_tr = C * e;
      const FailureMode mode =
        (old_state.failure_mode != 0 ? old_state.mode()
                                     : select_failure_mode(sigma_tr));
      const double kappa_n = old_state.kappa;
      const double s_n     = softening_factor(kappa_n, mode, h).first;
      double       tol     = parameters.tolerance;

      const double seq_tr = equivalent_stress(sigma_tr);
      if (!std::isfinite(seq_tr))
        {
          response.converged      = false;
          response.failure_reason = "non-finite trial stress";
          return response;
        }
      if (seq_tr <= s_n * (1. + tol))
        {
          new_state        = old_state;
          new_state.stress = sigma_tr;
          finish_state(new_state, s_n, h);
          response.stress  = sigma_tr;
          response.tangent = C;
          // A softening point still on its surface (no strain increment
          // yet, as at the start of a load increment): the tangent of
          // continued softening, the algorithmic tangent below at dlambda
          // = 0, so that a Newton predictor sees the crack band soften
          // instead of reloading elastically. The stress is unchanged.
          if (old_state.failure_mode != 0 && seq_tr >= s_n * (1. - 1e-6))
            response.tangent =
              softening_tangent(sigma_tr, s_n, mode, kappa_n, h);
          return response;
        }

      // Round-off floor of r1 = 1 - s/sigma_eq: the stress is computed from
      // strains of size sigma_eq_trial, the residual compared with s.
      {
        const double s_floor =
          (parameters.softening ? parameters.residual_softening : s_n);
        const double eps = std::numeric_limits<double>::epsilon();
        tol              = std::max(tol, 8. * eps * seq_tr / s_floor);
        // e = eps - eps_p_n cancels when the plastic strain is large.
        const double stress_noise =
          C.cwiseAbs().maxCoeff() *
          (total_strain_ply.cwiseAbs().maxCoeff() +
           old_state.plastic_strain.cwiseAbs().maxCoeff());
        const double seq_noise =
          stress_noise *
          (p.cwiseAbs().sum() + std::sqrt(6. * P.cwiseAbs().maxCoeff()));
        tol = std::max(tol, 8. * eps * seq_noise / s_n);
      }

      // Local Newton on (dlambda, dkappa), dkappa = kappa - kappa_n.
      auto evaluate = [&](Iterate &x) {
        const auto sds = softening_factor(kappa_n + x.dkappa, mode, h);
        x.s            = sds.first;
        x.ds           = sds.second;
        x.Q.setZero();
        const Eigen::Matrix3d M =
          S.topLeftCorner<3, 3>() + x.dlambda * P.topLeftCorner<3, 3>();
        x.Q.topLeftCorner<3, 3>() = M.inverse();
        for (unsigned int i = 3; i < 6; ++i)
          x.Q(i, i) = 1. / (S(i, i) + x.dlambda * P(i, i));
        x.sigma           = x.Q * (e - x.dlambda * x.s * p);
        x.a               = P * x.sigma + x.s * p;
        x.norm_a          = x.a.norm();
        const double  l   = x.sigma.dot(p);
        const Vector6 Ps  = P * x.sigma;
        const double  D   = std::max(l * l + 2. * x.sigma.dot(Ps), 0.);
        const double  sqD = std::sqrt(D);
        x.seq             = 0.5 * (l + sqD);
        if (sqD > 0.)
          x.n_eq = 0.5 * (p + (l * p + 2. * Ps) / sqD);
        else
          x.n_eq = 0.5 * p;
        x.r1 = (x.seq > 0. ? 1. - x.s / x.seq : -1.);
        x.r2 = x.dkappa - sqrt_2_3 * x.dlambda * x.norm_a;
      };

      Iterate x;
      evaluate(x);
      // Scale of r2: estimate of dkappa from one step on r1 alone.
      double kappa_ref;
      {
        const Vector6 Qa  = x.Q * x.a;
        const double  J11 = -(x.s / (x.seq * x.seq)) * x.n_eq.dot(Qa);
        kappa_ref = std::max(sqrt_2_3 * std::abs(x.r1 / J11) * x.norm_a, 1e-14);
      }
      auto merit = [&](const Iterate &y) {
        return y.r1 * y.r1 + (y.r2 / kappa_ref) * (y.r2 / kappa_ref);
      };
      auto residual = [&](const Iterate &y) {
        return std::max(std::abs(y.r1), std::abs(y.r2) / kappa_ref);
      };

      bool         converged = false;
      unsigned int it        = 0;
      for (; it <= parameters.max_iterations; ++it)
        {
          if (residual_history)
            residual_history->push_back(residual(x));
          if (!std::isfinite(x.r1) || !std::isfinite(x.r2))
            break;
          if (it > 0 && std::abs(x.r1) <= tol &&
              std::abs(x.r2) <= tol * std::max(x.dkappa, 1e-14))
            {
              converged = true;
              break;
            }
          if (it == parameters.max_iterations)
            break;

          const Vector6   Qa  = x.Q * x.a;
          const Vector6   Qp  = x.Q * p;
          const Vector6   PQa = P * Qa;
          const Vector6   PQp = P * Qp;
          const double    c   = sqrt_2_3 * x.dlambda / x.norm_a;
          Eigen::Matrix2d J;
          J(0, 0) = -(x.s / (x.seq * x.seq)) * x.n_eq.dot(Qa);
          J(0, 1) = x.ds * (-1. / x.seq - (x.s / (x.seq * x.seq)) * x.dlambda *
                                            x.n_eq.dot(Qp));
          J(1, 0) = -sqrt_2_3 * x.norm_a + c * x.a.dot(PQa);
          J(1, 1) = 1. + c * x.ds * (x.dlambda * x.a.dot(PQp) - x.a.dot(p));
          const Eigen::Vector2d step =
            -J.partialPivLu().solve(Eigen::Vector2d(x.r1, x.r2));
          if (!std::isfinite(step[0]) || !std::isfinite(step[1]))
            break;

          // Keep dlambda >= 0 and dkappa >= 0; backtrack on the merit.
          double alpha = 1.;
          if (x.dlambda + step[0] < 0.)
            alpha = std::min(alpha, 0.5 * x.dlambda / -step[0]);
          if (x.dkappa + step[1] < 0.)
            alpha = std::min(alpha, 0.5 * x.dkappa / -step[1]);
          const double m0 = merit(x);
          Iterate      best;
          double       m_best     = std::numeric_limits<double>::max();
          bool         sufficient = false;
          for (unsigned int k = 0; k < 12; ++k)
            {
              Iterate y;
              y.dlambda = x.dlambda + alpha * step[0];
              y.dkappa  = x.dkappa + alpha * step[1];
              evaluate(y);
              const double m = merit(y);
              if (std::isfinite(m) && m < m_best)
                {
                  m_best = m;
                  best   = y;
                }
              if (std::isfinite(m) && m <= (1. - 1e-4 * alpha) * m0)
                {
                  sufficient = true;
                  break;
                }
              alpha *= 0.5;
            }
          if (m_best == std::numeric_limits<double>::max())
            break;
          x = best;
          if (!sufficient || alpha < 1. / 64.)
            break; // (almost) no descent: leave it to the bracketed solve
        }
      response.iterations = it;

      if (!converged)
        {
          // Fallback: nested, bracketed solve. For fixed dkappa, r1 = 0 is
          // solved for dlambda (safeguarded Newton, r1 is nearly linear in
          // dlambda); then g(dkappa) = r2 is bracketed on [0, hi] (g(0) < 0,
          // g grows linearly once s reaches s_res) and solved by Newton
          // with bisection, dg/ddkappa = J22 - J21 J12 / J11.
          unsigned int n_inner = 0;
          // Growth scale of dlambda while no upper bracket is known.
          const double dlambda_scale =
            1e-6 * e.norm() /
            std::max(flow_direction(sigma_tr, s_n).norm(),
                     std::numeric_limits<double>::min());
          auto solve_r1 = [&](Iterate &y) -> bool {
            double lo = 0., hi = std::numeric_limits<double>::infinity();
            y.dlambda = std::max(y.dlambda, 0.);
            evaluate(y);
            for (unsigned int k = 0; k < 200; ++k, ++n_inner)
              {
                if (!std::isfinite(y.r1))
                  return false;
                if (std::abs(y.r1) <= 0.1 * tol)
                  return true;
                if (y.r1 > 0.)
                  lo = y.dlambda;
                else
                  hi = y.dlambda;
                double next = -1.;
                if (y.seq > 0.)
                  {
                    const double J11 =
                      -(y.s / (y.seq * y.seq)) * y.n_eq.dot(y.Q * y.a);
                    if (J11 < 0.)
                      next = y.dlambda - y.r1 / J11;
                  }
                if (!(next > lo && next < hi))
                  next = (std::isfinite(hi) ? 0.5 * (lo + hi)
                                            : std::max(2. * lo, dlambda_scale));
                if (std::isfinite(hi) && hi - lo <= 1e-13 * hi)
                  return std::abs(y.r1) <= 1e3 * tol;
                y.dlambda = next;
                evaluate(y);
              }
            return false;
          };

          Iterate y;
          y.dkappa  = 0.;
          y.dlambda = 0.;
          bool   ok = solve_r1(y);
          double lo = 0., hi = std::numeric_limits<double>::infinity();
          for (unsigned int k = 0; ok && k < 200; ++k)
            {
              const double g = y.r2;
              if (std::abs(g) <= tol * std::max(y.dkappa, 1e-14) && k > 0)
                {
                  converged = true;
                  break;
                }
              if (g < 0.)
                lo = y.dkappa;
              else
                hi = y.dkappa;
              const Vector6 Qa  = y.Q * y.a;
              const Vector6 Qp  = y.Q * p;
              const double  c   = sqrt_2_3 * y.dlambda / y.norm_a;
              const double  J11 = -(y.s / (y.seq * y.seq)) * y.n_eq.dot(Qa);
              const double  J12 =
                y.ds * (-1. / y.seq -
                        (y.s / (y.seq * y.seq)) * y.dlambda * y.n_eq.dot(Qp));
              const double J21 = -sqrt_2_3 * y.norm_a + c * y.a.dot(P * Qa);
              const double J22 =
                1. + c * y.ds * (y.dlambda * y.a.dot(P * Qp) - y.a.dot(p));
              const double dg   = J22 - J21 * J12 / J11;
              double       next = y.dkappa - g / dg;
              if (!std::isfinite(next) || !(next > lo && next < hi))
                next = (std::isfinite(hi)
                          ? 0.5 * (lo + hi)
                          : std::max(2. * lo, lo + 2. * std::abs(g)));
              if (std::isfinite(hi) && hi - lo <= 1e-12 * hi)
                {
                  converged =
                    std::abs(g) <= 1e3 * tol * std::max(y.dkappa, 1e-14);
                  break;
                }
              y.dkappa = next;
              ok       = solve_r1(y);
            }
          response.iterations += n_inner;
          if (converged)
            x = y;
        }

      if (!converged)
        {
          response.converged = false;
          std::ostringstream msg;
          msg << "Hoffman return map did not converge in " << it
              << " iterations (r1 = " << x.r1 << ", r2 = " << x.r2 << ")";
          response.failure_reason = msg.str();
          return response;
        }

      response.tangent = algorithmic_tangent(x, P, p);
      response.stress  = x.sigma;

      new_state                   = old_state;
      const Vector6 dep           = x.dlambda * x.a;
      new_state.plastic_strain    = old_state.plastic_strain + dep;
      new_state.stress            = x.sigma;
      new_state.kappa             = kappa_n + x.dkappa;
      new_state.failure_mode      = static_cast<unsigned int>(mode);
      new_state.dissipated_energy = old_state.dissipated_energy +
                                    0.5 * (old_state.stress + x.sigma).dot(dep);
      finish_state(new_state, x.s, h);
      return response;
    }



    bool
    HoffmanMaterial::update_elastic(const Vector6       &total_strain_ply,
                                    const MaterialState &old_state,
                                    MaterialState       &new_state,
                                    const double         h,
                                    Vector6             &stress) const
    {
      // The arithmetic of return_map()'s elastic branch, in its order.
      if (old_state.kappa != 0. || old_state.failure_mode != 0 ||
          !pristine_softening_is_hardening)
        return false;
      const Vector6 e        = total_strain_ply - old_state.plastic_strain;
      const Vector6 sigma_tr = C * e;
      const double  s_n      = 1. + parameters.hardening_modulus * 0.;
      const double  seq_tr   = equivalent_stress(sigma_tr);
      if (!std::isfinite(seq_tr) ||
          !(seq_tr <= s_n * (1. + parameters.tolerance)))
        return false;
      new_state        = old_state;
      new_state.stress = sigma_tr;
      finish_state(new_state, s_n, h);
      stress = sigma_tr;
      return true;
    }



    MaterialResponse
    HoffmanMaterial::update(const Vector6       &total_strain_ply,
                            const MaterialState &old_state,
                            MaterialState       &new_state,
                            const double         h) const
    {
      MaterialResponse response =
        return_map(total_strain_ply, old_state, new_state, h);
      if (response.converged)
        return response;

      unsigned int  iterations = response.iterations;
      const Vector6 strain_n  = S * old_state.stress + old_state.plastic_strain;
      const Vector6 increment = total_strain_ply - strain_n;
      for (unsigned int level = 1; level <= parameters.max_substep_levels;
           ++level)
        {
          const unsigned int n     = 1u << level;
          MaterialState      state = old_state, next;
          bool               ok    = true;
          MaterialResponse   r;
          for (unsigned int k = 1; k <= n; ++k)
            {
              const Vector6 strain_k =
                (k == n ? total_strain_ply
                        : Vector6(strain_n + (double(k) / n) * increment));
              r = return_map(strain_k, state, next, h);
              iterations += r.iterations;
              if (!r.converged)
                {
                  ok = false;
                  break;
                }
              state = next;
            }
          if (ok)
            {
              new_state    = state;
              r.iterations = iterations;
              r.substeps   = n;
              return r;
            }
        }

      // Failure: keep the old state; stress and tangent stay finite.
      new_state           = old_state;
      response.stress     = old_state.stress;
      response.tangent    = C;
      response.converged  = false;
      response.iterations = iterations;
      response.substeps   = 1u << parameters.max_substep_levels;
      response.failure_reason += " (also with up to " +
                                 std::to_string(response.substeps) +
                                 " sub-steps)";
      return response;
    }



    std::string
    HoffmanMaterial::name() const
    {
      return "Hoffman";
    }



    std::vector<FailureMode>
    HoffmanMaterial::failure_modes() const
    {
      return {FailureMode::fibre_tension,
              FailureMode::fibre_compression,
              FailureMode::matrix_tension,
              FailureMode::matrix_compression,
              FailureMode::shear};
    }
    namespace
    {
      /// The strengths that weigh the tractions of a candidate crack plane.
      CrackPlaneStrengths
      plane_strengths(const HoffmanParameters &parameters)
      {
        const PlyStrengths &f = parameters.strengths;
        CrackPlaneStrengths strengths;
        strengths.Yt  = f.Yt;
        strengths.Zt  = f.Zt;
        strengths.S12 = f.S12;
        strengths.S31 = f.S31;
        strengths.S23 = f.S23;
        return strengths;
      }
    } // namespace



    CrackProperties
    HoffmanMaterial::crack_properties(const FailureMode mode) const
    {
      const PlyStrengths     &f = parameters.strengths;
      const FractureEnergies &G = parameters.fracture_energies;
      CrackProperties         p;
      p.shear_strength = f.S12;
      p.shear_modulus  = parameters.elastic.G12;
      if (mode == FailureMode::fibre_tension ||
          mode == FailureMode::fibre_compression)
        {
          const bool tension = mode == FailureMode::fibre_tension;
          p.normal_strength  = tension ? f.Xt : f.Xc;
          p.mode_I_energy    = G.of(mode);
          p.mode_II_energy   = G.of(mode);
          p.normal_modulus   = parameters.elastic.E1;
          p.sign             = tension ? 1. : -1.;
          return p;
        }
      p.normal_strength = f.Yt;
      p.mode_I_energy   = G.matrix_tension;
      p.mode_II_energy  = mode == FailureMode::matrix_compression
                            ? G.matrix_compression
                            : G.shear;
      p.normal_modulus  = parameters.elastic.E2;
      return p;
    }



    FailureMode
    HoffmanMaterial::onset_mode(const Vector6 &stress) const
    {
      return select_failure_mode(stress);
    }



    Eigen::Vector3d
    HoffmanMaterial::onset_normal(const FailureMode mode,
                                  const Vector6    &stress) const
    {
      return crack_plane_normal(mode, stress, plane_strengths(parameters));
    }



    Eigen::Vector3d
    HoffmanMaterial::onset_normal_in_plane(const FailureMode      mode,
                                           const Vector6         &stress,
                                           const Eigen::Vector3d &u,
                                           const Eigen::Vector3d &v) const
    {
      return crack_plane_normal_in_plane(
        mode, stress, plane_strengths(parameters), u, v);
    }



    Matrix6
    HoffmanMaterial::localisation_tangent(const Vector6    &stress,
                                          const FailureMode mode,
                                          const double      h) const
    {
      const double s_peak =
        1. + parameters.hardening_modulus * parameters.kappa_peak;
      return softening_tangent(stress, s_peak, mode, parameters.kappa_peak, h);
    }
  } // namespace material
} // namespace plyfrac
