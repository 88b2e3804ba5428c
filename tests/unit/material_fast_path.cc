// The stress-only fast path of the ply point update (issue 18):
// MaterialModel::update_elastic() and material::elastic_point_stress() give
// bit for bit the stress and the new state of update() and
// evaluate_material_point() wherever the point stays elastic, and decline
// (return false) wherever it does not. Checked on random strains that
// straddle the failure surface, from an unloaded and from a preloaded
// state, for the seed's Hoffman (peak at kappa = 0), Hoffman with
// hardening before its peak, the smeared crack on Hoffman and on Rankine
// (no fast path: always declines), in the ply frame and in random frames in
// 3-D and plane strain (plane stress: declines). Tolerance: exact
// equality of every double of the state and the stress.

#include <plyfrac/material/hoffman_material.h>
#include <plyfrac/material/point_material.h>
#include <plyfrac/material/rankine_material.h>
#include <plyfrac/material/smeared_crack.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace plyfrac::material;

namespace
{
  unsigned int n_failed = 0;

  void
  check(const std::string &what, const bool ok)
  {
    std::printf("%-70s %s\n", what.c_str(), ok ? "PASS" : "FAIL");
    if (!ok)
      ++n_failed;
  }

  /// Uniform in [-1, 1) from the raw (standardised) mt19937 stream.
  double
  uniform(std::mt19937 &rng)
  {
    return 2. * (rng() / 4294967296.) - 1.;
  }

  bool
  same_state(const MaterialState &a, const MaterialState &b)
  {
    std::vector<double> x(MaterialState::n_doubles), y(x.size());
    a.pack(x.data());
    b.pack(y.data());
    return std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
  }

  /// A random strain direction scaled so that the elastic trial stress
  /// C eps has a failure index of about @p index^2 (Hoffman) or its
  /// principal stress about @p index times the strength.
  Vector6
  random_strain(std::mt19937 &rng, const double scale)
  {
    Vector6 e;
    for (unsigned int i = 0; i < 6; ++i)
      e[i] = scale * uniform(rng);
    return e;
  }

  struct Counts
  {
    unsigned int elastic = 0, declined = 0, mismatched = 0, wrong_claim = 0,
                 missed = 0;

    /// One sample: whether the fast path @p took it, whether the full
    /// update left the point @p elastic, and whether both gave the @p same
    /// state and stress.
    void
    count(const bool took, const bool elastic_point, const bool same)
    {
      if (!took)
        {
          ++declined;
          missed += elastic_point ? 1 : 0;
          return;
        }
      ++elastic;
      if (!elastic_point)
        ++wrong_claim;
      else if (!same)
        ++mismatched;
    }
  };

  /// Ply-frame check of one model from @p old_state on @p n strains.
  Counts
  check_model(const MaterialModel &model,
              const MaterialState &old_state,
              const double         scale,
              const unsigned int   n,
              std::mt19937        &rng)
  {
    Counts       c;
    const double h = 0.25;
    for (unsigned int i = 0; i < n; ++i)
      {
        const Vector6 eps =
          model.elastic_stiffness().ldlt().solve(old_state.stress) +
          random_strain(rng, scale * (0.2 + 1.8 * std::abs(uniform(rng))));
        MaterialState fast, full;
        Vector6       stress;
        const bool took = model.update_elastic(eps, old_state, fast, h, stress);
        const MaterialResponse r = model.update(eps, old_state, full, h);
        const bool             elastic =
          full.failure_mode == 0 && full.kappa == 0. && r.converged;
        c.count(took,
                elastic,
                took && same_state(fast, full) &&
                  std::memcmp(stress.data(),
                              r.stress.data(),
                              6 * sizeof(double)) == 0);
      }
    return c;
  }

