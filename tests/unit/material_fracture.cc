// Fracture at material-point level (doc/theory/material.md,
// fracture regularisation): crack band in a bar with one weak cell for the
// Hoffman modes and Rankine, acoustic-tensor crack normals against a
// brute-force sweep, fibre crack normals, state packing, the cell-size
// query and the linear elastic model.

#include <plyfrac/material/crack_direction.h>
#include <plyfrac/material/hoffman_material.h>
#include <plyfrac/material/linear_elastic_material.h>
#include <plyfrac/material/rankine_material.h>

#include <cmath>
#include <cstdio>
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

  struct BarResult
  {
    double peak               = 0.;
    double final              = 0.;
    double energy             = 0.;
    double state_energy       = 0.;
    double fracture_indicator = 0.;
    bool   converged          = true;
  };

  /**
   * Bar of length L, cross-section 1 mm^2, n_cells cells of length h = L/n;
   * one weak cell (model @p weak), the others elastic with uniaxial modulus
   * E (their strengths are 2 % higher, so they never fail). Loaded along
   * Voigt component @p comp by the end displacement u; all other stresses
   * of the weak cell are free (mixed control). Equilibrium: the same stress
   * in every cell, so u = (L - h) sigma / E + h eps_w: one scalar Newton on
   * eps_w per step. Closed form: the dissipated energy is Gf x 1 mm^2 for
   * every n (crack band), the peak is the strength, the opening at zero
   * stress 2 Gf / f; L < 2 E Gf / f^2 keeps the bar free of snap-back.
   */
  BarResult
  run_bar(const MaterialModel &weak,
          const unsigned int   comp,
          const double         E,
          const double         f,
          const double         Gf,
          const double         L,
          const unsigned int   n_cells)
  {
    const double        h = L / n_cells;
    std::array<bool, 6> prescribed;
    prescribed.fill(false);
    prescribed[comp]        = true;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

    BarResult          result;
    MaterialState      state;
    Vector6            strain = Vector6::Zero();
    double             u_old = 0., sigma_old = 0.;
    const double       u_y = f * L / E, u_end = 1.02 * 2. * Gf / f;
    const unsigned int n_steps = 2000;
    for (unsigned int k = 0; k <= n_steps; ++k)
      {
        const double  u = (k == 0 ? u_y : u_y + (u_end - u_y) * k / n_steps);
        MaterialState next;
        MixedControlResult r;
        if (n_cells == 1)
          {
            strain[comp] = u / h;
            r =
              solve_mixed_control(weak, I, strain, prescribed, state, next, h);
          }
        else
          for (unsigned int it = 0; it < 50; ++it)
            {
              r = solve_mixed_control(
                weak, I, strain, prescribed, state, next, h);
              const double g =
                r.stress[comp] - E * (u - h * strain[comp]) / (L - h);
              if (std::abs(g) < 1e-10 * f)
                break;
              strain = r.strain;
              strain[comp] -= g / (r.tangent(comp, comp) + E * h / (L - h));
            }
        result.converged   = result.converged && r.converged;
        strain             = r.strain;
        state              = next;
        const double sigma = r.stress[comp];
        result.energy += 0.5 * (sigma + sigma_old) * (u - u_old);
        result.peak = std::max(result.peak, sigma);
        u_old       = u;
        sigma_old   = sigma;
      }
    result.final = sigma_old;
    // Subtract the elastic energy left at the end.
    result.energy -= 0.5 * sigma_old * sigma_old * L / E;
    result.state_energy       = state.dissipated_energy * h;
    result.fracture_indicator = state.fracture_indicator;
    return result;
  }

  double
  angle_deg(const Eigen::Vector3d &n,
            const Eigen::Vector3d &u,
            const Eigen::Vector3d &v)
  {
    double a = std::atan2(n.dot(v), n.dot(u)) * 180. / M_PI;
    a        = std::fmod(a + 360., 180.);
    return a;
  }

  /// Tangent at a softening point of uniaxial loading along comp, then the
  /// plane-stress (11, 22, 12 prescribed) condensed tangent there.
  Matrix6
  softening_tangent(const MaterialModel &m,
                    const unsigned int   comp,
                    const double         E,
                    const double         f,
                    const double         overshoot,
                    MaterialState       &state)
  {
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    std::array<bool, 6>   uniaxial;
    uniaxial.fill(false);
    uniaxial[comp] = true;
    Vector6 strain = Vector6::Zero();
    state          = MaterialState();
    for (unsigned int k = 1; k <= 20; ++k)
      {
        strain[comp] = overshoot * f / E * k / 20.;
        MaterialState next;
        const auto    r =
          solve_mixed_control(m, I, strain, uniaxial, state, next, 0.01);
        strain = r.strain;
        state  = next;
      }
    const std::array<bool, 6> plane_stress = {
      true, true, false, true, false, false};
    strain[comp] *= 1.0005;
    MaterialState next;
    const auto    r =
      solve_mixed_control(m, I, strain, plane_stress, state, next, 0.01);
    state = next;
    return r.tangent;
  }
} // namespace

