#include <plyfrac/interface/brittle_release_law.h>
#include <plyfrac/interface/extrinsic_bilinear_law.h>
#include <plyfrac/interface/interface_law.h>
#include <plyfrac/interface/penalty_bond_law.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plyfrac
{
  namespace interface
  {
    std::string
    interface_status_name(const InterfaceStatus status)
    {
      switch (status)
        {
          case InterfaceStatus::bonded:
            return "bonded";
          case InterfaceStatus::softening:
            return "softening";
          case InterfaceStatus::failed:
            return "failed";
        }
      return "unknown";
    }



    std::string
    contact_status_name(const ContactStatus status)
    {
      switch (status)
        {
          case ContactStatus::none:
            return "none";
          case ContactStatus::open:
            return "open";
          case ContactStatus::stick:
            return "stick";
          case ContactStatus::slip:
            return "slip";
        }
      return "unknown";
    }



    Eigen::Matrix3d
    interface_frame(const Eigen::Vector3d &normal, const unsigned int dim)
    {
      const double length = normal.norm();
      if (!(length > 0.) || !std::isfinite(length))
        throw std::invalid_argument(
          "interface_frame: the normal must be finite and non-zero.");
      const Eigen::Vector3d n = normal / length;
      Eigen::Vector3d       t1;
      if (dim == 2)
        t1 = Eigen::Vector3d(n[1], -n[0], 0.).normalized();
      else
        {
          unsigned int axis = 0;
          for (unsigned int i = 1; i < 3; ++i)
            if (std::abs(n[i]) < std::abs(n[axis]))
              axis = i;
          Eigen::Vector3d e = Eigen::Vector3d::Zero();
          e[axis]           = 1.;
          t1                = (e - e.dot(n) * n).normalized();
        }
      Eigen::Matrix3d R;
      R.row(0) = n.transpose();
      R.row(1) = t1.transpose();
      R.row(2) = n.cross(t1).transpose();
      return R;
    }



    Eigen::Matrix3d
    current_interface_frame(const Eigen::Matrix3d          &F,
                            const Eigen::Vector3d          &normal,
                            const unsigned int              dim,
                            std::array<Eigen::Matrix3d, 9> *derivative)
    {
      const Eigen::Matrix3d R0        = interface_frame(normal, dim);
      const Eigen::Matrix3d F_inverse = F.inverse();
      // Nanson: the current normal is along F^-T N.
      const Eigen::Vector3d m = F_inverse.transpose() * R0.row(0).transpose();
      const Eigen::Vector3d a = F * R0.row(1).transpose();
      const double          m_length = m.norm();
      if (!(m_length > 0.) || !std::isfinite(m_length))
        throw std::invalid_argument(
          "current_interface_frame: the deformation gradient is singular.");
      const Eigen::Vector3d n        = m / m_length;
      const Eigen::Vector3d b        = a - a.dot(n) * n;
      const double          b_length = b.norm();
      if (!(b_length > 0.))
        throw std::invalid_argument(
          "current_interface_frame: the tangent is stretched onto the "
          "normal.");
      const Eigen::Vector3d t1 = b / b_length;
      Eigen::Matrix3d       R;
      R.row(0) = n.transpose();
      R.row(1) = t1.transpose();
      R.row(2) = n.cross(t1).transpose();
      if (!derivative)
        return R;
      const Eigen::Matrix3d P_n =
        Eigen::Matrix3d::Identity() - n * n.transpose();
      const Eigen::Matrix3d P_t1 =
        Eigen::Matrix3d::Identity() - t1 * t1.transpose();
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int l = 0; l < 3; ++l)
          {
            Eigen::Matrix3d &dR = (*derivative)[3 * k + l];
            dR.setZero();
            if (k >= dim || l >= dim)
              continue;
            // dF = e_k (x) e_l: dm = -F^-T dF^T m = -m_k (row l of F^-1).
            const Eigen::Vector3d dm = -m[k] * F_inverse.row(l).transpose();
            const Eigen::Vector3d dn = P_n * dm / m_length;
            Eigen::Vector3d       da = Eigen::Vector3d::Zero();
            da[k]                    = R0(1, l);
            const Eigen::Vector3d db =
              da - da.dot(n) * n - a.dot(dn) * n - a.dot(n) * dn;
            const Eigen::Vector3d dt1 = P_t1 * db / b_length;
            dR.row(0)                 = dn.transpose();
            dR.row(1)                 = dt1.transpose();
            dR.row(2) = (dn.cross(t1) + n.cross(dt1)).transpose();
          }
      return R;
    }



    double
    InterfaceParameters::critical_energy(const double mode_mixity) const
    {
      const double B = std::min(1., std::max(0., mode_mixity));
      return mode_I_energy +
             (mode_II_energy - mode_I_energy) * std::pow(B, bk_exponent);
    }



    void
    InterfaceParameters::check() const
    {
      const std::pair<const char *, double> positive[] = {
        {"normal strength (MPa)", normal_strength},
        {"shear strength (MPa)", shear_strength},
        {"mode I fracture energy (N/mm)", mode_I_energy},
        {"mode II fracture energy (N/mm)", mode_II_energy},
        {"Benzeggagh-Kenane exponent", bk_exponent},
        {"normal stiffness (N/mm^3)", normal_stiffness},
        {"shear stiffness (N/mm^3)", shear_stiffness}};
      for (const auto &p : positive)
        if (!(p.second > 0.) || !std::isfinite(p.second))
          throw std::invalid_argument(std::string("Interface law: the ") +
                                      p.first + " must be positive, not " +
                                      std::to_string(p.second) + ".");
      if (!(friction_coefficient >= 0.) || !std::isfinite(friction_coefficient))
        throw std::invalid_argument(
          "Interface law: the friction coefficient must be >= 0, not " +
          std::to_string(friction_coefficient) + ".");
    }



    void
    InterfaceState::pack(double *data) const
    {
      unsigned int k = 0;
      data[k++]      = static_cast<double>(static_cast<unsigned int>(status));
      data[k++]      = damage;
      data[k++]      = max_effective_opening;
      data[k++]      = onset_opening;
      data[k++]      = final_opening;
      data[k++]      = mode_mixity;
      data[k++]      = critical_energy;
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = onset_jump[i];
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = onset_traction[i];
      for (unsigned int i = 0; i < 2; ++i)
        data[k++] = plastic_slip[i];
      data[k++] = dissipated_energy;
      data[k++] = friction_work;
      data[k++] = onset_energy;
      data[k++] = stored_energy;
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = jump[i];
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = traction[i];
      data[k++] = static_cast<double>(static_cast<unsigned int>(contact));
      data[k++] = static_cast<double>(static_cast<unsigned int>(branch));
      data[k++] = onset_pending ? 1. : 0.;
    }



    void
    InterfaceState::unpack(const double *data)
    {
      unsigned int k = 0;
      status =
        static_cast<InterfaceStatus>(std::lround(std::max(0., data[k++])));
      damage                = data[k++];
      max_effective_opening = data[k++];
      onset_opening         = data[k++];
      final_opening         = data[k++];
      mode_mixity           = data[k++];
      critical_energy       = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        onset_jump[i] = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        onset_traction[i] = data[k++];
      for (unsigned int i = 0; i < 2; ++i)
        plastic_slip[i] = data[k++];
      dissipated_energy = data[k++];
      friction_work     = data[k++];
      onset_energy      = data[k++];
      stored_energy     = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        jump[i] = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        traction[i] = data[k++];
      contact =
        static_cast<ContactStatus>(std::lround(std::max(0., data[k++])));
      branch =
        static_cast<SofteningBranch>(std::lround(std::max(0., data[k++])));
      onset_pending = data[k++] > 0.5;
    }



    // ------------------------------------------------------------------
    // InterfaceLaw: shared parts


    InterfaceLaw::InterfaceLaw(const InterfaceParameters &parameters)
        : parameters(parameters)
    {
      parameters.check();
      Kn     = parameters.normal_stiffness;
      Ks     = parameters.shear_stiffness;
      a_n    = std::pow(Kn / parameters.normal_strength, 2);
      a_s    = std::pow(Ks / parameters.shear_strength, 2);
      length = parameters.normal_strength / Kn;
    }



    void
    InterfaceLaw::initiate(const Eigen::Vector3d &,
                           const Eigen::Vector3d &,
                           InterfaceState &) const
    {
      throw std::logic_error("The " + name() +
                             " interface law is intrinsic: its onset is part "
                             "of update(), initiate() does not apply.");
    }



    InterfaceResponse
    InterfaceLaw::update_with_onset_check(
      const Eigen::Vector3d &jump,
      const Eigen::Vector3d &intact_traction,
      const InterfaceState  &old_state,
      InterfaceState        &new_state,
      const bool             defer_onset,
      const SofteningBranch  branch) const
    {
      if (!extrinsic() || old_state.status != InterfaceStatus::bonded)
        return update_on_branch(jump, old_state, new_state, branch);
      if (defer_onset)
        {
          InterfaceResponse response;
          new_state               = old_state;
          new_state.jump          = jump;
          new_state.onset_pending = onset_reached(intact_traction);
          if (new_state.onset_pending)
            {
              new_state.onset_jump     = jump;
              new_state.onset_traction = intact_traction;
            }
          response.active    = false;
          response.converged = jump.allFinite();
          return response;
        }
      if (!onset_reached(intact_traction))
        {
          InterfaceResponse response;
          new_state          = old_state;
          new_state.jump     = jump;
          response.active    = false;
          response.converged = jump.allFinite();
          return response;
        }
      InterfaceState started = old_state;
      initiate(jump, intact_traction, started);
      InterfaceResponse response = update(jump, started, new_state);
      response.onset             = true;
      response.failed            = new_state.failed();
      return response;
    }



    bool
    InterfaceLaw::initiate_pending(InterfaceState &state) const
    {
      if (!state.onset_pending || state.status != InterfaceStatus::bonded)
        return false;
      state.onset_pending            = false;
      const Eigen::Vector3d jump     = state.onset_jump,
                            traction = state.onset_traction;
      initiate(jump, traction, state);
      if (!state.failed())
        {
          state.traction = traction;
          state.branch   = SofteningBranch::loading;
        }
      return true;
    }



    InterfaceResponse
    InterfaceLaw::update_on_branch(const Eigen::Vector3d &jump,
                                   const InterfaceState  &old_state,
                                   InterfaceState        &new_state,
                                   const SofteningBranch  branch) const
    {
      if (branch == SofteningBranch::automatic)
        return update(jump, old_state, new_state);
      return common_update(jump, old_state, new_state, branch);
    }



    SofteningBranch
    InterfaceLaw::branch_of(const Eigen::Vector3d &jump,
                            const InterfaceState  &old_state,
                            const SofteningBranch  held,
                            const double           tolerance) const
    {
      if (old_state.status != InterfaceStatus::softening)
        return SofteningBranch::automatic;
      const double lam     = lambda(jump - origin(old_state));
      const double lambda0 = old_state.onset_opening / length;
      const double lambdaf = old_state.final_opening / length;
      const double kappa_0 =
        std::max(old_state.max_effective_opening / length, lambda0);
      // A held branch is kept within the hysteresis band; the law's own
      // choice applies outside it.
      const double fail_at =
        lambdaf *
        (held == SofteningBranch::failure ? 1. - tolerance : 1. + tolerance);
      if (lam >= fail_at)
        return SofteningBranch::failure;
      const double load_at =
        kappa_0 *
        (held == SofteningBranch::loading ? 1. - tolerance : 1. + tolerance);
      return (lam >= load_at ? SofteningBranch::loading
                             : SofteningBranch::unloading);
    }



    double
    InterfaceLaw::onset_index(const Eigen::Vector3d &t) const
    {
      const double tn = std::max(t[0], 0.) / parameters.normal_strength;
      const double ts2 =
        (t[1] * t[1] + t[2] * t[2]) /
        (parameters.shear_strength * parameters.shear_strength);
      return tn * tn + ts2;
    }



    bool
    InterfaceLaw::onset_reached(const Eigen::Vector3d &traction) const
    {
      return onset_index(traction) >= 1.;
    }



    Eigen::Vector3d
    InterfaceLaw::origin(const InterfaceState &state) const
    {
      if (!extrinsic() || state.status == InterfaceStatus::bonded)
        return Eigen::Vector3d::Zero();
      const Eigen::Vector3d &t0 = state.onset_traction;
      return state.onset_jump -
             Eigen::Vector3d(t0[0] / Kn, t0[1] / Ks, t0[2] / Ks);
    }



    double
    InterfaceLaw::lambda(const Eigen::Vector3d &d) const
    {
      const double dn = std::max(d[0], 0.);
      return std::sqrt(a_n * dn * dn + a_s * (d[1] * d[1] + d[2] * d[2]));
    }



    double
    InterfaceLaw::effective_opening(const Eigen::Vector3d &jump,
                                    const InterfaceState  &state) const
    {
      return lambda(jump - origin(state)) * length;
    }



    InterfaceState
    InterfaceLaw::initial_state() const
    {
      return InterfaceState();
    }



    InterfaceState
    InterfaceLaw::failed_state() const
    {
      InterfaceState state;
      state.status  = InterfaceStatus::failed;
      state.damage  = 1.;
      state.contact = ContactStatus::open;
      return state;
    }



    const InterfaceParameters &
    InterfaceLaw::get_parameters() const
    {
      return parameters;
    }



    bool
    InterfaceLaw::start_softening(const Eigen::Vector3d &delta0,
                                  const double           lambda0,
                                  const bool             brittle,
                                  InterfaceState        &state) const
    {
      // Energy split of the onset point on the penalties: mode I part
      // 1/2 Kn <d_n>^2, mode II part 1/2 Ks |d_s|^2.
      const double dn  = std::max(delta0[0], 0.);
      const double G_I = 0.5 * Kn * dn * dn;
      const double G_II =
        0.5 * Ks * (delta0[1] * delta0[1] + delta0[2] * delta0[2]);
      const double Y0       = G_I + G_II;
      state.mode_mixity     = (Y0 > 0. ? G_II / Y0 : 0.);
      state.critical_energy = parameters.critical_energy(state.mode_mixity);
      state.onset_opening   = lambda0 * length;
      state.max_effective_opening =
        std::max(state.max_effective_opening, state.onset_opening);
      // Bilinear triangle in lambda: the effective traction falls linearly
      // from lambda0 to lambda_f; along a proportional path the energy is
      // phi lambda0 lambda_f with phi = Y0 / lambda0^2, so lambda_f =
      // G_c lambda0 / Y0 gives G_c.
      // An extrinsic law starts at the traction the intact coupling
      // carried, which stored no spring energy: the work from onset must be
      // G_c, so the triangle (onset energy Y0 included) holds G_c + Y0; the
      // energy Y0 of the fictitious spring is booked in onset_energy.
      const double triangle =
        extrinsic() ? state.critical_energy + Y0 : state.critical_energy;
      const bool cannot_soften =
        brittle || !(lambda0 > 1e-12) || !(triangle > Y0);
      if (cannot_soften)
        {
          state.status        = InterfaceStatus::failed;
          state.damage        = 1.;
          state.final_opening = state.onset_opening;
          state.dissipated_energy += Y0;
          state.plastic_slip = delta0.tail<2>();
          return true;
        }
      state.status        = InterfaceStatus::softening;
      state.damage        = 0.;
      state.final_opening = triangle * lambda0 / Y0 * length;
      return false;
    }



    InterfaceResponse
    InterfaceLaw::damage_update(const Eigen::Vector3d &delta,
                                const InterfaceState  &old_state,
                                InterfaceState        &new_state,
                                const SofteningBranch  branch) const
    {
      InterfaceResponse response;
      new_state              = old_state;
      const double dn        = delta[0];
      const double dnp       = std::max(dn, 0.);
      const double lam       = lambda(delta);
      const double kappa_old = old_state.max_effective_opening / length;

      if (old_state.status == InterfaceStatus::bonded)
        {
          // Penalty-bond law only: elastic until lambda = 1.
          if (lam <= 1.)
            {
              new_state.max_effective_opening =
                std::max(kappa_old, lam) * length;
              response.traction =
                Eigen::Vector3d(Kn * dn, Ks * delta[1], Ks * delta[2]);
              response.tangent.diagonal() << Kn, Ks, Ks;
              response.status        = InterfaceStatus::bonded;
              response.stored_energy = 0.5 * response.traction.dot(delta);
              return response;
            }
          // Onset inside this step: the onset point is the end-of-step jump
          // scaled back to the onset surface.
          const Eigen::Vector3d delta0 = delta / lam;
          new_state.onset_jump         = delta0;
          new_state.onset_traction =
            Eigen::Vector3d(Kn * delta0[0], Ks * delta0[1], Ks * delta0[2]);
          new_state.onset_energy = 0.;
          response.onset         = true;
          if (start_softening(delta0, 1., false, new_state))
            {
              response.failed           = true;
              InterfaceState at_failure = new_state;
              at_failure.plastic_slip   = delta0.tail<2>();
              InterfaceResponse r =
                contact_update(delta, at_failure, new_state);
              r.onset  = true;
              r.failed = true;
              return r;
            }
        }

      const double lambda0 = new_state.onset_opening / length;
      const double lambdaf = new_state.final_opening / length;
      const double kappa_0 = std::max(kappa_old, lambda0);
      // A branch is held only for a point that was softening already.
      const bool was_softening = old_state.status == InterfaceStatus::softening;
      const SofteningBranch held =
        (was_softening ? branch : SofteningBranch::automatic);
      // Loading only beyond round-off of the stored kappa (the same jump as
      // the converged state must neither dissipate nor switch branch). A
      // held loading branch continues d(lambda) below kappa_0, so the
      // response is smooth in the jump there; it still fails at full
      // damage (continuing past it would make the traction attract the
      // faces ever more strongly as they open).
      const bool loading =
        (held == SofteningBranch::automatic ? lam > kappa_0 * (1. + 1e-12)
                                            : held == SofteningBranch::loading);
      const double kappa = (loading ? lam : kappa_0);
      const bool   fails =
        (held == SofteningBranch::failure ||
         (held != SofteningBranch::unloading && kappa >= lambdaf));
      const SofteningBranch taken = (!was_softening ? SofteningBranch::automatic
                                     : fails        ? SofteningBranch::failure
                                     : loading      ? SofteningBranch::loading
                                               : SofteningBranch::unloading);

      // Dissipation: with d(kappa) = 1 - lambda0 (lambda_f - kappa) /
      // (kappa (lambda_f - lambda0)), kappa^2 d'(kappa) = lambda0 lambda_f /
      // (lambda_f - lambda0) is constant, so int Y dd = phi lambda0
      // lambda_f / (lambda_f - lambda0) dkappa with phi = Y / lambda^2 of
      // the current direction (exact for proportional paths).
      const double Y_plus =
        0.5 *
        (Kn * dnp * dnp + Ks * (delta[1] * delta[1] + delta[2] * delta[2]));
      if (loading || fails)
        {
          // A point held on failure releases what remains up to lambda_f.
          const double kappa_end = (fails ? lambdaf : std::min(kappa, lambdaf));
          const double phi       = Y_plus / (lam * lam);
          new_state.dissipated_energy += phi * lambda0 * lambdaf /
                                         (lambdaf - lambda0) *
                                         (kappa_end - kappa_0);
        }

      if (fails)
        {
          // Full damage: contact and friction from here on, with the
          // frictional spring unstressed at the failure instant (the
          // cohesive shear traction is zero there).
          // The frictional spring is anchored at the slip of the start
          // of the step (fixed within the Newton iterations, so the stick
          // tangent Ks is the derivative of the traction; anchoring at the
          // current iterate would give zero traction with tangent Ks, and
          // Newton would creep).
          InterfaceState at_failure        = new_state;
          at_failure.status                = InterfaceStatus::failed;
          at_failure.damage                = 1.;
          at_failure.max_effective_opening = lambdaf * length;
          at_failure.plastic_slip =
            (old_state.jump - origin(old_state)).tail<2>();
          InterfaceResponse r = contact_update(contact_jump(delta, old_state),
                                               at_failure,
                                               new_state);
          r.onset             = response.onset;
          r.failed            = true;
          r.branch            = taken;
          return r;
        }

      const double d_old = (was_softening ? old_state.damage : 0.);
      const double d_of_kappa =
        1. - lambda0 * (lambdaf - kappa) / (kappa * (lambdaf - lambda0));
      const double d =
        (held == SofteningBranch::loading ? d_of_kappa
                                          : std::max(d_old, d_of_kappa));
      // The stored history never heals (a held loading branch below
      // kappa_0 is accepted only within the solver's hysteresis band).
      new_state.damage                = std::max(d_old, std::min(d, 1.));
      new_state.max_effective_opening = std::max(kappa, kappa_0) * length;
      new_state.status                = InterfaceStatus::softening;
      response.branch                 = taken;

      const double kn   = (dn < 0. ? Kn : (1. - d) * Kn);
      response.traction = Eigen::Vector3d(kn * dn,
                                          (1. - d) * Ks * delta[1],
                                          (1. - d) * Ks * delta[2]);
      response.tangent.diagonal() << kn, (1. - d) * Ks, (1. - d) * Ks;
      if (loading)
        {
          // Loading: d depends on lambda.
          const double dd_dlambda =
            lambda0 * lambdaf / (kappa * kappa * (lambdaf - lambda0));
          const Eigen::Vector3d t_plus(Kn * dnp, Ks * delta[1], Ks * delta[2]);
          const Eigen::Vector3d grad(a_n * dnp / lam,
                                     a_s * delta[1] / lam,
                                     a_s * delta[2] / lam);
          response.tangent -= dd_dlambda * t_plus * grad.transpose();
        }
      response.status = InterfaceStatus::softening;
      response.stored_energy =
        (1. - d) * Y_plus + 0.5 * Kn * std::min(dn, 0.) * std::min(dn, 0.);
      return response;
    }



    Eigen::Vector3d
    InterfaceLaw::contact_jump(const Eigen::Vector3d &delta,
                               const InterfaceState  &state) const
    {
      // An extrinsic law's origin lies t0_n / Kn below the onset jump:
      // measured from it, faces that failed in tension would interpenetrate
      // by t0_n / Kn (0.3 um for IM7/8552) before touching. The contact gap
      // is measured from the onset jump instead, shifted by the onset
      // traction only if that was compressive (so the compressive traction
      // stays continuous through a shear failure).
      Eigen::Vector3d d = delta;
      d[0] += origin(state)[0] - contact_origin(state)[0];
      return d;
    }



    Eigen::Vector3d
    InterfaceLaw::contact_origin(const InterfaceState &state) const
    {
      Eigen::Vector3d o = origin(state);
      if (extrinsic() && state.status != InterfaceStatus::bonded)
        o[0] = state.onset_jump[0] - std::min(state.onset_traction[0], 0.) / Kn;
      return o;
    }



    InterfaceResponse
    InterfaceLaw::contact_update(const Eigen::Vector3d &delta,
                                 const InterfaceState  &old_state,
                                 InterfaceState        &new_state) const
    {
      InterfaceResponse response;
      new_state                    = old_state;
      new_state.status             = InterfaceStatus::failed;
      new_state.damage             = 1.;
      response.status              = InterfaceStatus::failed;
      const double          gap    = delta[0];
      const Eigen::Vector2d slip   = delta.tail<2>();
      const Eigen::Vector2d slip_p = old_state.plastic_slip;
      if (gap >= 0.)
        {
          // Open: no traction; the surfaces slide freely.
          new_state.plastic_slip = slip;
          response.contact       = ContactStatus::open;
          return response;
        }
      const double          mu       = parameters.friction_coefficient;
      const double          pressure = -Kn * gap;
      const Eigen::Vector2d trial    = Ks * (slip - slip_p);
      const double          norm     = trial.norm();
      response.traction[0]           = Kn * gap;
      response.tangent(0, 0)         = Kn;
      if (norm <= mu * pressure)
        {
          response.contact            = ContactStatus::stick;
          response.traction.tail<2>() = trial;
          response.tangent(1, 1)      = Ks;
          response.tangent(2, 2)      = Ks;
        }
      else
        {
          response.contact            = ContactStatus::slip;
          const Eigen::Vector2d m     = trial / norm;
          const Eigen::Vector2d ts    = mu * pressure * m;
          response.traction.tail<2>() = ts;
          new_state.plastic_slip      = slip - ts / Ks;
          new_state.friction_work += ts.dot(new_state.plastic_slip - slip_p);
          response.tangent.block<2, 1>(1, 0) = -mu * Kn * m;
          response.tangent.block<2, 2>(1, 1) =
            (mu * pressure * Ks / norm) *
            (Eigen::Matrix2d::Identity() - m * m.transpose());
        }
      response.stored_energy =
        0.5 * Kn * gap * gap +
        0.5 * response.traction.tail<2>().squaredNorm() / Ks;
      return response;
    }



    InterfaceResponse
    InterfaceLaw::common_update(const Eigen::Vector3d &jump,
                                const InterfaceState  &old_state,
                                InterfaceState        &new_state,
                                const SofteningBranch  branch) const
    {
      if (!jump.allFinite())
        {
          InterfaceResponse response;
          new_state          = old_state;
          response.converged = false;
          response.status    = old_state.status;
          response.contact   = old_state.contact;
          return response;
        }
      if (extrinsic() && old_state.status == InterfaceStatus::bonded)
        {
          InterfaceResponse response;
          new_state       = old_state;
          new_state.jump  = jump;
          response.active = false;
          return response;
        }
      const Eigen::Vector3d delta = jump - origin(old_state);
      InterfaceResponse     response =
        (old_state.status == InterfaceStatus::failed
           ? contact_update(contact_jump(delta, old_state),
                            old_state,
                            new_state)
           : damage_update(delta, old_state, new_state, branch));
      new_state.jump          = jump;
      new_state.branch        = response.branch;
      new_state.traction      = response.traction;
      new_state.stored_energy = response.stored_energy;
      new_state.contact       = response.contact;
      return response;
    }



    namespace
    {
      /// The creator of a law class.
      template <typename Law>
      std::unique_ptr<InterfaceLaw>
      create(const InterfaceParameters &parameters)
      {
        return std::make_unique<Law>(parameters);
      }
    } // namespace



    const Registry<InterfaceLawCreator> &
    interface_law_registry()
    {
      // The list of laws: one line per law, in the order of the input's
      // Selection (after "intact") and help text.
      static const Registry<InterfaceLawCreator> registry = [] {
        Registry<InterfaceLawCreator> r("interface law");
        r.add("bilinear",
              "quadratic-stress onset, then bilinear mixed-mode softening "
              "with the Benzeggagh-Kenane energy",
              create<ExtrinsicBilinearLaw>);
        r.add("brittle", "onset, then release", create<BrittleReleaseLaw>);
        r.add("penalty bond",
              "the seed's law: penalty springs Kn, Ks up to onset",
              create<PenaltyBondLaw>);
        return r;
      }();
      return registry;
    }



    std::unique_ptr<InterfaceLaw>
    create_interface_law(const std::string         &name,
                         const InterfaceParameters &parameters)
    {
      return interface_law_registry().get(name).create(parameters);
    }
  } // namespace interface
} // namespace plyfrac
