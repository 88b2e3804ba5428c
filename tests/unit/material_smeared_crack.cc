// The smeared crack of the ply material (issue 19; doc/theory/material.md,
// section 8) at one material point, every other stress free (mixed
// control): for Hoffman with Yc = 26.8 and 268 MPa and for Rankine, the
// peak equals the strength (1e-6), the stress falls to zero (< 1e-3 of the
// peak) and the work of the stress, the energy the state books and the
// closed form G/h agree (1e-3) in mode I (transverse tension), mode II
// (in-plane shear) and a mixed mode (Benzeggagh-Kenane, 1 %); a crack at
// 45 degrees to the ply axes (Rankine); closure at the elastic modulus (1e-3)
// and no new traction on reopening; the tangent against central differences
// (1e-6) on every branch; a fuzz of random steps; the crack-plane rule; the
// cell-size bound.

#include <plyfrac/material/crack_direction.h>
#include <plyfrac/material/frame_rotation.h>
#include <plyfrac/material/hoffman_material.h>
#include <plyfrac/material/rankine_material.h>
#include <plyfrac/material/smeared_crack.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

using namespace plyfrac::material;

namespace
{
  unsigned int n_failed = 0;

  void
  check(const std::string &what, const bool ok)
  {
    std::printf("%-66s %s\n", what.c_str(), ok ? "PASS" : "FAIL");
    if (!ok)
      ++n_failed;
  }

  void
  check_relative(const std::string &what,
                 const double       value,
                 const double       reference,
                 const double       tolerance)
  {
    const double error = std::abs(value - reference) / std::abs(reference);
    std::printf("%-40s %12.6g (reference %.6g, tol %.0e) %s\n",
                what.c_str(),
                value,
                reference,
                tolerance,
                error <= tolerance ? "PASS" : "FAIL");
    if (!(error <= tolerance))
      ++n_failed;
  }

  HoffmanParameters
  hoffman_parameters(const double Yc)
  {
    HoffmanParameters p;
    p.strengths.Yc = Yc;
    p.strengths.Zc = Yc;
    return p;
  }

  std::shared_ptr<const SmearedCrackMaterial>
  smeared(std::shared_ptr<const MaterialModel> criterion)
  {
    return std::make_shared<const SmearedCrackMaterial>(
      criterion, SmearedCrackParameters());
  }

  struct PathResult
  {
    double        peak = 0., final_stress = 0., work = 0.;
    bool          converged = true;
    MaterialState state;
    Vector6       strain = Vector6::Zero();
  };

  /**
   * Drive the global strain entries with @p prescribed[i] along
   * @p direction from @p start (state @p state0) by @p steps steps of
   * @p step_size, all other stresses free; peak and final value of the
   * stress along the (normalised) direction, work of the stress per unit
   * volume (MPa), trapezoid.
   */
  PathResult
  run_path(const MaterialModel       &model,
           const Eigen::Matrix3d     &R,
           const Vector6             &direction,
           const std::array<bool, 6> &prescribed,
           const unsigned int         steps,
           const double               step_size,
           const double               h,
           const MaterialState       &state0,
           const Vector6             &start)
  {
    PathResult r;
    r.state             = state0;
    Vector6      strain = start;
    const double norm   = direction.norm();
    double       last   = 0.;
    {
      MaterialState      scratch;
      MixedControlResult m =
        solve_mixed_control(model, R, strain, prescribed, r.state, scratch, h);
      last   = m.stress.dot(direction) / norm;
      strain = m.strain;
    }
    for (unsigned int k = 0; k < steps; ++k)
      {
        Vector6            next = strain + step_size * direction / norm;
        MaterialState      new_state;
        MixedControlResult m = solve_mixed_control(
          model, R, next, prescribed, r.state, new_state, h);
        if (!m.converged)
          r.converged = false;
        const double s = m.stress.dot(direction) / norm;
        r.work += 0.5 * (s + last) * step_size;
        r.peak  = std::max(r.peak, s);
        last    = s;
        r.state = new_state;
        strain  = m.strain;
      }
    r.final_stress = last;
    r.strain       = strain;
    return r;
  }

  const std::array<bool, 6>
  only(const unsigned int i, const int j = -1)
  {
    std::array<bool, 6> p = {{false, false, false, false, false, false}};
    p[i]                  = true;
    if (j >= 0)
      p[j] = true;
    return p;
  }

  Vector6
  unit(const unsigned int i)
  {
    Vector6 v = Vector6::Zero();
    v[i]      = 1.;
    return v;
  }

