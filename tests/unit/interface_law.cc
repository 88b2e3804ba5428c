// Interface constitutive laws at one point (doc/theory/interface_laws.md;
// the single-interface cohesive-law reference), IM7/8552 interface:
// N = YT = 62.3, S = SL = 92.3 MPa, G_Ic = 0.277, G_IIc = 0.788 N/mm,
// B-K eta = 1.634, Kn = 2e5, Ks = 1.54e5 N/mm^3.
//
// Closed forms checked here (derived again):
// - Bilinear law, proportional opening: the effective traction falls
//   linearly from its peak sigma_c to zero, so the area under the curve,
//   measured from the law's origin, is 1/2 sigma_c delta_f = G_c: the
//   opening at zero traction is delta_f = 2 G_c / sigma_c, the peak is
//   sigma_c (= N in mode I, S in mode II) and the dissipated energy G_c.
//   That holds for the penalty-bond law, whose springs exist from the
//   start. The extrinsic bilinear law starts at the traction t0 the intact
//   coupling carried, which stored no spring energy: its work from onset
//   is G_c (opening 2 G_c / t0 from onset to zero traction), and its
//   dissipated energy minus the energy of the fictitious onset spring
//   (onset_energy = t0^2 / (2 K)) is G_c.
// - Benzeggagh-Kenane: G_c = G_Ic + (G_IIc - G_Ic) B^eta with B = G_II /
//   (G_I + G_II), here taken from the work split measured along the path.
// - Brittle release: the traction drops at a fixed jump, so the energy
//   dissipated is the elastic energy released, 1/2 (t_n^2 / Kn + t_s^2 /
//   Ks).
// - Coulomb friction after full damage, gap g < 0: normal traction Kn g,
//   stick while Ks |s - s_p| <= mu Kn |g|, then the shear traction is
//   mu |sigma_n| and the frictional work mu |sigma_n| times the plastic
//   slip.
// - Tangent: equals a central finite difference of the update at random
//   states of every law and branch.
// - Held branches (SofteningBranch): a point held on loading follows the
//   softening line N l0 (lf - l) / (lf - l0) of the effective traction also
//   below its largest opening, one held on unloading the secant (1 - d) Kn
//   also beyond it, both smooth there; a point held on failure still
//   dissipates G_c in all.

#include <plyfrac/interface/brittle_release_law.h>
#include <plyfrac/interface/extrinsic_bilinear_law.h>
#include <plyfrac/interface/interface_law.h>
#include <plyfrac/interface/penalty_bond_law.h>

#include <random>
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;
using namespace plyfrac::interface;
using Vec3 = Eigen::Vector3d;

namespace
{
  const InterfaceParameters prm; // defaults = IM7/8552 (see the header)
  const double              N = prm.normal_strength, S = prm.shear_strength;
  const double              Kn = prm.normal_stiffness, Ks = prm.shear_stiffness;
  const double              GIc = prm.mode_I_energy, GIIc = prm.mode_II_energy;
  const double              mu = prm.friction_coefficient;

  std::string
  fmt(const double v, const int digits = 4)
  {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    return s.str();
  }

  /// Result of a straight path jump(s) = origin + s e.
  struct PathResult
  {
    /// Largest traction along e (MPa).
    double peak = 0.;
    /// Path coordinate s at which the traction along e first reaches zero
    /// after the peak (linear interpolation, exact on a linear branch).
    double zero_opening = -1.;
    /// int t . d jump over the path (trapezoid), total, normal, shear.
    double work = 0., work_I = 0., work_II = 0.;
    /// Largest normal traction seen after the state failed.
    double         max_tension_after_failure = 0.;
    bool           damage_monotone           = true;
    InterfaceState state;
  };

  /**
   * Drive @p law from @p state along jump = origin + s e, s from s_begin in
   * steps h until the point failed and the traction is zero (plus a few
   * steps), or until s_end if positive.
   */
  PathResult
  drive(const InterfaceLaw &law,
        InterfaceState      state,
        const Vec3         &origin,
        const Vec3         &e,
        const double        s_begin,
        const double        h,
        const double        s_end = -1.)
  {
    PathResult   result;
    Vec3         jump_old = origin + s_begin * e;
    Vec3         t_old = Vec3::Zero(), t_old2 = Vec3::Zero();
    unsigned int after = 0;
    for (unsigned int k = 0; k < 200000; ++k)
      {
        const double      s    = s_begin + h * k;
        const Vec3        jump = origin + s * e;
        InterfaceState    next;
        InterfaceResponse r = law.update(jump, state, next);
        const Vec3        t = r.traction;
        if (k > 0)
          {
            const Vec3 dj = jump - jump_old;
            result.work += 0.5 * (t + t_old).dot(dj);
            result.work_I += 0.5 * (t[0] + t_old[0]) * dj[0];
            result.work_II += 0.5 * (t + t_old).tail<2>().dot(dj.tail<2>());
          }
        // Extrapolate the last two points with traction > 0 (the branch is
        // linear there) to zero.
        const double te = t.dot(e), te_old = t_old.dot(e),
                     te_old2 = t_old2.dot(e);
        if (k > 1 && result.zero_opening < 0. && te_old > 0. && te <= 0. &&
            te_old2 > te_old)
          result.zero_opening = s - h + h * te_old / (te_old2 - te_old);
        result.peak = std::max(result.peak, te);
        if (next.damage < state.damage)
          result.damage_monotone = false;
        if (next.failed())
          result.max_tension_after_failure =
            std::max(result.max_tension_after_failure, t[0]);
        state    = next;
        jump_old = jump;
        t_old2   = t_old;
        t_old    = t;
        if (s_end > 0. && s >= s_end - 0.5 * h)
          break;
        if (s_end <= 0. && state.failed() && ++after > 5)
          break;
      }
    result.state = state;
    return result;
  }