int
main()
{
  // ---------------------------------------------------------------------
  std::printf("# 1. Crack band: bar with one weak cell (closed form)\n");
  {
    HoffmanParameters     prm;
    const HoffmanMaterial weak(prm);
    struct Case
    {
      const char  *name;
      unsigned int comp;
      FailureMode  mode;
    };
    const Case cases[3] = {{"fibre tension", 0, FailureMode::fibre_tension},
                           {"transverse tension",
                            1,
                            FailureMode::matrix_tension},
                           {"in-plane shear", 3, FailureMode::shear}};
    for (const Case &c : cases)
      {
        const double E  = weak.modulus(c.mode);
        const double f  = weak.strength(c.mode);
        const double Gf = prm.fracture_energies.of(c.mode);
        const double L  = 0.5 * weak.max_characteristic_length(c.mode);
        std::printf("Hoffman, %s: E = %g MPa, f = %g MPa, Gf = %g N/mm, "
                    "L = %.5g mm (half the snap-back length)\n",
                    c.name,
                    E,
                    f,
                    Gf,
                    L);
        bool ok_e = true, ok_peak = true, ok_zero = true, ok_conv = true;
        for (const unsigned int n : {1u, 3u, 9u, 27u})
          {
            const BarResult r = run_bar(weak, c.comp, E, f, Gf, L, n);
            std::printf("  %2u cells: peak/f = %.6f  final/f = %.2e  "
                        "W/Gf = %.5f  (state: %.5f)  fracture indicator %.3g\n",
                        n,
                        r.peak / f,
                        r.final / f,
                        r.energy / Gf,
                        r.state_energy / Gf,
                        r.fracture_indicator);
            ok_e = ok_e && std::abs(r.energy / Gf - 1.) < 0.01 &&
                   std::abs(r.state_energy / Gf - 1.) < 0.01;
            ok_peak = ok_peak && std::abs(r.peak / f - 1.) < 1e-3;
            ok_zero =
              ok_zero && r.final / f < 2e-3 && r.fracture_indicator == 1.;
            ok_conv = ok_conv && r.converged;
          }
        check(std::string(c.name) + ": dissipated = Gf x area within 1 %",
              ok_e);
        check(std::string(c.name) + ": peak = strength within 0.1 %", ok_peak);
        check(std::string(c.name) + ": stress falls to zero, fully softened",
              ok_zero);
        check(std::string(c.name) + ": all mixed-control solves converged",
              ok_conv);
      }

    RankineParameters     rprm;
    const RankineMaterial rankine(rprm);
    const double          E = prm.elastic.E2, f = rprm.tensile_strength,
                 Gf = rprm.fracture_energy;
    const double L  = 0.5 * 2. * E * Gf / (f * f);
    std::printf("Rankine, transverse tension: L = %.5g mm\n", L);
    bool ok_e = true, ok_peak = true, ok_zero = true;
    for (const unsigned int n : {1u, 3u, 9u, 27u})
      {
        const BarResult r = run_bar(rankine, 1, E, f, Gf, L, n);
        std::printf("  %2u cells: peak/f = %.6f  final/f = %.2e  W/Gf = %.5f  "
                    "(state: %.5f)\n",
                    n,
                    r.peak / f,
                    r.final / f,
                    r.energy / Gf,
                    r.state_energy / Gf);
        ok_e = ok_e && std::abs(r.energy / Gf - 1.) < 0.01 &&
               std::abs(r.state_energy / Gf - 1.) < 0.01;
        ok_peak = ok_peak && std::abs(r.peak / f - 1.) < 1e-3;
        ok_zero = ok_zero && r.final / f < 2e-3;
      }
    check("Rankine: dissipated = Gf x area within 1 %", ok_e);
    check("Rankine: peak = strength within 0.1 %", ok_peak);
    check("Rankine: stress falls to zero", ok_zero);

    // Cell-size query: h > 2 E Gf / f^2 is reported.
    const double hmax =
      weak.max_characteristic_length(FailureMode::matrix_tension);
    std::printf("largest regularisable cell: fibre tension %.4g mm, matrix "
                "tension %.4g mm, matrix compression %.4g mm, shear %.4g mm\n",
                weak.max_characteristic_length(FailureMode::fibre_tension),
                hmax,
                weak.max_characteristic_length(FailureMode::matrix_compression),
                weak.max_characteristic_length(FailureMode::shear));
    check("cell_too_large: h = 1.01 hmax warns, 0.99 hmax does not",
          weak.cell_too_large(1.01 * hmax, FailureMode::matrix_tension) &&
            !weak.cell_too_large(0.99 * hmax, FailureMode::matrix_tension));
    std::printf("work per unit kappa (MPa): fibre tension %.5g, transverse "
                "tension %.5g (ratio %.4g)\n",
                weak.work_per_kappa(FailureMode::fibre_tension),
                weak.work_per_kappa(FailureMode::matrix_tension),
                weak.work_per_kappa(FailureMode::fibre_tension) /
                  weak.work_per_kappa(FailureMode::matrix_tension));
  }

  // ---------------------------------------------------------------------
  std::printf("# 2. Acoustic tensor: closed form 2-D vs sweep (0.01 deg)\n");
  {
    HoffmanParameters equal;
    equal.elastic = OrthotropicElasticConstants::transversely_isotropic(
      10000., 10000., 10000. / 2.6, 0.3, 0.3);
    equal.strengths         = {100.,
                               100.,
                               100.,
                               100.,
                               100.,
                               100.,
                               100. / std::sqrt(3.),
                               100. / std::sqrt(3.),
                               100. / std::sqrt(3.)};
    equal.fracture_energies = {1., 1., 1., 1., 1.};
    const HoffmanMaterial iso(equal);
    HoffmanParameters     prm;
    const HoffmanMaterial t300(prm);

    struct Case
    {
      const char            *name;
      const HoffmanMaterial *m;
      unsigned int           comp;
      FailureMode            mode;
    };
    const Case cases[3] = {
      {"equal strengths, uniaxial tension",
       &iso,
       0,
       FailureMode::fibre_tension},
      {"T300/1034-C, transverse tension",
       &t300,
       1,
       FailureMode::matrix_tension},
      {"T300/1034-C, in-plane shear", &t300, 3, FailureMode::shear}};
    const Eigen::Vector3d u = Eigen::Vector3d::UnitX(),
                          v = Eigen::Vector3d::UnitY();
    for (const Case &c : cases)
      {
        MaterialState        state;
        const Matrix6        D  = softening_tangent(*c.m,
                                            c.comp,
                                            c.m->modulus(c.mode),
                                            c.m->strength(c.mode),
                                            1.5,
                                            state);
        const AcousticNormal cf = acoustic_normal_2d(D, u, v);
        // Brute force: every 0.01 deg; collect the near-global minima.
        const unsigned int  n = 18000;
        std::vector<double> det(n);
        double              det_min = 1e300;
        for (unsigned int i = 0; i < n; ++i)
          {
            const double                t  = i * M_PI / n;
            const Eigen::Vector3d       nn = std::cos(t) * u + std::sin(t) * v;
            Eigen::Matrix<double, 3, 2> B;
            B << u, v;
            det[i] =
              (B.transpose() * acoustic_tensor(D, nn, nn) * B).determinant();
            det_min = std::min(det_min, det[i]);
          }
        const double a_cf = angle_deg(cf.normal, u, v);
        double       dist = 180., a_bf = 0.;
        for (unsigned int i = 0; i < n; ++i)
          {
            const double prev = det[(i + n - 1) % n], next = det[(i + 1) % n];
            if (det[i] <= prev && det[i] <= next &&
                det[i] <= det_min + 1e-6 * std::abs(det_min))
              {
                const double a = i * 180. / n;
                double       d = std::abs(a - a_cf);
                d              = std::min(d, 180. - d);
                if (d < dist)
                  {
                    dist = d;
                    a_bf = a;
                  }
              }
          }
        std::printf("%s: s = %.3g, closed form %.3f deg, sweep %.2f deg, "
                    "det ratio %.4f\n",
                    c.name,
                    state.softening,
                    a_cf,
                    a_bf,
                    cf.determinant / det_min);
        check(std::string(c.name) + ": normal within 0.1 deg of the sweep",
              dist <= 0.1 &&
                cf.determinant <= det_min + 1e-9 * std::abs(det_min));
      }

    // 3-D: sweep + Newton on the sphere against a fine sweep (0.25 deg).
    MaterialState state;
    Matrix6       D3 = Matrix6::Zero();
    {
      const Eigen::Matrix3d I      = Eigen::Matrix3d::Identity();
      std::array<bool, 6> uniaxial = {false, true, false, false, false, false};
      Vector6             strain   = Vector6::Zero();
      for (unsigned int k = 1; k <= 20; ++k)
        {
          strain[1] = 1.5 * 66.5 / 11400. * k / 20.;
          MaterialState next;
          const auto    r =
            solve_mixed_control(t300, I, strain, uniaxial, state, next, 0.01);
          strain = r.strain;
          state  = next;
        }
      strain[1] *= 1.0005;
      MaterialState next;
      D3 = t300
             .update(prm.elastic.compliance() * Vector6::Zero() + strain,
                     state,
                     next,
                     0.01)
             .tangent;
    }
    const AcousticNormal a3       = acoustic_normal_3d(D3);
    double               fine_min = 1e300;
    Eigen::Vector3d      fine_n;
    const double         step = 0.25 * M_PI / 180.;
    for (double th = 0.; th <= 0.5 * M_PI + 1e-12; th += step)
      {
        const unsigned int na =
          std::max(1, int(std::ceil(2. * M_PI * std::sin(th) / step)));
        for (unsigned int j = 0; j < na; ++j)
          {
            const double          ph = 2. * M_PI * j / na;
            const Eigen::Vector3d nn(std::sin(th) * std::cos(ph),
                                     std::sin(th) * std::sin(ph),
                                     std::cos(th));
            const double          d = acoustic_tensor(D3, nn, nn).determinant();
            if (d < fine_min)
              {
                fine_min = d;
                fine_n   = nn;
              }
          }
      }
    // Compare up to the mirror symmetries of the orthotropic ply.
    const double ang =
      std::acos(std::min(1., a3.normal.cwiseAbs().dot(fine_n.cwiseAbs()))) *
      180. / M_PI;
    std::printf("3-D, T300/1034-C transverse tension: n = (%.3f, %.3f, %.3f), "
                "angle to fine sweep %.1f deg, det ratio %.4f\n",
                std::abs(a3.normal[0]) < 5e-4 ? 0. : std::abs(a3.normal[0]),
                std::abs(a3.normal[1]),
                std::abs(a3.normal[2]) < 5e-4 ? 0. : std::abs(a3.normal[2]),
                ang,
                a3.determinant / fine_min);
    check("3-D: Newton on the sphere at least as low as the 0.25 deg sweep",
          a3.determinant <= fine_min + 1e-9 * std::abs(fine_min) && ang < 0.5);
  }

  // ---------------------------------------------------------------------
  std::printf("# 3. Fibre crack normals, state packing, elastic model\n");
  {
    Vector6 s = Vector6::Zero();
    s[1]      = 50.;
    const Eigen::Vector3d n_f =
      fibre_crack_normal(FailureMode::fibre_tension, s);
    const Eigen::Vector3d n_m =
      fibre_crack_normal(FailureMode::matrix_tension, s);
    Vector6 s3 = Vector6::Zero();
    s3[2]      = 30.;
    const Eigen::Vector3d n_3 =
      fibre_crack_normal(FailureMode::matrix_tension, s3);
    check("fibre mode: normal across the fibres (e1)",
          (n_f - Eigen::Vector3d::UnitX()).norm() < 1e-14);
    check("matrix tension s22: normal e2, plane contains the fibres",
          (n_m - Eigen::Vector3d::UnitY()).norm() < 1e-14);
    check("matrix tension s33: normal e3",
          (n_3.cwiseAbs() - Eigen::Vector3d::UnitZ()).norm() < 1e-14);

    MaterialState a;
    for (unsigned int i = 0; i < 6; ++i)
      {
        a.plastic_strain[i] = 0.1 * i + 0.01;
        a.stress[i]         = 10. * i - 3.;
      }
    a.kappa                  = 0.5;
    a.softening              = 0.25;
    a.failure_mode           = 5;
    a.failure_index          = 0.9;
    a.fracture_indicator     = 0.75;
    a.cracked                = true;
    a.dissipated_energy      = 1.5;
    a.damage                 = 0.3;
    a.crack_normal           = Eigen::Vector3d(0., 0.6, 0.8);
    a.band_width             = 0.4;
    a.crack_opening          = Eigen::Vector3d(1e-3, -2e-3, 3e-3);
    a.crack_normal_strength  = 60.;
    a.crack_shear_strength   = 120.;
    a.crack_sign             = -1.;
    a.crack_strain_direction = Eigen::Vector3d(0.1, 1.2, -0.3);
    a.crack_point            = Eigen::Vector3d(4., 5., 6.);
    double buffer[MaterialState::n_doubles];
    a.pack(buffer);
    MaterialState b;
    b.unpack(buffer);
    double back[MaterialState::n_doubles];
    b.pack(back);
    bool same = true;
    for (unsigned int i = 0; i < MaterialState::n_doubles; ++i)
      same = same && back[i] == buffer[i];
    std::printf("MaterialState::n_doubles = %u\n", MaterialState::n_doubles);
    check("pack/unpack round trip",
          same && b.cracked && b.mode() == FailureMode::shear &&
            b.crack_opening == a.crack_opening && b.crack_sign == -1. &&
            b.crack_strain_direction == a.crack_strain_direction &&
            b.crack_point == a.crack_point);

    const LinearElasticMaterial elastic{OrthotropicElasticConstants()};
    Vector6                     eps;
    eps << 1e-3, -2e-4, 3e-4, 1e-3, 0., -5e-4;
    MaterialState          st, nx;
    const MaterialResponse r = elastic.update(eps, st, nx, 1.);
    check("linear elastic: stress = C eps",
          (r.stress - elastic.elastic_stiffness() * eps).norm() < 1e-12 &&
            r.converged);
  }

  std::printf("%s: %u failed checks\n",
              n_failed == 0 ? "OK" : "FAILED",
              n_failed);
  return n_failed == 0 ? 0 : 1;
}