  Eigen::Matrix3d
  random_rotation(std::mt19937 &rng)
  {
    const Eigen::Vector3d axis =
      Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)).normalized();
    return Eigen::AngleAxisd(M_PI * uniform(rng), axis).toRotationMatrix();
  }

  /// Model-frame check through elastic_point_stress() against
  /// evaluate_material_point().
  template <int dim>
  Counts
  check_point(const MaterialModel  &model,
              const PlaneAssumption assumption,
              const double          scale,
              const unsigned int    n,
              std::mt19937         &rng)
  {
    Counts              c;
    const MaterialState old_state;
    const double        h = 0.25;
    for (unsigned int i = 0; i < n; ++i)
      {
        Eigen::Matrix3d R = random_rotation(rng);
        if (dim == 2)
          {
            // The ply plane is the model plane, rotated about z.
            const double a = M_PI * uniform(rng);
            R =
              Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
          }
        const PointFrame                frame(R);
        dealii::SymmetricTensor<2, dim> strain;
        const double s = scale * (0.2 + 1.8 * std::abs(uniform(rng)));
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            strain[a][b] = s * uniform(rng);
        MaterialState                   fast, full;
        dealii::SymmetricTensor<2, dim> stress;
        const bool                      took = elastic_point_stress<dim>(
          model, frame, assumption, strain, old_state, fast, h, stress);
        const PointResponse<dim> r =
          evaluate_material_point<dim>(model,
                                       CrackDirectionMethod::fibre,
                                       frame,
                                       assumption,
                                       strain,
                                       old_state,
                                       full,
                                       h,
                                       false,
                                       nullptr);
        const bool elastic = full.failure_mode == 0 && full.kappa == 0.;
        bool       same    = took && same_state(fast, full);
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = a; b < dim; ++b)
            same = same && stress[a][b] == r.stress[a][b];
        c.count(took, elastic, same);
      }
    return c;
  }

  void
  report(const std::string &name, const Counts &c, const bool expect_fast)
  {
    std::printf("# %s: %u fast, %u declined\n",
                name.c_str(),
                c.elastic,
                c.declined);
    check(name + ": fast path bit-identical", c.mismatched == 0);
    check(name + ": fast path only where the point stays elastic",
          c.wrong_claim == 0);
    if (expect_fast)
      {
        check(name + ": both branches sampled",
              c.elastic > 0 && c.declined > 0);
        check(name + ": every point that stays elastic takes it",
              c.missed == 0);
      }
    else
      check(name + ": no fast path, always declines", c.elastic == 0);
  }
} // namespace



int
main()
{
  std::mt19937 rng(20261224);
  // Strains of about the transverse failure strain Yt/E2 = 0.0066.
  const double       scale = 0.006;
  const unsigned int n     = 4000;

  HoffmanParameters seed;
  seed.strengths.Yc = seed.strengths.Zc = 26.8;
  const HoffmanMaterial seed_model(seed);

  HoffmanParameters hardening = seed;
  hardening.hardening_modulus = 5.;
  hardening.kappa_peak        = 1e-3;
  const HoffmanMaterial hardening_model(hardening);

  const auto hoffman_268 = [] {
    HoffmanParameters p;
    p.strengths.Yc = p.strengths.Zc = 268.;
    return std::make_shared<const HoffmanMaterial>(p);
  }();
  const SmearedCrackMaterial smeared_hoffman(hoffman_268,
                                             SmearedCrackParameters());
  RankineParameters          rp;
  rp.elastic = OrthotropicElasticConstants();
  const RankineMaterial rankine(rp);

  const MaterialState unloaded;
  report("Hoffman (seed), unloaded",
         check_model(seed_model, unloaded, scale, n, rng),
         true);
  // A preloaded pristine state: stress in the elastic range, kappa = 0.
  MaterialState preloaded;
  preloaded.stress << 200., 10., 3., 8., 2., 1.;
  report("Hoffman (seed), preloaded",
         check_model(seed_model, preloaded, scale, n, rng),
         true);
  report("Hoffman, hardening before the peak",
         check_model(hardening_model, unloaded, scale, n, rng),
         true);
  // A point that has yielded never takes the fast path.
  {
    MaterialState yielded;
    yielded.kappa = 1e-4;
    MaterialState out;
    Vector6       stress;
    check(
      "Hoffman: a yielded point (kappa > 0) declines",
      !seed_model.update_elastic(Vector6::Zero(), yielded, out, 0.25, stress));
  }
  report("smeared crack on Hoffman (Yc = 268)",
         check_model(smeared_hoffman, unloaded, scale, n, rng),
         true);
  report("Rankine (no fast path)",
         check_model(rankine, unloaded, scale, 200, rng),
         false);

  report("point, 3-D, Hoffman (seed), random frames",
         check_point<3>(
           seed_model, PlaneAssumption::three_dimensional, scale, n, rng),
         true);
  report("point, 3-D, smeared crack, random frames",
         check_point<3>(
           smeared_hoffman, PlaneAssumption::three_dimensional, scale, n, rng),
         true);
  report(
    "point, plane strain, Hoffman (seed)",
    check_point<2>(seed_model, PlaneAssumption::plane_strain, scale, n, rng),
    true);
  report(
    "point, plane stress (no fast path)",
    check_point<2>(seed_model, PlaneAssumption::plane_stress, scale, 200, rng),
    false);

  std::printf("%u checks failed\n", n_failed);
  return n_failed == 0 ? 0 : 1;
}
