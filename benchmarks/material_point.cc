// Cost of one Hoffman material-point update (ply frame): elastic updates
// through update() and through the stress-only fast path update_elastic(),
// plastic (softening) updates from a virgin state at 1.5 x the yield strain
// in random directions, and the mean number of local Newton iterations.
// Usage: benchmark_material_point [n_updates]   (default 200000)

#include <plyfrac/material/hoffman_material.h>
#include <plyfrac/material/rankine_material.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace plyfrac::material;

int
main(int argc, char **argv)
{
  const unsigned int    n = (argc > 1 ? std::atoi(argv[1]) : 200000);
  HoffmanParameters     prm;
  const HoffmanMaterial hoffman(prm);
  const RankineMaterial rankine{RankineParameters()};
  const Matrix6         S = prm.elastic.compliance();

  // Strains: random stress directions scaled to 0.5 (elastic) and 1.5
  // (plastic) of the yield stress along that direction.
  std::mt19937                           rng(1);
  std::uniform_real_distribution<double> U(-1., 1.);
  const unsigned int                     n_dirs = 1024;
  std::vector<Vector6>                   elastic(n_dirs), plastic(n_dirs);
  for (unsigned int i = 0; i < n_dirs; ++i)
    {
      Vector6 d;
      for (unsigned int k = 0; k < 6; ++k)
        d[k] = U(rng);
      const double seq = hoffman.equivalent_stress(d);
      if (seq <= 0.)
        d = -d;
      const double t = 1. / hoffman.equivalent_stress(d);
      elastic[i]     = S * (0.5 * t * d);
      plastic[i]     = S * (1.5 * t * d);
    }

  auto time_it = [&](const MaterialModel        &m,
                     const std::vector<Vector6> &eps,
                     unsigned long              &iterations,
                     unsigned long              &n_plastic) {
    const MaterialState s0;
    MaterialState       s1;
    double              sink = 0.;
    iterations = n_plastic = 0;
    const auto start       = std::chrono::steady_clock::now();
    for (unsigned int k = 0; k < n; ++k)
      {
        const MaterialResponse r = m.update(eps[k % n_dirs], s0, s1, 0.1);
        sink += r.stress[0] + r.tangent(1, 1);
        iterations += r.iterations;
        n_plastic += (s1.kappa > 0. ? 1 : 0);
      }
    const auto stop = std::chrono::steady_clock::now();
    if (sink == 1.2345)
      std::printf(" ");
    return std::chrono::duration<double, std::nano>(stop - start).count() / n;
  };

  unsigned long it, np;
  const double  t_el = time_it(hoffman, elastic, it, np);
  std::printf("Hoffman elastic update:  %8.1f ns  (%lu of %u plastic)\n",
              t_el,
              np,
              n);
  {
    const MaterialState s0;
    MaterialState       s1;
    Vector6             stress;
    double              sink  = 0.;
    unsigned int        fast  = 0;
    const auto          start = std::chrono::steady_clock::now();
    for (unsigned int k = 0; k < n; ++k)
      {
        fast +=
          hoffman.update_elastic(elastic[k % n_dirs], s0, s1, 0.1, stress);
        sink += stress[0];
      }
    const auto stop = std::chrono::steady_clock::now();
    if (sink == 1.2345)
      std::printf(" ");
    std::printf("Hoffman elastic, stress-only fast path: %8.1f ns  (%u of %u "
                "taken)\n",
                std::chrono::duration<double, std::nano>(stop - start).count() /
                  n,
                fast,
                n);
  }
  const double t_pl = time_it(hoffman, plastic, it, np);
  std::printf("Hoffman plastic update:  %8.1f ns  (%lu of %u plastic), mean "
              "local iterations %.2f\n",
              t_pl,
              np,
              n,
              double(it) / std::max(1ul, np));
  const double t_rk = time_it(rankine, plastic, it, np);
  std::printf("Rankine update (mixed):  %8.1f ns\n", t_rk);
  return 0;
}
