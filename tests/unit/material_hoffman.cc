// Hoffman ply material at material-point level (doc/theory/material.md;
// the ply-material reference numbers): criterion numbers, associated flow,
// hydrostatic axis, perfect plasticity under mixed control, algorithmic
// tangent against central finite differences, quadratic convergence of the
// local Newton and a fuzz of random strain increments.

#include <plyfrac/material/hoffman_material.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace plyfrac::material;

namespace
{
  unsigned int n_failed = 0;

  void
  check(const std::string &what, const bool ok)
  {
    std::printf("%-64s %s\n", what.c_str(), ok ? "PASS" : "FAIL");
    if (!ok)
      ++n_failed;
  }

  bool
  close_rel(const double a, const double b, const double tol)
  {
    return std::abs(a - b) <= tol * std::abs(b);
  }

  // Positive root t of f(t d) = 1/2 t^2 d.P0.d + t d.p0 = 1 (or -1 if none).
  double
  yield_along(const HoffmanMaterial &m, const Vector6 &d)
  {
    const double A = 0.5 * d.dot(m.P0() * d), B = d.dot(m.p0());
    if (A <= 1e-300)
      return (B > 0. ? 1. / B : -1.);
    return (-B + std::sqrt(B * B + 4. * A)) / (2. * A);
  }

  Vector6
  unit(const unsigned int i)
  {
    Vector6 v = Vector6::Zero();
    v[i]      = 1.;
    return v;
  }
} // namespace