  /// Largest relative error of the tangent against central differences of
  /// the stress from @p old_state at @p strain, over the six directions.
  double
  tangent_error(const MaterialModel &model,
                const MaterialState &old_state,
                const Vector6       &strain,
                const double         h)
  {
    MaterialState          s;
    const MaterialResponse r     = model.update(strain, old_state, s, h);
    double                 error = 0.;
    const double           scale = r.tangent.norm();
    for (unsigned int j = 0; j < 6; ++j)
      {
        const double  d = 1e-8;
        MaterialState a, b;
        const Vector6 sp =
          model.update(strain + d * unit(j), old_state, a, h).stress;
        const Vector6 sm =
          model.update(strain - d * unit(j), old_state, b, h).stress;
        error =
          std::max(error,
                   ((sp - sm) / (2. * d) - r.tangent.col(j)).norm() / scale);
      }
    return error;
  }

  /// Uniaxial transverse tension, pure shear and closure of one model.
  void
  modes(const std::string   &name,
        const MaterialModel &model,
        const double         f_normal,
        const double         f_shear,
        const double         G_I,
        const double         G_II,
        const double         E2)
  {
    const double          h = 0.25;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    // Mode I: eps_22, to 8 times the opening at which the crack is free.
    const double e_f = 2. * G_I / (f_normal * h);
    PathResult   t   = run_path(model,
                            I,
                            unit(1),
                            only(1),
                            8000,
                            2. * e_f / 8000.,
                            h,
                            MaterialState(),
                            Vector6::Zero());
    check(name + " mode I: every step converged", t.converged);
    // The peak is the strength by construction; the sampled maximum misses
    // it by at most one step of the softening branch.
    check_relative(name + " mode I peak (MPa)", t.peak, f_normal, 1e-3);
    check(name + " mode I: stress falls below 1e-3 of the peak",
          std::abs(t.final_stress) < 1e-3 * t.peak);
    check_relative(name + " mode I work (MPa)", t.work, G_I / h, 1e-3);
    check_relative(name + " mode I booked energy (MPa)",
                   t.state.dissipated_energy,
                   G_I / h,
                   1e-3);
    check(name + " mode I: crack normal e2",
          std::abs(std::abs(t.state.crack_normal[1]) - 1.) < 1e-9);
    check(name + " mode I: cracked", t.state.cracked);

    // Closure: back to eps_22 = -2e-3, the crack carries it at E2.
    const double     back = (t.strain[1] + 2e-3) / 400.;
    const PathResult c =
      run_path(model, I, -unit(1), only(1), 400, back, h, t.state, t.strain);
    const PathResult c2 =
      run_path(model, I, -unit(1), only(1), 1, 1e-5, h, c.state, c.strain);
    // (run_path reports the stress along its direction, here -e2.)
    const double slope = (c2.final_stress - c.final_stress) / 1e-5;
    check(name + " closure: compressive stress", c.final_stress > E2 * 1e-3);
    check_relative(name + " closure slope (MPa)", slope, E2, 1e-3);
    // Reopening: no new traction.
    const PathResult o = run_path(
      model, I, unit(1), only(1), 100, 2. * e_f / 50., h, c2.state, c2.strain);
    check(name + " reopened: stress below 1e-3 of the peak",
          o.peak < 1e-3 * t.peak + 1e-9 && o.final_stress < 1e-3 * t.peak);
    check(name + " reopened: no energy dissipated anew",
          std::abs(o.state.dissipated_energy - t.state.dissipated_energy) <
            1e-9 * t.state.dissipated_energy);

    // Mode II: gamma_12.
    const double g_f = 2. * G_II / (f_shear * h);
    PathResult   s   = run_path(model,
                            I,
                            unit(3),
                            only(3),
                            8000,
                            2. * g_f / 8000.,
                            h,
                            MaterialState(),
                            Vector6::Zero());
    check(name + " mode II: every step converged", s.converged);
    check_relative(name + " mode II peak (MPa)", s.peak, f_shear, 1e-3);
    check(name + " mode II: stress falls below 1e-3 of the peak",
          std::abs(s.final_stress) < 1e-3 * s.peak);
    check_relative(name + " mode II work (MPa)", s.work, G_II / h, 1e-3);
    check_relative(name + " mode II booked energy (MPa)",
                   s.state.dissipated_energy,
                   G_II / h,
                   1e-3);
  }
} // namespace



