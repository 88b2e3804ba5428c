// Cost of one interface-point update (local frame, IM7/8552 defaults) per
// branch: bonded extrinsic point below onset (the onset check only),
// penalty bond elastic, softening on loading (penalty bond and bilinear),
// and contact after failure in stick and in slip.
// Usage: benchmark_interface_point [n_updates]   (default 1000000)

#include <plyfrac/interface/extrinsic_bilinear_law.h>
#include <plyfrac/interface/interface_law.h>
#include <plyfrac/interface/penalty_bond_law.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace plyfrac::interface;

namespace
{
  /// Mean time (ns) of law.update(jumps[k], state, next) over n updates.
  template <typename Update>
  double
  time_it(const unsigned int                  n,
          const std::vector<Eigen::Vector3d> &jumps,
          const Update                       &update)
  {
    double     sink  = 0.;
    const auto start = std::chrono::steady_clock::now();
    for (unsigned int k = 0; k < n; ++k)
      {
        const InterfaceResponse r = update(jumps[k % jumps.size()]);
        sink += r.traction[0] + r.tangent(1, 1);
      }
    const auto stop = std::chrono::steady_clock::now();
    if (sink == 1.2345)
      std::printf(" ");
    return std::chrono::duration<double, std::nano>(stop - start).count() / n;
  }
} // namespace

int
main(int argc, char **argv)
{
  const unsigned int         n = (argc > 1 ? std::atoi(argv[1]) : 1000000);
  const InterfaceParameters  prm;
  const PenaltyBondLaw       penalty(prm);
  const ExtrinsicBilinearLaw bilinear(prm);
  const double               N = prm.normal_strength, Kn = prm.normal_stiffness;
  const double               S = prm.shear_strength, Ks = prm.shear_stiffness;

  std::mt19937                           rng(1);
  std::uniform_real_distribution<double> U(-1., 1.);
  const unsigned int                     n_jumps = 1024;
  // Jumps in units of the onset opening per component; mostly opening.
  auto jumps = [&](const double scale, const double normal_shift) {
    std::vector<Eigen::Vector3d> v(n_jumps);
    for (auto &j : v)
      j = scale * Eigen::Vector3d((U(rng) + normal_shift) * N / Kn,
                                  U(rng) * S / Ks,
                                  U(rng) * S / Ks);
    return v;
  };
  const auto elastic   = jumps(0.4, 0.);
  const auto softening = jumps(3., 1.5);
  // Contact: gap -50 MPa / Kn, slip within / beyond the stick range.
  std::vector<Eigen::Vector3d> stick(n_jumps), slip(n_jumps);
  for (unsigned int i = 0; i < n_jumps; ++i)
    {
      const double g = -50. / Kn, r = prm.friction_coefficient * 50. / Ks;
      stick[i] = Eigen::Vector3d(g, 0.5 * r * U(rng), 0.5 * r * U(rng));
      slip[i]  = Eigen::Vector3d(g, 5. * r * U(rng), 5. * r * U(rng));
    }

  // Old states: bonded, softening (penalty: after an opening of 2 x the
  // onset opening in mode I; bilinear: initiated at (N, 0, 0)), failed.
  const InterfaceState bonded = penalty.initial_state();
  InterfaceState       soft_penalty, soft_bilinear = bilinear.initial_state();
  penalty.update(Eigen::Vector3d(2. * N / Kn, 0., 0.), bonded, soft_penalty);
  bilinear.initiate(Eigen::Vector3d::Zero(),
                    Eigen::Vector3d(N, 0., 0.),
                    soft_bilinear);
  const InterfaceState  failed = penalty.failed_state();
  InterfaceState        next;
  const Eigen::Vector3d intact(0.5 * N, 0.3 * S, 0.);

  std::printf("ns per interface-point update (%u updates each)\n", n);
  std::printf("  bilinear, bonded (onset check only):  %7.1f\n",
              time_it(n, elastic, [&](const Eigen::Vector3d &j) {
                return bilinear.update_with_onset_check(j,
                                                        intact,
                                                        bonded,
                                                        next);
              }));
  std::printf("  penalty bond, elastic:                %7.1f\n",
              time_it(n, elastic, [&](const Eigen::Vector3d &j) {
                return penalty.update(j, bonded, next);
              }));
  std::printf("  penalty bond, softening:              %7.1f\n",
              time_it(n, softening, [&](const Eigen::Vector3d &j) {
                return penalty.update(j, soft_penalty, next);
              }));
  std::printf("  bilinear, softening:                  %7.1f\n",
              time_it(n, softening, [&](const Eigen::Vector3d &j) {
                return bilinear.update(j, soft_bilinear, next);
              }));
  std::printf("  contact, stick:                       %7.1f\n",
              time_it(n, stick, [&](const Eigen::Vector3d &j) {
                return penalty.update(j, failed, next);
              }));
  std::printf("  contact, slip:                        %7.1f\n",
              time_it(n, slip, [&](const Eigen::Vector3d &j) {
                return penalty.update(j, failed, next);
              }));
  return 0;
}
