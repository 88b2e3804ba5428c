#include <plyfrac/material/crack_direction.h>
#include <plyfrac/material/smeared_crack.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace plyfrac
{
  namespace material
  {
    namespace
    {
      /**
       * The 6x3 map N of an opening w to the Voigt crack strain
       * sym(n (x) w) (engineering shear); N^T sigma is the traction on n.
       */
      Eigen::Matrix<double, 6, 3>
      opening_to_strain(const Eigen::Vector3d &n)
      {
        Eigen::Matrix<double, 6, 3> N = Eigen::Matrix<double, 6, 3>::Zero();
        N(0, 0)                       = n[0];
        N(1, 1)                       = n[1];
        N(2, 2)                       = n[2];
        N(3, 0)                       = n[1];
        N(3, 1)                       = n[0];
        N(4, 1)                       = n[2];
        N(4, 2)                       = n[1];
        N(5, 0)                       = n[2];
        N(5, 2)                       = n[0];
        return N;
      }


      /**
       * The map from the opening w to h times the crack strain: sym(n (x) w)
       * for a band, sym(b (x) w) for a crack embedded in its cell (b = h
       * grad(phi), doc/theory/material.md, section 8, "Embedded in its
       * cell").
       */
      Eigen::Matrix<double, 6, 3>
      crack_strain_map(const MaterialState &state, const Eigen::Vector3d &n)
      {
        return opening_to_strain(state.crack_strain_direction.squaredNorm() > 0.
                                   ? state.crack_strain_direction
                                   : n);
      }
    } // namespace



    CrackLaw::CrackLaw(const Eigen::Vector3d &n,
                       const double           sign,
                       const double           N,
                       const double           S,
                       const double           G_I,
                       const double           G_II,
                       const double           eta,
                       const double           K)
        : n(n)
        , sign(sign)
        , N(N)
        , S(S)
        , G_I(G_I)
        , G_II(G_II)
        , eta(eta)
        , K(K)
    {}



    std::pair<double, double>
    CrackLaw::onset_opening(const double B) const
    {
      // Camanho-Davila: delta_0 = N S / (K sqrt((1 - B) S^2 + B N^2)).
      const double q2     = (1. - B) * S * S + B * N * N;
      const double delta0 = N * S / (K * std::sqrt(q2));
      return {delta0, -delta0 * (N * N - S * S) / (2. * q2)};
    }



    double
    CrackLaw::fracture_energy(const double B) const
    {
      return G_I + (G_II - G_I) * std::pow(B, eta);
    }



    double
    CrackLaw::progress(const double d, const double B) const
    {
      const double delta0 = onset_opening(B).first;
      const double deltaf = 2. * fracture_energy(B) / (K * delta0);
      return delta0 * d / (deltaf - d * (deltaf - delta0));
    }



    CrackLawResponse
    CrackLaw::evaluate(const Eigen::Vector3d &w, const double old_damage) const
    {
      CrackLawResponse      r;
      const double          w_n       = w.dot(n);
      const double          opened    = sign * w_n; // > 0: the crack opens
      const double          a         = std::max(opened, 0.);
      const double          c         = std::min(opened, 0.);
      const Eigen::Vector3d w_s       = w - w_n * n;
      const double          b2        = w_s.squaredNorm();
      const double          delta     = std::sqrt(a * a + b2);
      const double          B         = delta > 0. ? b2 / (delta * delta) : 0.;
      const auto [delta0, ddelta0_dB] = onset_opening(B);
      const double G_c                = fracture_energy(B);
      const double dG_c_dB =
        B > 0. ? eta * (G_II - G_I) * std::pow(B, eta - 1.) : 0.;
      const double deltaf = 2. * G_c / (K * delta0);
      const double ddeltaf_dB =
        2. * dG_c_dB / (K * delta0) - deltaf * ddelta0_dB / delta0;
      r.mode_mix          = B;
      r.effective_opening = delta;
      r.onset_opening     = delta0;
      r.final_opening     = deltaf;
      r.fracture_energy   = G_c;

      double trial = 0.;
      if (delta > delta0)
        trial =
          std::min(deltaf * (delta - delta0) / (delta * (deltaf - delta0)),
                   max_damage);
      const bool   loading = trial > old_damage && trial < max_damage;
      const double d       = std::max(old_damage, trial);
      r.damage             = d;

      // t = K (1 - d) (w_s + sign a n) + K sign c n.
      const Eigen::Vector3d active = w_s + sign * a * n;
      r.traction                   = K * (1. - d) * active + K * sign * c * n;
      const Eigen::Matrix3d nn     = n * n.transpose();
      r.stiffness = K * (1. - d) * (Eigen::Matrix3d::Identity() - nn) +
                    K * (opened > 0. ? 1. - d : 1.) * nn;
      if (loading)
        {
          const Eigen::Vector3d ddelta_dw = active / delta;
          const Eigen::Vector3d dB_dw =
            (2. * w_s - 2. * B * active) / (delta * delta);
          const double span      = deltaf - delta0;
          const double dd_ddelta = deltaf * delta0 / (delta * delta * span);
          const double dd_ddelta0 =
            deltaf * (delta - deltaf) / (delta * span * span);
          const double dd_ddeltaf =
            -(delta - delta0) * delta0 / (delta * span * span);
          const Eigen::Vector3d dd_dw =
            dd_ddelta * ddelta_dw +
            (dd_ddelta0 * ddelta0_dB + dd_ddeltaf * ddeltaf_dB) * dB_dw;
          r.stiffness -= K * active * dd_dw.transpose();
        }
      return r;
    }



    SmearedCrackMaterial::SmearedCrackMaterial(
      std::shared_ptr<const MaterialModel> criterion,
      const SmearedCrackParameters        &parameters)
        : criterion(std::move(criterion))
        , parameters(parameters)
    {
      if (!(parameters.penalty_factor >= 10.))
        throw std::invalid_argument(
          "The crack penalty factor must be at least 10 (dimensionless).");
      if (!(parameters.mixed_mode_exponent > 0.))
        throw std::invalid_argument(
          "The mixed-mode exponent must be positive (dimensionless).");
      C = this->criterion->elastic_stiffness();
    }



    bool
    SmearedCrackMaterial::places_cracks() const
    {
      return true;
    }



    Matrix6
    SmearedCrackMaterial::elastic_stiffness() const
    {
      return C;
    }



    double
    SmearedCrackMaterial::failure_index(const Vector6 &stress) const
    {
      return criterion->failure_index(stress);
    }



    CrackProperties
    SmearedCrackMaterial::crack_properties(const FailureMode mode) const
    {
      return criterion->crack_properties(mode);
    }



    FailureMode
    SmearedCrackMaterial::onset_mode(const Vector6 &stress) const
    {
      return criterion->onset_mode(stress);
    }



    Eigen::Vector3d
    SmearedCrackMaterial::onset_normal(const FailureMode mode,
                                       const Vector6    &stress) const
    {
      return criterion->onset_normal(mode, stress);
    }



    Eigen::Vector3d
    SmearedCrackMaterial::onset_normal_in_plane(const FailureMode      mode,
                                                const Vector6         &stress,
                                                const Eigen::Vector3d &u,
                                                const Eigen::Vector3d &v) const
    {
      return criterion->onset_normal_in_plane(mode, stress, u, v);
    }



    Matrix6
    SmearedCrackMaterial::localisation_tangent(const Vector6    &stress,
                                               const FailureMode mode,
                                               const double      h) const
    {
      return criterion->localisation_tangent(stress, mode, h);
    }



    double
    SmearedCrackMaterial::max_characteristic_length(
      const FailureMode mode) const
    {
      const CrackProperties p = crack_properties(mode);
      if (!(p.normal_strength > 0.) || !(p.shear_strength > 0.))
        return std::numeric_limits<double>::infinity();
      return std::min(2. * p.normal_modulus * p.mode_I_energy /
                        (p.normal_strength * p.normal_strength),
                      2. * p.shear_modulus * p.mode_II_energy /
                        (p.shear_strength * p.shear_strength));
    }



    Eigen::Vector3d
    SmearedCrackMaterial::fibre_crack_normal(const MaterialState &state) const
    {
      if (state.crack_normal.squaredNorm() > 0.)
        return state.crack_normal;
      return onset_normal(state.mode(), state.stress);
    }



    std::string
    SmearedCrackMaterial::name() const
    {
      return criterion->name() + ", smeared crack";
    }



    std::vector<FailureMode>
    SmearedCrackMaterial::failure_modes() const
    {
      return criterion->failure_modes();
    }



    CrackLaw
    SmearedCrackMaterial::crack_law(const MaterialState &state,
                                    const double         h) const
    {
      const Eigen::Vector3d &n   = state.crack_normal;
      const CrackProperties  p   = crack_properties(state.mode());
      const double           E_n = n.dot(acoustic_tensor(C, n, n) * n);
      return CrackLaw(n,
                      state.crack_sign,
                      state.crack_normal_strength,
                      state.crack_shear_strength,
                      p.mode_I_energy,
                      p.mode_II_energy,
                      parameters.mixed_mode_exponent,
                      parameters.penalty_factor * E_n / h);
    }



    MaterialResponse
    SmearedCrackMaterial::update(const Vector6       &strain,
                                 const MaterialState &old_state,
                                 MaterialState       &new_state,
                                 const double         h) const
    {
      return update_impl(strain, old_state, new_state, h, nullptr);
    }



    bool
    SmearedCrackMaterial::update_elastic(const Vector6       &strain,
                                         const MaterialState &old_state,
                                         MaterialState       &new_state,
                                         const double,
                                         Vector6 &stress) const
    {
      // The arithmetic of update_impl()'s intact branch.
      if (old_state.failure_mode != 0)
        return false;
      const Vector6 sigma_trial = C * strain;
      const double  index       = onset_index(sigma_trial, old_state);
      if (!(index < 1.))
        return false;
      new_state               = old_state;
      new_state.failure_index = index;
      new_state.stress        = sigma_trial;
      stress                  = sigma_trial;
      return true;
    }



    MaterialResponse
    SmearedCrackMaterial::update_with_onset_normal(
      const Vector6         &strain,
      const MaterialState   &old_state,
      MaterialState         &new_state,
      const double           h,
      const Eigen::Vector3d &normal) const
    {
      return update_impl(strain, old_state, new_state, h, &normal);
    }



    double
    SmearedCrackMaterial::onset_index(const Vector6       &sigma,
                                      const MaterialState &state) const
    {
      const double f = criterion->failure_index(sigma);
      if (state.failure_mode != 0 || state.crack_normal.squaredNorm() == 0.)
        return f;
      const Eigen::Vector3d n  = state.crack_normal.normalized();
      const CrackProperties p  = crack_properties(onset_mode(sigma));
      const Eigen::Vector3d t  = opening_to_strain(n).transpose() * sigma;
      const double          tn = std::max(p.sign * t.dot(n), 0.);
      const double          ts = (t - t.dot(n) * n).norm();
      return std::max(f,
                      std::pow(tn / p.normal_strength, 2) +
                        std::pow(ts / p.shear_strength, 2));
    }



    double
    SmearedCrackMaterial::onset_fraction(const Vector6       &e_old,
                                         const Vector6       &e_new,
                                         const MaterialState &state) const
    {
      const auto index = [&](const double a) {
        return onset_index(C * (e_old + a * (e_new - e_old)), state);
      };
      if (index(0.) >= 1.)
        return 0.;
      double lo = 0., hi = 1.;
      for (unsigned int i = 0; i < 60; ++i)
        {
          const double mid            = 0.5 * (lo + hi);
          (index(mid) < 1. ? lo : hi) = mid;
        }
      return hi;
    }



    Vector6
    SmearedCrackMaterial::onset_stress(const Vector6       &strain,
                                       const MaterialState &old_state) const
    {
      if (old_state.failure_mode != 0)
        return old_state.stress;
      const Vector6 e_old = C.ldlt().solve(old_state.stress);
      return C * (e_old +
                  onset_fraction(e_old, strain, old_state) * (strain - e_old));
    }



    void
    SmearedCrackMaterial::open_crack(MaterialState         &state,
                                     const Vector6         &sigma,
                                     const Eigen::Vector3d *normal) const
    {
      const FailureMode mode = onset_mode(sigma);
      state.failure_mode     = static_cast<unsigned int>(mode);
      Eigen::Vector3d n      = normal ? *normal : onset_normal(mode, sigma);
      n.normalize();
      const CrackProperties p = crack_properties(mode);
      // Traction on the crack at onset, its opening and sliding parts.
      const Eigen::Vector3d t  = crack_strain_map(state, n).transpose() * sigma;
      const double          tn = std::max(p.sign * t.dot(n), 0.);
      const double          ts = (t - t.dot(n) * n).norm();
      // The crack's strengths scaled so that the onset traction lies on
      // its quadratic criterion (never below 1e-3 of the material's).
      const double scale =
        std::max(std::sqrt(std::pow(tn / p.normal_strength, 2) +
                           std::pow(ts / p.shear_strength, 2)),
                 1e-3);
      state.crack_normal          = n;
      state.crack_sign            = p.sign;
      state.crack_normal_strength = scale * p.normal_strength;
      state.crack_shear_strength  = scale * p.shear_strength;
      state.crack_opening.setZero();
      state.damage            = 0.;
      state.dissipated_energy = 0.;
    }



    MaterialResponse
    SmearedCrackMaterial::update_impl(const Vector6         &strain,
                                      const MaterialState   &old_state,
                                      MaterialState         &new_state,
                                      const double           h,
                                      const Eigen::Vector3d *normal) const
    {
      new_state = old_state;
      if (old_state.failure_mode == 0)
        {
          const Vector6 sigma_trial = C * strain;
          new_state.failure_index   = onset_index(sigma_trial, old_state);
          if (new_state.failure_index < 1.)
            {
              MaterialResponse r;
              r.stress         = sigma_trial;
              r.tangent        = C;
              new_state.stress = sigma_trial;
              return r;
            }
          // Onset within this step: the crack is fixed at the stress where
          // the elastic path from the old state meets the failure surface.
          const Vector6 e_old        = C.ldlt().solve(old_state.stress);
          const auto    onset_update = [&](const Vector6         &e,
                                        const Eigen::Vector3d *n,
                                        MaterialState         &state) {
            const double  a     = onset_fraction(e_old, e, old_state);
            MaterialState onset = old_state;
            open_crack(onset, C * (e_old + a * (e - e_old)), n);
            return solve_crack(e, onset, state, h);
          };
          MaterialResponse r = onset_update(strain, normal, new_state);
          if (!r.converged)
            return r;
          // The onset point, and with it the crack's strengths, moves with
          // the strain: the tangent of this one step is the central
          // difference of the whole onset update (same normal).
          const Eigen::Vector3d n     = new_state.crack_normal;
          const double          delta = 1e-8;
          for (unsigned int j = 0; j < 6; ++j)
            {
              Vector6 e_plus = strain, e_minus = strain;
              e_plus[j] += delta;
              e_minus[j] -= delta;
              MaterialState          scratch;
              const MaterialResponse plus  = onset_update(e_plus, &n, scratch);
              const MaterialResponse minus = onset_update(e_minus, &n, scratch);
              if (plus.converged && minus.converged)
                r.tangent.col(j) = (plus.stress - minus.stress) / (2. * delta);
            }
          return r;
        }
      return solve_crack(strain, old_state, new_state, h);
    }



    MaterialResponse
    SmearedCrackMaterial::solve_crack(const Vector6       &strain,
                                      const MaterialState &base,
                                      MaterialState       &new_state,
                                      const double         h) const
    {
      MaterialResponse                  result;
      const Eigen::Vector3d            &n     = base.crack_normal;
      const Eigen::Matrix<double, 6, 3> Nw    = crack_strain_map(base, n);
      const CrackLaw                    law   = crack_law(base, h);
      const Eigen::Matrix3d             A     = Nw.transpose() * C * Nw;
      const Eigen::Vector3d             t_e   = Nw.transpose() * (C * strain);
      const double                      scale = std::max(
        {base.crack_normal_strength, base.crack_shear_strength, t_e.norm()});

      // Local Newton on the opening w: R(w) = t_e - A w / h - t(w) = 0,
      // with backtracking on |R|.
      const auto residual = [&](const Eigen::Vector3d &w,
                                CrackLawResponse      &law_response) {
        law_response = law.evaluate(w, base.damage);
        return Eigen::Vector3d(t_e - A * w / h - law_response.traction);
      };
      // Starts: the old opening, then (a snap-back at the point can hide
      // the solution from it) the opening of a fully cracked point.
      Eigen::Vector3d full = h * A.fullPivLu().solve(t_e);
      if (base.crack_sign * full.dot(n) < 0.)
        full = (A / h + law.evaluate(Eigen::Vector3d::Zero(), 1.).stiffness)
                 .fullPivLu()
                 .solve(t_e);
      const Eigen::Vector3d starts[2] = {base.crack_opening, full};
      Eigen::Vector3d       w;
      CrackLawResponse      lr;
      Eigen::Vector3d       R;
      bool                  converged = false;
      unsigned int          it        = 0;
      for (unsigned int start = 0; start < 2 && !converged; ++start)
        {
          w         = starts[start];
          R         = residual(w, lr);
          converged = R.norm() <= parameters.tolerance * scale;
          for (unsigned int k = 0; !converged && k < parameters.max_iterations;
               ++k, ++it)
            {
              const Eigen::Matrix3d J    = A / h + lr.stiffness;
              const Eigen::Vector3d dw   = J.fullPivLu().solve(R);
              double                step = 1.;
              CrackLawResponse      trial_response;
              Eigen::Vector3d       R_trial = residual(w + dw, trial_response);
              for (unsigned int k = 0; k < 30 && R_trial.norm() > R.norm(); ++k)
                {
                  step *= 0.5;
                  R_trial = residual(w + step * dw, trial_response);
                }
              w += step * dw;
              R         = R_trial;
              lr        = trial_response;
              converged = R.norm() <= parameters.tolerance * scale;
            }
        }
      result.iterations = it;
      if (!converged || !std::isfinite(R.norm()))
        {
          result.converged = false;
          result.failure_reason =
            "the smeared crack's local equilibrium did not converge (|R| = " +
            std::to_string(R.norm()) + " MPa after " + std::to_string(it) +
            " iterations)";
          new_state      = base;
          result.stress  = base.stress;
          result.tangent = C;
          return result;
        }

      const Vector6 crack_strain = Nw * w / h;
      const Vector6 sigma        = C * (strain - crack_strain);
      // D = C - C N (A + h dt/dw)^{-1} N^T C: the exact derivative.
      const Eigen::Matrix3d             M  = A + h * lr.stiffness;
      const Eigen::Matrix<double, 6, 3> CN = C * Nw;
      result.stress                        = sigma;
      result.tangent = C - CN * M.fullPivLu().solve(CN.transpose());

      new_state                = base;
      new_state.stress         = sigma;
      new_state.plastic_strain = crack_strain;
      new_state.crack_opening  = w;
      new_state.damage         = lr.damage;
      new_state.dissipated_energy =
        base.dissipated_energy + lr.fracture_energy *
                                   (law.progress(lr.damage, lr.mode_mix) -
                                    law.progress(base.damage, lr.mode_mix)) /
                                   h;
      new_state.kappa              = std::max(base.kappa, lr.effective_opening);
      new_state.softening          = 1. - lr.damage;
      new_state.fracture_indicator = lr.damage;
      new_state.cracked =
        base.cracked ||
        lr.damage >= std::min(parameters.crack_limit, CrackLaw::max_damage);
      new_state.failure_index = criterion->failure_index(sigma);
      return result;
    }
  } // namespace material
} // namespace plyfrac