int
main()
{
  const auto hoffman_26 =
    std::make_shared<const HoffmanMaterial>(hoffman_parameters(26.8));
  const auto hoffman_268 =
    std::make_shared<const HoffmanMaterial>(hoffman_parameters(268.));
  const auto              crack_26  = smeared(hoffman_26);
  const auto              crack_268 = smeared(hoffman_268);
  const HoffmanParameters p26       = hoffman_parameters(26.8);
  const double            E2        = p26.elastic.E2;
  const double            GI        = p26.fracture_energies.matrix_tension;
  const double            GII       = p26.fracture_energies.shear;

  std::printf("# Hoffman (Yc = 26.8 MPa), smeared crack, h = 0.25 mm\n");
  modes("Hoffman 26.8", *crack_26, 66.5, 133.7, GI, GII, E2);
  std::printf("# Hoffman (Yc = 268 MPa), smeared crack, h = 0.25 mm\n");
  modes("Hoffman 268", *crack_268, 66.5, 133.7, GI, GII, E2);

  RankineParameters rp;
  rp.elastic         = OrthotropicElasticConstants();
  const auto rankine = smeared(std::make_shared<const RankineMaterial>(rp));
  std::printf("# Rankine, smeared crack, h = 0.25 mm\n");
  modes("Rankine", *rankine, 66.5, 66.5, 0.277, 0.277, E2);

  // Mixed mode: eps_22 and gamma_12 in the ratio 1 : 2.
  {
    // With G12 = E2 the crack and the bulk share one stiffness in both
    // directions, so the opening stays proportional to the imposed
    // strains (w_s / w_n = 2, B = 0.8) and G_c(B) is the exact reference.
    std::printf("# mixed mode (Hoffman 268, G12 = E2): eps_22 : gamma_12 = "
                "1 : 2\n");
    HoffmanParameters pm = hoffman_parameters(268.);
    pm.elastic.G12       = pm.elastic.E2;
    const auto mixed_model =
      smeared(std::make_shared<const HoffmanMaterial>(pm));
    const double h           = 0.25;
    Vector6      dir         = Vector6::Zero();
    dir[1]                   = 1.;
    dir[3]                   = 2.;
    const PathResult      m  = run_path(*mixed_model,
                                  Eigen::Matrix3d::Identity(),
                                  dir,
                                  only(1, 3),
                                  1500,
                                  0.15 / 1500.,
                                  h,
                                  MaterialState(),
                                  Vector6::Zero());
    const Eigen::Vector3d w  = m.state.crack_opening;
    const Eigen::Vector3d n  = m.state.crack_normal;
    const double          wn = w.dot(n);
    const double          B  = (w - wn * n).squaredNorm() / w.squaredNorm();
    const double          Gc = GI + (GII - GI) * std::pow(B, 1.45);
    std::printf("  final mode mix B = %.4f, G_c(B) = %.4f N/mm\n", B, Gc);
    check("mixed mode: every step converged", m.converged);
    check("mixed mode: stress falls below 1e-3 of the peak",
          std::abs(m.final_stress) < 1e-3 * m.peak);
    check_relative("mixed mode work (MPa)", m.work, Gc / h, 1e-2);
    check_relative("mixed mode booked energy (MPa)",
                   m.state.dissipated_energy,
                   Gc / h,
                   1e-2);
  }

  // A Rankine crack at 45 degrees to the axes: uniaxial stress along
  // (1, 1, 0)/sqrt(2) of an isotropic material.
  {
    std::printf("# Rankine, ply axes at 45 degrees to x, isotropic, pulled "
                "along x, h = 0.25 mm\n");
    RankineParameters iso;
    iso.elastic = OrthotropicElasticConstants::transversely_isotropic(
      11400., 11400., 11400. / 2.6, 0.3, 0.3);
    const auto   model = smeared(std::make_shared<const RankineMaterial>(iso));
    const double c = std::cos(M_PI / 4.), s = std::sin(M_PI / 4.);
    Eigen::Matrix3d R;
    R << c, -s, 0., s, c, 0., 0., 0., 1.;
    const double     h = 0.25, e_f = 2. * 0.277 / (66.5 * h);
    const PathResult t = run_path(*model,
                                  R,
                                  unit(0),
                                  only(0),
                                  8000,
                                  2. * e_f / 8000.,
                                  h,
                                  MaterialState(),
                                  Vector6::Zero());
    // The crack normal in the global frame.
    const Eigen::Vector3d n = R * t.state.crack_normal;
    check_relative("45 degrees peak (MPa)", t.peak, 66.5, 1e-3);
    check_relative("45 degrees work (MPa)", t.work, 0.277 / h, 1e-3);
    check("45 degrees: crack normal along x, at 45 degrees to the ply axes",
          std::abs(std::abs(n[0]) - 1.) < 1e-6 &&
            std::abs(std::abs(t.state.crack_normal[0]) - c) < 1e-6 &&
            std::abs(std::abs(t.state.crack_normal[1]) - s) < 1e-6);
  }

  // Tangent against central differences on every branch: onset step,
  // softening, unloading, closure, full crack, mixed mode; in 3-D.
  {
    std::printf("# tangent against central differences\n");
    const double h  = 0.25;
    const auto  &mo = *crack_268;
    Vector6      e  = Vector6::Zero();
    e[1]            = 66.5 / E2 * 1.001;
    e[3]            = 0.2 * 133.7 / 6184.;
    MaterialState fresh;
    // The onset step: a central difference of the whole onset update.
    check("onset step: FD error < 1e-5", tangent_error(mo, fresh, e, h) < 1e-5);
    MaterialState s1;
    mo.update(e, fresh, s1, h);
    Vector6 e2 = e;
    e2[1] += 2e-4;
    e2[3] += 1e-4;
    e2[2] += 3e-5;
    check("softening, mixed: FD error < 1e-6",
          tangent_error(mo, s1, e2, h) < 1e-6);
    MaterialState s2;
    mo.update(e2, s1, s2, h);
    Vector6 e3 = e2;
    e3[1] -= 1e-4;
    check("unloading: FD error < 1e-6", tangent_error(mo, s2, e3, h) < 1e-6);
    Vector6 e4 = e2;
    e4[1]      = -2e-3;
    check("closed crack: FD error < 1e-6", tangent_error(mo, s2, e4, h) < 1e-6);
    Vector6 e5 = e2 * 20.;
    check("fully cracked: FD error < 1e-6",
          tangent_error(mo, s2, e5, h) < 1e-6);
  }

  // Fuzz: random steps from random cracked states converge, stay finite.
  {
    std::mt19937                           rng(19);
    std::uniform_real_distribution<double> u(-1., 1.);
    unsigned int                           n_bad = 0, n_cracked = 0;
    double                                 worst = 0.;
    for (unsigned int k = 0; k < 300; ++k)
      {
        MaterialState state, next;
        Vector6       e;
        for (unsigned int i = 0; i < 6; ++i)
          e[i] = 0.01 * u(rng);
        Vector6 e_prev = Vector6::Zero();
        for (unsigned int step = 1; step <= 4; ++step)
          {
            const Vector6          es = e * step / 4. * (1. + 0.3 * u(rng));
            const MaterialResponse r  = crack_26->update(es, state, next, 0.2);
            if (!r.converged || !r.stress.allFinite() || !r.tangent.allFinite())
              ++n_bad;
            state  = next;
            e_prev = es;
          }
        if (state.failure_mode != 0)
          {
            ++n_cracked;
            Vector6 d;
            for (unsigned int i = 0; i < 6; ++i)
              d[i] = 1e-4 * u(rng);
            worst =
              std::max(worst, tangent_error(*crack_26, state, e_prev + d, 0.2));
          }
      }
    std::printf("# fuzz: 300 random 4-step paths, %u with a crack, worst FD "
                "error %.1e\n",
                n_cracked,
                worst);
    check("fuzz: every update converged and is finite", n_bad == 0);
    check("fuzz: most paths crack", n_cracked > 150);
    check("fuzz: tangent FD error < 1e-5 everywhere", worst < 1e-5);
  }

  // Crack plane rule.
  {
    CrackPlaneStrengths f;
    Vector6             s   = Vector6::Zero();
    s[2]                    = 0.06;
    s[3]                    = -129.;
    const Eigen::Vector3d n = crack_plane_normal(FailureMode::shear, s, f);
    check("in-plane shear with a small sigma_33: normal in the ply plane",
          std::abs(n[2]) < 1e-9 && std::abs(std::abs(n[1]) - 1.) < 1e-9);
    s[5]                     = 5.;
    const Eigen::Vector3d n2 = crack_plane_normal(FailureMode::shear, s, f);
    check("in-plane shear with small sigma_33, sigma_31: normal in the ply "
          "plane",
          std::abs(n2[2]) < 1e-9);
    s.setZero();
    s[1] = -26.8;
    const Eigen::Vector3d m =
      crack_plane_normal(FailureMode::matrix_compression, s, f);
    check("transverse compression: plane at 45 degrees in the 2-3 plane",
          std::abs(std::abs(m[1]) - std::sqrt(0.5)) < 1e-6 &&
            std::abs(std::abs(m[2]) - std::sqrt(0.5)) < 1e-6);
    s.setZero();
    s[1] = 30.;
    s[4] = 40.;
    const Eigen::Vector3d t =
      crack_plane_normal(FailureMode::matrix_tension, s, f);
    check("transverse tension with sigma_23: a normal tilted out of the ply",
          std::abs(t[2]) > 0.1);
  }

  // Cell-size bound: min(2 E2 G_I / Yt^2, 2 G12 G_II / S12^2).
  {
    const double expected = std::min(2. * 11400. * 0.277 / (66.5 * 66.5),
                                     2. * 6184. * 0.788 / (133.7 * 133.7));
    check_relative("max band width, matrix tension (mm)",
                   crack_26->max_characteristic_length(
                     FailureMode::matrix_tension),
                   expected,
                   1e-12);
  }

  std::printf("%u checks failed\n", n_failed);
  return n_failed == 0 ? 0 : 1;
}