int
main()
{
  HoffmanParameters     prm;
  const HoffmanMaterial hoffman(prm);
  const PlyStrengths   &f = prm.strengths;

  // ---------------------------------------------------------------------
  std::printf("# 1. Hoffman criterion, T300/1034-C, Yc = 26.8 (closed form)\n");
  {
    // Uniaxial: the roots of 1/2 P_ii t^2 + p_i t = 1 are +X_t and -X_c
    // (the product of the roots is -2/P_ii = -X_t X_c ... by construction).
    const double tens[3] = {f.Xt, f.Yt, f.Zt}, comp[3] = {f.Xc, f.Yc, f.Zc};
    const char  *axis[3] = {"1", "2", "3"};
    for (unsigned int i = 0; i < 3; ++i)
      {
        const double t = yield_along(hoffman, unit(i));
        const double c = yield_along(hoffman, -unit(i));
        std::printf("uniaxial %s: tension %.6g compression %.6g MPa\n",
                    axis[i],
                    t,
                    -c);
        check(std::string("uniaxial ") + axis[i] + " yields at +T/-C (1e-10)",
              close_rel(t, tens[i], 1e-10) && close_rel(c, comp[i], 1e-10));
        check(std::string("failure index 1 at strength along ") + axis[i],
              std::abs(hoffman.failure_index(tens[i] * unit(i)) - 1.) < 1e-10 &&
                std::abs(hoffman.failure_index(-comp[i] * unit(i)) - 1.) <
                  1e-10);
      }
    // Pure shear in each plane yields at its own strength (correction 1).
    PlyStrengths distinct   = f;
    distinct.S12            = 100.;
    distinct.S23            = 60.;
    distinct.S31            = 140.;
    HoffmanParameters prm_d = prm;
    prm_d.strengths         = distinct;
    const HoffmanMaterial m_d(prm_d);
    const double          S[3]  = {distinct.S12, distinct.S23, distinct.S31};
    const char           *pl[3] = {"12", "23", "31"};
    for (unsigned int i = 0; i < 3; ++i)
      {
        const double t = yield_along(m_d, unit(3 + i));
        std::printf("pure shear %s (S = %g): yields at %.6g MPa\n",
                    pl[i],
                    S[i],
                    t);
        check(std::string("pure shear ") + pl[i] +
                " yields at its own strength (1e-10)",
              close_rel(t, S[i], 1e-10) &&
                close_rel(yield_along(m_d, -unit(3 + i)), S[i], 1e-10));
      }

    // Equibiaxial s11 = s22 = s: s^2/(Zt Zc) + (C4 + C5) s = 1.
    Vector6 d = Vector6::Zero();
    d[0] = d[1]       = 1.;
    const double eb_t = yield_along(hoffman, d),
                 eb_c = -yield_along(hoffman, -d);
    std::printf("equibiaxial: %.6g  %.6g MPa (ref 66.686, -26.725)\n",
                eb_t,
                eb_c);
    check("equibiaxial tension 66.686 (+-5e-4)",
          std::abs(eb_t - 66.686) < 5e-4);
    check("equibiaxial compression -26.725 (+-5e-4)",
          std::abs(eb_c + 26.725) < 5e-4);

    // s12 at failure with s22 = 33.25: tau = S12 sqrt(1 - f(s22)).
    Vector6      s22 = 33.25 * unit(1);
    const double tau =
      std::sqrt(2. * (1. - hoffman.failure_index(s22)) / hoffman.P0()(3, 3));
    std::printf("s12 at failure with s22 = 33.25: %.6g MPa (ref 141.516)\n",
                tau);
    check("s12 with s22 = 33.25 is 141.516 (+-5e-4)",
          std::abs(tau - 141.516) < 5e-4);
    check("that stress lies on the surface (1e-12)",
          std::abs(hoffman.yield_function(s22 + tau * unit(3), 1.)) < 1e-12);

    // Associated flow at s11 = Xt: a = (1/Xt + 1/Xc, -1/Xc - 1/Yc + 1/Yt, ..)
    // so -de22/de11 = (1/Xc + 1/Yc - 1/Yt)/(1/Xt + 1/Xc).
    const Vector6 a1 = hoffman.flow_direction(f.Xt * unit(0), 1.);
    const double  r1 = -a1[1] / a1[0], r1z = -a1[2] / a1[0];
    const double  r1_closed =
      (1. / f.Xc + 1. / f.Yc - 1. / f.Yt) / (1. / f.Xt + 1. / f.Xc);
    std::printf("flow at s11 = Xt: -de22/de11 = %.6g, -de33/de11 = %.6g "
                "(ref 17.6564)\n",
                r1,
                r1z);
    check("flow ratio at Xt = closed form (1e-6)",
          close_rel(r1, r1_closed, 1e-6) && close_rel(r1z, r1_closed, 1e-6));
    check("flow ratio at Xt = 17.6564 (+-5e-5)", std::abs(r1 - 17.6564) < 5e-5);
    // At s22 = Yt: a2 = 1/Yc + 1/Yt, a3 = -(2/(Yt Yc) - 1/(Xt Xc)) Yt
    //   + 1/Zt - 1/Zc.
    const Vector6 a2       = hoffman.flow_direction(f.Yt * unit(1), 1.);
    const double  r2       = -a2[2] / a2[1];
    const double r2_closed = ((2. / (f.Yt * f.Yc) - 1. / (f.Xt * f.Xc)) * f.Yt -
                              1. / f.Zt + 1. / f.Zc) /
                             (1. / f.Yc + 1. / f.Yt);
    std::printf("flow at s22 = Yt: -de33/de22 = %.6g (ref 1.8505)\n", r2);
    check("flow ratio at Yt = closed form (1e-6)",
          close_rel(r2, r2_closed, 1e-6));
    check("flow ratio at Yt = 1.8505 (+-5e-5)", std::abs(r2 - 1.8505) < 5e-5);

    // Hydrostatic axis: P0 (1,1,1,0,0,0) = 0; -p yields at
    // p = 1/(-(p1 + p2 + p3)) = 22.37 MPa; equal triaxial tension never.
    Vector6 hyd = Vector6::Zero();
    hyd[0] = hyd[1] = hyd[2] = 1.;
    const double null_norm   = (hoffman.P0() * hyd).norm();
    const double p_closed =
      1. / -(hoffman.p0()[0] + hoffman.p0()[1] + hoffman.p0()[2]);
    const double p_ray = yield_along(hoffman, -hyd);
    std::printf("hydrostatic: |P0 (1,1,1)| = %.1e, yield pressure %.4g MPa "
                "(ref 22.37)\n",
                null_norm < 1e-18 ? 0. : null_norm,
                p_ray);
    check("P0 (1,1,1,0,0,0) = 0", null_norm < 1e-18);
    check("hydrostatic yield pressure 22.37 (+-5e-3)",
          std::abs(p_ray - 22.37) < 5e-3 && close_rel(p_ray, p_closed, 1e-12));
    check("equal triaxial tension never yields",
          yield_along(hoffman, hyd) < 0. &&
            hoffman.equivalent_stress(1e6 * hyd) == 0.);

    // Yc = 268 instead: the hydrostatic axis flips.
    HoffmanParameters prm268 = prm;
    prm268.strengths.Yc = prm268.strengths.Zc = 268.;
    const HoffmanMaterial h268(prm268);
    std::printf("Yc = 268: hydrostatic compression %s, tension yields at "
                "%.4g MPa; equibiaxial %.6g / %.6g MPa\n",
                yield_along(h268, -hyd) < 0. ? "never yields" : "yields",
                yield_along(h268, hyd),
                yield_along(h268, d),
                -yield_along(h268, -d));
  }

  // ---------------------------------------------------------------------
  std::printf("# 2. Perfect plasticity, uniaxial stress by mixed control\n");
  {
    HoffmanParameters prm_pp = prm;
    prm_pp.softening         = false;
    const HoffmanMaterial     pp(prm_pp);
    const double              E11 = prm.elastic.E1;
    MaterialState             state;
    const std::array<bool, 6> prescribed = {
      true, false, false, false, false, false};
    Vector6            strain  = Vector6::Zero();
    double             max_dev = 0., max_phi = 0., max_free = 0.;
    bool               all_converged = true;
    const unsigned int n_steps       = 40;
    for (unsigned int k = 1; k <= n_steps; ++k)
      {
        strain[0] = 2. * f.Xt / E11 * k / n_steps;
        MaterialState            next;
        const MixedControlResult r = solve_mixed_control(
          pp, Eigen::Matrix3d::Identity(), strain, prescribed, state, next, 1.);
        all_converged = all_converged && r.converged;
        strain        = r.strain;
        state         = next;
        for (unsigned int i = 1; i < 6; ++i)
          max_free = std::max(max_free, std::abs(r.stress[i]));
        if (state.kappa > 0.)
          {
            max_dev = std::max(max_dev, std::abs(r.stress[0] - f.Xt) / f.Xt);
            max_phi =
              std::max(max_phi, std::abs(pp.yield_function(r.stress, 1.)));
          }
        if (k % 10 == 0)
          std::printf("eps11 = %.6g  s11 = %.6g MPa  kappa = %.5g\n",
                      strain[0],
                      r.stress[0],
                      state.kappa);
      }
    std::printf("max |s11 - Xt|/Xt after yield = %.1e, max |Phi/s^2| = %.1e\n",
                max_dev < 1e-12 ? 0. : max_dev,
                max_phi < 1e-12 ? 0. : max_phi);
    check("mixed control converged at every step (|s_free| < 1e-9 MPa)",
          all_converged && max_free < 1e-9);
    check("s11 stays on Xt to 1e-6 after yield", max_dev < 1e-6);
    check("|Phi/s^2| below the return tolerance (1e-10)", max_phi < 1e-10);
  }

  // ---------------------------------------------------------------------
  std::printf("# 3. Algorithmic tangent vs central differences\n");
  {
    std::mt19937                           rng(12345);
    std::uniform_real_distribution<double> U(-1., 1.);
    HoffmanParameters                      prm_h = prm;
    prm_h.hardening_modulus                      = 30.;
    prm_h.kappa_peak                             = 10.;
    const HoffmanMaterial hardening(prm_h);
    const double          h = 0.05; // mm, well below every snap-back length

    for (unsigned int branch = 0; branch < 2; ++branch)
      {
        const HoffmanMaterial &m    = (branch == 0 ? hardening : hoffman);
        const Matrix6          Smat = m.get_parameters().elastic.compliance();
        unsigned int           n_states = 0, n_ok = 0;
        double                 worst = 0.;
        for (unsigned int trial = 0; trial < 400 && n_states < 25; ++trial)
          {
            // Random stress direction, scaled to yield, then a plastic step.
            Vector6 dir;
            for (unsigned int i = 0; i < 6; ++i)
              dir[i] = U(rng);
            const double t = yield_along(m, dir);
            if (t <= 0.)
              continue;
            MaterialState s0, s1, s2;
            const Vector6 eps1 = Smat * (1.02 * t * dir);
            if (!m.update(eps1, s0, s1, h).converged)
              continue;
            Vector6 deps;
            for (unsigned int i = 0; i < 6; ++i)
              deps[i] = U(rng);
            const Vector6 eps2 = eps1 + 0.3 * (Smat * (t * dir)).norm() *
                                          (0.5 * deps.normalized() +
                                           (Smat * (t * dir)).normalized());
            const MaterialResponse r = m.return_map(eps2, s1, s2, h);
            // plastic, and away from the kinks at s_res
            if (!r.converged || s2.kappa <= s1.kappa ||
                s2.softening < 2. * prm.residual_softening)
              continue;
            if (branch == 1 && s1.kappa <= 0.)
              continue;
            const double delta = 1e-7 * eps2.norm();
            Matrix6      D_fd;
            bool         fd_ok = true;
            for (unsigned int j = 0; j < 6; ++j)
              {
                MaterialState          sp, sm;
                const MaterialResponse rp =
                  m.return_map(eps2 + delta * unit(j), s1, sp, h);
                const MaterialResponse rm =
                  m.return_map(eps2 - delta * unit(j), s1, sm, h);
                fd_ok = fd_ok && rp.converged && rm.converged &&
                        sp.kappa > s1.kappa && sm.kappa > s1.kappa &&
                        sp.softening > prm.residual_softening &&
                        sm.softening > prm.residual_softening;
                D_fd.col(j) = (rp.stress - rm.stress) / (2. * delta);
              }
            if (!fd_ok)
              continue;
            const double err = (r.tangent - D_fd).cwiseAbs().maxCoeff() /
                               r.tangent.cwiseAbs().maxCoeff();
            worst = std::max(worst, err);
            ++n_states;
            if (err <= 1e-6)
              ++n_ok;
          }
        std::printf("%s branch: %u states, worst relative error %.1e\n",
                    branch == 0 ? "hardening" : "softening",
                    n_states,
                    worst);
        check(std::string(branch == 0 ? "hardening" : "softening") +
                ": D_ct = central FD to 1e-6 at >= 20 states",
              n_states >= 20 && n_ok == n_states);
      }
  }

  // ---------------------------------------------------------------------
  std::printf("# 4. Quadratic convergence of the local Newton\n");
  {
    const Matrix6 Smat = prm.elastic.compliance();
    Vector6       sigma;
    sigma << 20., 40., -10., 60., 15., -25.;
    const double           t = yield_along(hoffman, sigma);
    MaterialState          s0, s1;
    const Vector6          eps = Smat * (3. * t * sigma);
    std::vector<double>    residuals;
    const MaterialResponse r = hoffman.return_map(eps, s0, s1, 0.1, &residuals);
    std::printf("increment 3x the yield strain, mixed stress state, "
                "%u iterations:\n",
                r.iterations);
    for (unsigned int k = 0; k < residuals.size(); ++k)
      std::printf("  iteration %u residual %.2e\n", k, residuals[k]);
    bool         quadratic = r.converged;
    unsigned int n_pairs   = 0;
    for (unsigned int k = 0; k + 1 < residuals.size(); ++k)
      if (residuals[k] < 1e-2 && residuals[k + 1] > 1e-14)
        {
          ++n_pairs;
          quadratic =
            quadratic && residuals[k + 1] <= 10. * residuals[k] * residuals[k];
        }
    check("local Newton: r_{k+1} <= 10 r_k^2 once r_k < 1e-2",
          quadratic && n_pairs >= 1);

    // Outer Newton of the mixed control (uses D_ct): plane stress point.
    MaterialState ns;
    Vector6       e                        = Vector6::Zero();
    e[0]                                   = 0.004;
    e[1]                                   = 0.012;
    e[3]                                   = 0.02;
    const std::array<bool, 6> plane_stress = {
      true, true, false, true, false, false};
    const MixedControlResult mc =
      solve_mixed_control(hoffman,
                          Eigen::Matrix3d::Identity(),
                          e,
                          plane_stress,
                          s0,
                          ns,
                          0.1,
                          1e-12);
    std::printf("mixed control (plane stress, softening point), |s_free| "
                "per iteration:\n");
    for (unsigned int k = 0; k < mc.residuals.size(); ++k)
      std::printf("  iteration %u residual %.2e MPa\n", k, mc.residuals[k]);
    bool q2 = mc.converged;
    for (unsigned int k = 0; k + 1 < mc.residuals.size(); ++k)
      if (mc.residuals[k] < 1e-1 && mc.residuals[k + 1] > 1e-11)
        q2 =
          q2 && mc.residuals[k + 1] <= 10. * mc.residuals[k] * mc.residuals[k];
    check("mixed-control Newton with D_ct converges quadratically", q2);
  }

  // ---------------------------------------------------------------------
  std::printf("# 5. Fuzz: random strain increments\n");
  {
    std::mt19937                           rng(2024);
    std::uniform_real_distribution<double> U(-1., 1.);
    std::uniform_real_distribution<double> U01(0., 1.);
    const double  eps_y = f.Xt / prm.elastic.E1; // largest yield strain
    unsigned int  n_nan = 0, n_fail = 0, n_substepped = 0, max_substeps = 1;
    unsigned long n_iterations = 0, n_plastic = 0;
    const unsigned int n_increments = 100000;
    MaterialState      state;
    for (unsigned int k = 0; k < n_increments; ++k)
      {
        if (k % 25 == 0)
          state = MaterialState();
        Vector6 dir;
        for (unsigned int i = 0; i < 6; ++i)
          dir[i] = U(rng);
        const double  magnitude = eps_y * std::pow(10., -1. + 4. * U01(rng));
        const double  h         = 0.01 + 0.4 * U01(rng);
        const Vector6 strain_n =
          prm.elastic.compliance() * state.stress + state.plastic_strain;
        MaterialState          next;
        const MaterialResponse r = hoffman.update(
          strain_n + magnitude * dir.normalized(), state, next, h);
        if (!r.stress.allFinite() || !r.tangent.allFinite() ||
            !std::isfinite(next.kappa))
          ++n_nan;
        if (!r.converged)
          ++n_fail;
        else
          {
            if (r.substeps > 1)
              ++n_substepped;
            max_substeps = std::max(max_substeps, r.substeps);
            if (next.kappa > state.kappa)
              {
                ++n_plastic;
                n_iterations += r.iterations;
              }
            state = next;
          }
      }
    std::printf("%u increments up to 1000 x eps_y: %lu plastic, mean "
                "iterations %.1f\n",
                n_increments,
                n_plastic,
                double(n_iterations) / std::max(1ul, n_plastic));
    std::printf("non-finite %u, failed %u, sub-stepped %u (max %u sub-steps)\n",
                n_nan,
                n_fail,
                n_substepped,
                max_substeps);
    check("fuzz: never NaN", n_nan == 0);
    check("fuzz: no increment up to 1000 x eps_y fails", n_fail == 0);

    // Beyond: 1e3 .. 1e7 x eps_y; failures are allowed but reported finite.
    unsigned int n_beyond_fail = 0, n_beyond_nan = 0, n_reported = 0;
    for (unsigned int k = 0; k < 2000; ++k)
      {
        Vector6 dir;
        for (unsigned int i = 0; i < 6; ++i)
          dir[i] = U(rng);
        const double  magnitude = eps_y * std::pow(10., 3. + 4. * U01(rng));
        MaterialState s0, next;
        const MaterialResponse r =
          hoffman.update(magnitude * dir.normalized(), s0, next, 0.1);
        if (!r.stress.allFinite() || !r.tangent.allFinite())
          ++n_beyond_nan;
        if (!r.converged)
          {
            ++n_beyond_fail;
            if (!r.failure_reason.empty())
              ++n_reported;
          }
      }
    std::printf("2000 increments of 1e3 .. 1e7 x eps_y: failed %u, "
                "reported %u, non-finite %u\n",
                n_beyond_fail,
                n_reported,
                n_beyond_nan);
    check("beyond: never NaN, every failure reported",
          n_beyond_nan == 0 && n_reported == n_beyond_fail);
  }

  std::printf("%s: %u failed checks\n",
              n_failed == 0 ? "OK" : "FAILED",
              n_failed);
  return n_failed == 0 ? 0 : 1;
}