  /// lambda (effective opening / (N/Kn)) of a jump for a fresh state.
  double
  lambda_of(const InterfaceLaw &law, const Vec3 &jump, const InterfaceState &s)
  {
    return law.effective_opening(jump, s) / (N / Kn);
  }

  /// Largest entry of |D - central FD| / max |D| at (jump, old).
  double
  tangent_error(const InterfaceLaw   &law,
                const Vec3           &jump,
                const InterfaceState &old_state,
                const double          h = 1e-9)
  {
    InterfaceState        next;
    const Eigen::Matrix3d D = law.update(jump, old_state, next).tangent;
    Eigen::Matrix3d       FD;
    for (unsigned int j = 0; j < 3; ++j)
      {
        Vec3 jp = jump, jm = jump;
        jp[j] += h;
        jm[j] -= h;
        const Vec3 tp = law.update(jp, old_state, next).traction;
        const Vec3 tm = law.update(jm, old_state, next).traction;
        FD.col(j)     = (tp - tm) / (2. * h);
      }
    const double scale = std::max(D.cwiseAbs().maxCoeff(), 1e-30);
    return (D - FD).cwiseAbs().maxCoeff() / scale;
  }

  Vec3
  random_unit(std::mt19937 &rng)
  {
    std::normal_distribution<double> G(0., 1.);
    Vec3                             v(G(rng), G(rng), G(rng));
    return v.normalized();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const PenaltyBondLaw                     penalty(prm);
  const ExtrinsicBilinearLaw               bilinear(prm);
  const BrittleReleaseLaw                  brittle(prm);

  // -------------------------------------------------------------------
  std::cout << "# 1. Frame, onset criterion, packing" << std::endl;
  {
    const Eigen::Matrix3d Rz = interface_frame(Vec3(0., 0., 2.), 3);
    check("3-D frame of n = +z: rows +z, +x, +y",
          (Rz - Eigen::Matrix3d(
                  (Eigen::Matrix3d() << 0, 0, 1, 1, 0, 0, 0, 1, 0).finished()))
              .norm() < 1e-15);
    const Eigen::Matrix3d Ry = interface_frame(Vec3(0., 1., 0.), 2);
    check("2-D frame of n = +y: t1 = +x",
          (Ry.row(1) - Eigen::RowVector3d(1., 0., 0.)).norm() < 1e-15);
    std::mt19937 rng(7);
    double       err = 0.;
    for (unsigned int k = 0; k < 100; ++k)
      {
        const Vec3            n = random_unit(rng);
        const Eigen::Matrix3d R = interface_frame(n, 3);
        err                     = std::max({err,
                                            (R * R.transpose() - Eigen::Matrix3d::Identity())
                                              .cwiseAbs()
                                              .maxCoeff(),
                                            std::abs(R.determinant() - 1.),
                                            (R.row(0).transpose() - n).norm()});
      }
    check_range("random 3-D frames: orthonormal, right-handed, row 0 = n "
                "(max error)",
                err,
                0.,
                1e-14);
    check_relative("onset index of (N, 0, 0)",
                   penalty.onset_index(Vec3(N, 0., 0.)),
                   1.,
                   1e-14);
    check_relative("onset index of (0, 0.6 S, 0.8 S)",
                   penalty.onset_index(Vec3(0., 0.6 * S, 0.8 * S)),
                   1.,
                   1e-14);
    check_relative("onset index of (-100, 0.5 S, 0): compression ignored",
                   penalty.onset_index(Vec3(-100., 0.5 * S, 0.)),
                   0.25,
                   1e-14);
    check("onset reached at (0.81 N, 0.6 S, 0), not at (0.79 N, 0.6 S, 0)",
          penalty.onset_reached(Vec3(0.81 * N, 0.6 * S, 0.)) &&
            !penalty.onset_reached(Vec3(0.79 * N, 0.6 * S, 0.)));
    check_relative("B-K critical energy at B = 0.5 (N/mm)",
                   prm.critical_energy(0.5),
                   GIc + (GIIc - GIc) * std::pow(0.5, 1.634),
                   1e-14);

    InterfaceState s;
    s.status         = InterfaceStatus::softening;
    s.damage         = 0.37;
    s.onset_jump     = Vec3(1, 2, 3);
    s.onset_traction = Vec3(4, 5, 6);
    s.plastic_slip   = Eigen::Vector2d(7, 8);
    s.friction_work  = 9.;
    s.traction       = Vec3(10, 11, 12);
    s.contact        = ContactStatus::slip;
    s.branch         = SofteningBranch::failure;
    s.onset_pending  = true;
    double a[InterfaceState::n_doubles], b[InterfaceState::n_doubles];
    s.pack(a);
    InterfaceState u;
    u.unpack(a);
    u.pack(b);
    bool same = u.status == s.status && u.contact == s.contact &&
                u.branch == s.branch && u.onset_pending == s.onset_pending;
    for (unsigned int i = 0; i < InterfaceState::n_doubles; ++i)
      same = same && a[i] == b[i];
    check("pack/unpack round trip, the softening branch and a pending onset "
          "too (" +
            std::to_string(InterfaceState::n_doubles) + " doubles)",
          same);
    bool threw = false;
    try
      {
        InterfaceParameters bad = prm;
        bad.mode_I_energy       = 0.;
        const PenaltyBondLaw law(bad);
      }
    catch (const std::invalid_argument &)
      {
        threw = true;
      }
    check("G_Ic = 0 is refused", threw);
    check("law names and types round trip",
          create_interface_law("brittle", prm)->name() == "brittle" &&
            create_interface_law("bilinear", prm)->name() == "bilinear" &&
            create_interface_law("penalty bond", prm)->name() ==
              "penalty bond");
  }

  // -------------------------------------------------------------------
  std::cout << "# 2. Pure modes: peak, opening at zero traction, energy"
            << std::endl;
  struct Mode
  {
    const char *name;
    Vec3        e;
    double      strength, K, Gc;
  };
  const Mode modes[2] = {{"mode I", Vec3(1., 0., 0.), N, Kn, GIc},
                         {"mode II", Vec3(0., 1., 0.), S, Ks, GIIc}};
  PathResult penalty_mode_I;
  for (const Mode &m : modes)
    {
      // Penalty bond from zero jump; the grid hits the onset opening
      // sigma/K exactly.
      const double     s_onset = m.strength / m.K;
      const PathResult p       = drive(
        penalty, penalty.initial_state(), Vec3::Zero(), m.e, 0., s_onset / 50.);
      if (m.e[0] == 1.)
        penalty_mode_I = p;
      const std::string law = std::string("penalty bond, ") + m.name + ": ";
      check_relative(law + "peak traction (MPa)", p.peak, m.strength, 1e-3);
      check_relative(law + "opening at zero traction (mm)",
                     p.zero_opening,
                     2. * m.Gc / m.strength,
                     5e-3);
      check_relative(law + "dissipated energy (N/mm)",
                     p.state.dissipated_energy,
                     m.Gc,
                     5e-3);
      check_relative(law + "work of separation int t.d jump (N/mm)",
                     p.work,
                     m.Gc,
                     5e-3);
      check(law + "damage never decreases, failed at the end",
            p.damage_monotone && p.state.failed() && p.state.damage == 1.);

      // Extrinsic bilinear: the continuum coupling carried t0 = strength e
      // at an onset jump of 2e-5 mm; the law's origin is 2e-5 - sigma/K.
      const Vec3              t0     = m.strength * m.e;
      const Vec3              jump0  = 2e-5 * m.e;
      InterfaceState          before = bilinear.initial_state(), started;
      const InterfaceResponse r0 =
        bilinear.update_with_onset_check(jump0, t0, before, started);
      const std::string ext = std::string("bilinear, ") + m.name + ": ";
      check(ext + "onset detected, traction continuous at the switch",
            r0.onset && r0.active && (r0.traction - t0).norm() < 1e-9 * N);
      const Vec3       o = bilinear.origin(started);
      const PathResult q =
        drive(bilinear, started, o, m.e, s_onset, s_onset / 50.);
      check_relative(ext + "peak traction (MPa)", q.peak, m.strength, 1e-3);
      check_relative(ext + "opening at zero traction from the origin (mm)",
                     q.zero_opening,
                     2. * m.Gc / m.strength + m.strength / m.K,
                     5e-3);
      check_relative(ext + "opening at zero traction from onset (mm)",
                     q.zero_opening - s_onset,
                     2. * m.Gc / m.strength,
                     5e-3);
      check_relative(ext + "dissipated energy - onset energy (N/mm)",
                     q.state.dissipated_energy - started.onset_energy,
                     m.Gc,
                     5e-3);
      check_relative(ext + "onset energy 1/2 sigma^2/K (N/mm)",
                     started.onset_energy,
                     0.5 * m.strength * m.strength / m.K,
                     1e-12);
      check_relative(ext + "work since the switch (N/mm)", q.work, m.Gc, 5e-3);
    }

  // -------------------------------------------------------------------
  std::cout << "# 3. Mixed mode: dissipated energy against Benzeggagh-Kenane"
            << std::endl;
  {
    // Penalty bond, proportional opening with slip along t1 and t2.
    const Vec3   e = Vec3(std::cos(1.), 0.8 * std::sin(1.), 0.6 * std::sin(1.));
    const double s_onset = 1. / lambda_of(penalty, e, penalty.initial_state());
    const PathResult p   = drive(
      penalty, penalty.initial_state(), Vec3::Zero(), e, 0., s_onset / 100.);
    const double B = p.work_II / (p.work_I + p.work_II);
    std::cout << "penalty bond: G_I = " << fmt(p.work_I)
              << " N/mm, G_II = " << fmt(p.work_II) << " N/mm, B = " << fmt(B)
              << std::endl;
    check_relative("penalty bond: mode mixity at onset = measured B",
                   p.state.mode_mixity,
                   B,
                   1e-3);
    check_relative("penalty bond: work of separation vs B-K G_c(B) (N/mm)",
                   p.work,
                   prm.critical_energy(B),
                   5e-3);
    check_relative("penalty bond: dissipated energy vs B-K G_c(B) (N/mm)",
                   p.state.dissipated_energy,
                   prm.critical_energy(B),
                   5e-3);
    // On the onset surface s_onset = 1 / sqrt((Kn e_n / N)^2 + (Ks |e_s| /
    // S)^2), traction along e = s_onset (Kn e_n^2 + Ks |e_s|^2).
    const double es2 = 1. - e[0] * e[0];
    check_relative("penalty bond: peak traction along the path (MPa)",
                   p.peak,
                   (Kn * e[0] * e[0] + Ks * es2) /
                     std::sqrt(std::pow(Kn * e[0] / N, 2) +
                               Ks * Ks * es2 / (S * S)),
                   1e-3);

    // Extrinsic bilinear, onset traction on the criterion with an 8 %
    // overshoot; opening along K^-1 t0 (the traction's direction), so the
    // path is proportional from the origin.
    const double a = 0.7;
    const Vec3   t0 =
      1.04 *
      Vec3(N * std::cos(a), S * std::sin(a) * 0.6, -S * std::sin(a) * 0.8);
    const Vec3     d0(t0[0] / Kn, t0[1] / Ks, t0[2] / Ks);
    InterfaceState started = bilinear.initial_state();
    bilinear.initiate(Vec3(1e-5, -2e-5, 3e-5), t0, started);
    const Vec3       o = bilinear.origin(started);
    const PathResult q =
      drive(bilinear, started, o, d0.normalized(), d0.norm(), d0.norm() / 100.);
    // Work split since the switch (the path is proportional, so it has the
    // mixity of the onset point).
    const double GI  = q.work_I;
    const double GII = q.work_II;
    const double Bq  = GII / (GI + GII);
    std::cout << "bilinear: G_I = " << fmt(GI) << " N/mm, G_II = " << fmt(GII)
              << " N/mm, B = " << fmt(Bq) << std::endl;
    check_relative("bilinear: peak traction along the path = t0 . e (MPa)",
                   q.peak,
                   t0.dot(d0.normalized()),
                   1e-3);
    check_relative("bilinear: dissipated - onset energy vs B-K G_c(B) (N/mm)",
                   q.state.dissipated_energy - started.onset_energy,
                   prm.critical_energy(Bq),
                   5e-3);
    check_relative("bilinear: work since the switch vs B-K G_c(B) (N/mm)",
                   q.work,
                   prm.critical_energy(Bq),
                   5e-3);
    check("bilinear: no tension after failure on further opening",
          q.max_tension_after_failure == 0.);

    // Non-proportional path (penalty bond): half-way in mode I, then slip
    // to failure. The energy balance work = stored + dissipated + friction
    // holds at every step; the dissipation lies between G_Ic and G_IIc.
    InterfaceState     s    = penalty.initial_state();
    double             work = 0., max_balance = 0.;
    Vec3               j_old = Vec3::Zero(), t_old = Vec3::Zero();
    const double       dn_max = 0.5 * 2. * GIc / N;
    const unsigned int n      = 4000;
    for (unsigned int k = 1; k <= 2 * n && !s.failed(); ++k)
      {
        const Vec3        j = (k <= n ? Vec3(dn_max * k / n, 0., 0.)
                                      : Vec3(dn_max, 0.03 * (k - n) / n, 0.));
        InterfaceState    next;
        InterfaceResponse r = penalty.update(j, s, next);
        work += 0.5 * (r.traction + t_old).dot(j - j_old);
        s           = next;
        j_old       = j;
        t_old       = r.traction;
        max_balance = std::max(max_balance,
                               std::abs(work - s.stored_energy -
                                        s.dissipated_energy - s.friction_work));
      }
    check("non-proportional path: failed in shear", s.failed());
    check_range("non-proportional path: max |work - stored - dissipated - "
                "friction| / G_Ic",
                max_balance / GIc,
                0.,
                2e-3,
                2);
    check_range("non-proportional path: dissipated energy (N/mm)",
                s.dissipated_energy,
                GIc,
                GIIc,
                4);
  }

  // -------------------------------------------------------------------
  std::cout << "# 4. Brittle release" << std::endl;
  {
    const Vec3              t0(0.81 * N, 0.6 * S, 0.);
    InterfaceState          before = brittle.initial_state(), after;
    const Vec3              j0(2e-5, 1e-5, 0.);
    const InterfaceResponse r =
      brittle.update_with_onset_check(j0, t0, before, after);
    check("brittle: onset and failure in one update, traction zero",
          r.onset && r.failed && after.failed() && r.traction.norm() == 0.);
    check_relative("brittle: dissipated = released elastic energy (N/mm)",
                   after.dissipated_energy,
                   0.5 * (t0[0] * t0[0] / Kn + t0[1] * t0[1] / Ks),
                   1e-12);
    const Vec3     tc(-30., S, 0.);
    InterfaceState compressed;
    brittle.update_with_onset_check(j0, tc, before, compressed);
    InterfaceState    next;
    InterfaceResponse rc = brittle.update(j0, compressed, next);
    check_relative("brittle, compressive onset: normal traction continuous "
                   "(MPa)",
                   rc.traction[0],
                   -30.,
                   1e-12);
    check("brittle, compressive onset: shear traction released",
          std::abs(rc.traction[1]) < 1e-12);
    check_relative("brittle, compressive onset: dissipated = 1/2 S^2/Ks "
                   "(N/mm)",
                   compressed.dissipated_energy,
                   0.5 * S * S / Ks,
                   1e-12);
    const PathResult p = drive(
      brittle, after, brittle.origin(after), Vec3(1., 0., 0.), 0., 1e-4, 0.02);
    check("brittle: reopening to 0.02 mm transmits no tension",
          p.max_tension_after_failure == 0.);
    InterfaceState    b2, b3;
    InterfaceResponse below =
      brittle.update_with_onset_check(j0, 0.99 * t0, before, b2);
    check("brittle below onset: inactive, still bonded",
          !below.active && b2.status == InterfaceStatus::bonded &&
            brittle.update(j0, b2, b3).traction.norm() == 0.);
  }

  // -------------------------------------------------------------------
  std::cout << "# 5. Contact and friction after full damage; no re-bonding"
            << std::endl;
  {
    const InterfaceState failed = penalty_mode_I.state;
    const double         sigma  = 50.; // MPa, normal compression
    const double         g      = -sigma / Kn;
    const double         limit  = mu * sigma / Ks; // stick slip range (mm)
    InterfaceState       s      = failed, next;
    InterfaceResponse    r      = penalty.update(Vec3(g, 0., 0.), s, next);
    s                           = next;
    check_relative("closed gap: normal traction Kn g (MPa)",
                   r.traction[0],
                   -sigma,
                   1e-12);
    const double s0 = s.plastic_slip[0];
    r               = penalty.update(Vec3(g, s0 + 0.5 * limit, 0.), s, next);
    s               = next;
    check("stick below mu |sigma_n|: t_s = Ks slip",
          r.contact == ContactStatus::stick &&
            std::abs(r.traction[1] - 0.5 * mu * sigma) < 1e-9);
    for (unsigned int k = 1; k <= 20; ++k)
      {
        r = penalty.update(Vec3(g, s0 + 0.5 * limit + 0.01 * k / 20., 0.),
                           s,
                           next);
        s = next;
      }
    check("slip beyond mu |sigma_n|", r.contact == ContactStatus::slip);
    check_relative("residual friction shear traction = mu |sigma_n| (MPa)",
                   r.traction[1],
                   mu * sigma,
                   1e-3);
    check_relative("friction work = mu |sigma_n| x plastic slip (N/mm)",
                   s.friction_work,
                   mu * sigma * (0.01 + 0.5 * limit - limit),
                   1e-3);
    const double s_back = s.jump[1] - limit;
    r                   = penalty.update(Vec3(g, s_back, 0.), s, next);
    check("reversing the slip by less than 2 mu |sigma_n| / Ks sticks",
          r.contact == ContactStatus::stick && std::abs(r.traction[1]) < 1e-9);
    // Slip along the diagonal of t1, t2: the traction follows the slip.
    InterfaceState d = s;
    for (unsigned int k = 1; k <= 10; ++k)
      {
        r =
          penalty.update(Vec3(g, s.jump[1] + 0.003 * k, s.jump[2] + 0.003 * k),
                         d,
                         next);
        d = next;
      }
    check_relative("diagonal slip: |t_s| = mu |sigma_n| (MPa)",
                   r.traction.tail<2>().norm(),
                   mu * sigma,
                   1e-3);
    check("diagonal slip: t_s along the slip increment",
          std::abs(r.traction[1] - r.traction[2]) < 1e-6 * sigma);

    // No re-bonding: unload, compress, reload in tension, for every law.
    for (const InterfaceLaw *law : std::initializer_list<const InterfaceLaw *>{
           &penalty, &bilinear, &brittle})
      {
        InterfaceState st = law->initial_state(), nx;
        if (law->extrinsic())
          law->initiate(Vec3::Zero(), Vec3(N, 0., 0.), st);
        // Open to failure, back to -1e-4 mm, then to 3 x the final opening.
        const Vec3 o     = law->origin(st);
        double     max_t = 0., max_t_after = 0.;
        bool       rebonded = false;
        for (unsigned int k = 0; k <= 3000; ++k)
          {
            const double u =
              (k <= 1000
                 ? 1.2 * 2. * GIc / N * k / 1000.
                 : (k <= 2000
                      ? 1.2 * 2. * GIc / N -
                          (1.2 * 2. * GIc / N + 1e-4) * (k - 1000) / 1000.
                      : -1e-4 + 3. * 2. * GIc / N * (k - 2000) / 1000.));
            InterfaceResponse rr = law->update(o + Vec3(u, 0., 0.), st, nx);
            if (st.failed() && u > 0.)
              max_t_after = std::max(max_t_after, rr.traction[0]);
            if (st.failed() && !nx.failed())
              rebonded = true;
            max_t = std::max(max_t, rr.traction[0]);
            st    = nx;
          }
        check(law->name() +
                ": after failure, unload, compress and reload: tension "
                "stays 0, status failed",
              st.failed() && !rebonded && max_t_after == 0. &&
                st.damage == 1. && (law == &brittle || max_t > 0.));
      }

    // Partial damage: unload and reload below kappa dissipate nothing and
    // keep the damage; loading beyond continues on the softening line.
    InterfaceState st = penalty.initial_state(), nx;
    const double   um = 0.5 * 2. * GIc / N;
    penalty.update(Vec3(um, 0., 0.), st, nx);
    st              = nx;
    const double d1 = st.damage, D1 = st.dissipated_energy;
    bool         fixed = true;
    for (unsigned int k = 0; k <= 100; ++k)
      {
        const double u = um * (1. - 1.5 * std::sin(M_PI * k / 100.));
        r              = penalty.update(Vec3(u, 0., 0.), st, nx);
        fixed          = fixed && nx.damage == d1 && nx.dissipated_energy == D1;
        if (u > 0.)
          fixed =
            fixed && std::abs(r.traction[0] - (1. - d1) * Kn * u) < 1e-9 * N;
        st = nx;
      }
    check("unload to compression and reload: damage and dissipation fixed, "
          "secant (1 - d) Kn",
          fixed);
    r = penalty.update(Vec3(1.5 * um, 0., 0.), st, nx);
    check_relative("reload beyond: back on the softening line (MPa)",
                   r.traction[0],
                   N * (2. * GIc / N - 1.5 * um) / (2. * GIc / N - N / Kn),
                   1e-9);
  }

  // -------------------------------------------------------------------
  std::cout << "# 6. Tangent against central finite differences (20 random "
               "states per branch)"
            << std::endl;
  {
    std::mt19937                           rng(2024);
    std::uniform_real_distribution<double> U(0., 1.);
    auto report = [](const std::string &branch, const double err) {
      check_range(branch + ": max relative error", err, 0., 1e-6, 2);
    };
    auto random_direction = [&]() {
      // Keep away from the kink of <g_n> at g_n = 0.
      Vec3 e;
      do
        e = random_unit(rng);
      while (std::abs(e[0]) < 0.05);
      return e;
    };

    // Penalty bond: bonded.
    double err = 0.;
    for (unsigned int k = 0; k < 20; ++k)
      {
        const Vec3   e = random_direction();
        const double l = lambda_of(penalty, e, penalty.initial_state());
        err            = std::max(err,
                       tangent_error(penalty,
                                     (0.2 + 0.7 * U(rng)) / l * e,
                                     penalty.initial_state()));
      }
    report("penalty bond, bonded", err);

    // Softening: an old state at lambda1, new jump beyond (loading) or
    // inside (unloading) kappa. For the bilinear law the old state starts
    // from a random onset traction with 0-10 % overshoot.
    for (const InterfaceLaw *law :
         std::initializer_list<const InterfaceLaw *>{&penalty, &bilinear})
      {
        double err_load = 0., err_unload = 0.;
        for (unsigned int k = 0; k < 20; ++k)
          {
            InterfaceState s0 = law->initial_state(), s1;
            if (law->extrinsic())
              {
                Vec3 t = random_direction();
                t *= (1. + 0.1 * U(rng)) / std::sqrt(law->onset_index(t));
                law->initiate(1e-5 * random_unit(rng), t, s0);
              }
            const Vec3   o  = law->origin(s0);
            const double l0 = s0.onset_opening / (N / Kn);
            const Vec3   e1 = random_direction();
            const double le = lambda_of(*law, o + e1, s0);
            Vec3 j1 = o + (std::max(l0, 1.) * (1.2 + 0.3 * U(rng))) / le * e1;
            law->update(j1, s0, s1);
            if (s1.status != InterfaceStatus::softening)
              continue;
            const double kappa = s1.max_effective_opening / (N / Kn);
            const double lf1   = s1.final_opening / (N / Kn);
            // Loading: lambda in (1.05 kappa, 0.95 lambda_f).
            const Vec3   e2 = random_direction();
            const double l2 = lambda_of(*law, o + e2, s1);
            const double target =
              kappa * 1.05 + (0.95 * lf1 - 1.05 * kappa) * U(rng);
            if (target > 1.05 * kappa)
              err_load =
                std::max(err_load,
                         tangent_error(*law, o + target / l2 * e2, s1));
            // Unloading: lambda in (0.1, 0.9) kappa.
            err_unload =
              std::max(err_unload,
                       tangent_error(*law,
                                     o + (0.1 + 0.8 * U(rng)) * kappa / l2 * e2,
                                     s1));
          }
        report(law->name() + ", softening, loading", err_load);
        report(law->name() + ", softening, unloading", err_unload);
      }

    // Contact after failure: stick, slip, open, from failed states with a
    // random plastic slip, for each law's failed state.
    for (const InterfaceLaw *law : std::initializer_list<const InterfaceLaw *>{
           &penalty, &bilinear, &brittle})
      {
        double err_stick = 0., err_slip = 0., err_open = 0.;
        for (unsigned int k = 0; k < 20; ++k)
          {
            InterfaceState s = law->initial_state();
            if (law->extrinsic())
              law->initiate(1e-5 * random_unit(rng),
                            Vec3(N * (0.2 + U(rng)), S * U(rng), 0.),
                            s);
            InterfaceState f = s;
            if (!f.failed())
              {
                // Drive to failure in mode I.
                InterfaceState nx;
                law->update(law->origin(f) + Vec3(0.05, 0., 0.), f, nx);
                f = nx;
              }
            f.plastic_slip =
              Eigen::Vector2d(1e-3 * (U(rng) - 0.5), 1e-3 * (U(rng) - 0.5));
            const Vec3            o     = law->contact_origin(f);
            const double          p     = 10. + 90. * U(rng);
            const double          g     = -p / Kn;
            const double          r_lim = mu * p / Ks;
            const double          phi   = 2. * M_PI * U(rng);
            const Eigen::Vector2d m(std::cos(phi), std::sin(phi));
            const Eigen::Vector2d stick_slip =
              f.plastic_slip + (0.1 + 0.8 * U(rng)) * r_lim * m;
            const Eigen::Vector2d slip_slip =
              f.plastic_slip + (1.2 + 5. * U(rng)) * r_lim * m;
            InterfaceState nx;
            const Vec3     js = o + Vec3(g, stick_slip[0], stick_slip[1]);
            const Vec3     jl = o + Vec3(g, slip_slip[0], slip_slip[1]);
            const Vec3     jo = o + Vec3(p / Kn, slip_slip[0], slip_slip[1]);
            if (law->update(js, f, nx).contact != ContactStatus::stick ||
                law->update(jl, f, nx).contact != ContactStatus::slip ||
                law->update(jo, f, nx).contact != ContactStatus::open)
              err_stick = 1.; // wrong branch: fail loudly
            err_stick = std::max(err_stick, tangent_error(*law, js, f));
            err_slip  = std::max(err_slip, tangent_error(*law, jl, f));
            err_open  = std::max(err_open, tangent_error(*law, jo, f));
          }
        report(law->name() + ", contact stick", err_stick);
        report(law->name() + ", contact slip", err_slip);
        report(law->name() + ", open after failure", err_open);
      }
  }

  // -------------------------------------------------------------------
  std::cout << "# 7. Held branches (the static solver's active set), "
               "bilinear law, mode I"
            << std::endl;
  {
    // Soften to kappa1 = 0.5 (lambda0 + lambda_f) along the normal.
    InterfaceState s0 = bilinear.initial_state(), s1, nx;
    bilinear.initiate(Vec3::Zero(), Vec3(N, 0., 0.), s0);
    const double len = N / Kn;
    const double l0  = s0.onset_opening / len;
    const double lf  = s0.final_opening / len;
    const Vec3   o   = bilinear.origin(s0);
    const double k1  = 0.5 * (l0 + lf);
    bilinear.update(o + Vec3(k1 * len, 0., 0.), s0, s1);
    const double d1 = s1.damage;
    // Softening line of the effective traction: N l0 (lf - l) / (lf - l0).
    auto line = [&](const double l) { return N * l0 * (lf - l) / (lf - l0); };

    const Vec3        below = o + Vec3(0.8 * k1 * len, 0., 0.);
    const Vec3        above = o + Vec3(1.2 * k1 * len, 0., 0.);
    InterfaceResponse r =
      bilinear.update_on_branch(below, s1, nx, SofteningBranch::loading);
    check_relative("held loading below kappa: on the softening line (MPa)",
                   r.traction[0],
                   line(0.8 * k1),
                   1e-9);
    check("held loading below kappa: stored damage does not decrease",
          nx.damage >= d1 &&
            nx.max_effective_opening >= s1.max_effective_opening);
    r = bilinear.update_on_branch(above, s1, nx, SofteningBranch::unloading);
    check_relative("held unloading beyond kappa: secant (1 - d) Kn (MPa)",
                   r.traction[0],
                   (1. - d1) * Kn * 1.2 * k1 * len,
                   1e-9);
    check("held unloading beyond kappa: damage unchanged",
          nx.damage == d1 && nx.dissipated_energy == s1.dissipated_energy);

    // Smooth in the jump on a held branch: tangent = central difference
    // where the law itself switches branch (at kappa).
    auto held_tangent_error = [&](const Vec3           &jump,
                                  const SofteningBranch branch) {
      const double    h = 1e-9;
      InterfaceState  n;
      Eigen::Matrix3d D =
        bilinear.update_on_branch(jump, s1, n, branch).tangent;
      Eigen::Matrix3d FD;
      for (unsigned int j = 0; j < 3; ++j)
        {
          Vec3 jp = jump, jm = jump;
          jp[j] += h;
          jm[j] -= h;
          FD.col(j) = (bilinear.update_on_branch(jp, s1, n, branch).traction -
                       bilinear.update_on_branch(jm, s1, n, branch).traction) /
                      (2. * h);
        }
      return (D - FD).cwiseAbs().maxCoeff() /
             std::max(D.cwiseAbs().maxCoeff(), 1e-30);
    };
    const Vec3 at_kappa = o + Vec3(k1 * len, 0., 0.);
    check_range("held loading at kappa: tangent vs central difference",
                held_tangent_error(at_kappa, SofteningBranch::loading),
                0.,
                1e-6,
                2);
    check_range("held unloading at kappa: tangent vs central difference",
                held_tangent_error(at_kappa, SofteningBranch::unloading),
                0.,
                1e-6,
                2);

    // The law's own choice, with a relative hysteresis of 1e-8.
    const double tol = 1e-8;
    auto at = [&](const double l) -> Vec3 { return o + Vec3(l * len, 0., 0.); };
    check(
      "branch_of: below kappa unloads, above loads, beyond lambda_f fails",
      bilinear.branch_of(at(0.9 * k1), s1, SofteningBranch::loading, tol) ==
          SofteningBranch::unloading &&
        bilinear.branch_of(at(1.1 * k1), s1, SofteningBranch::unloading, tol) ==
          SofteningBranch::loading &&
        bilinear.branch_of(at(1.01 * lf), s1, SofteningBranch::loading, tol) ==
          SofteningBranch::failure);
    check("branch_of: a held branch within the hysteresis band is kept",
          bilinear.branch_of(at(k1 * (1. - 0.1 * tol)),
                             s1,
                             SofteningBranch::loading,
                             tol) == SofteningBranch::loading &&
            bilinear.branch_of(at(k1 * (1. + 0.1 * tol)),
                               s1,
                               SofteningBranch::unloading,
                               tol) == SofteningBranch::unloading);

    // Held on failure before lambda_f: the rest of the triangle is
    // released, so the work from onset is still G_c.
    r = bilinear.update_on_branch(at_kappa, s1, nx, SofteningBranch::failure);
    check("held failure: failed, no tension",
          nx.failed() && r.traction[0] <= 0.);
    check_relative("held failure: dissipated - onset energy = G_c (N/mm)",
                   nx.dissipated_energy - nx.onset_energy,
                   GIc,
                   1e-9);
  }

  if (failures() > 0)
    std::cout << failures() << " check(s) FAILED" << std::endl;
  return failures();
}
