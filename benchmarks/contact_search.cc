// Cost of the global contact search (contact/contact_search.h) per face for
// 1e3 ... 1e6 faces at constant density, 2-D segments and 3-D quads, each
// rank owning the faces of one slab along x (faces generated on their
// owner); wall time of ContactSearch::search() (slowest rank, best of
// several runs) and its CPU time (summed over the ranks: core-ns per face;
// on a machine shared with other jobs the wall time includes the time the
// ranks waited for a core, the CPU time does not), and the log-log slopes
// of both against N (least squares over all sizes; linear would be 1).
// Usage: [mpirun -np 2] benchmark_contact_search [largest N, default 1e6]
// (as root: OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)

#include <plyfrac/contact/contact_search.h>

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

using namespace dealii;
using namespace plyfrac::contact;

namespace
{
  double
  cpu_seconds()
  {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }

  /// Least-squares slope of y against x.
  double
  slope(const std::vector<double> &x, const std::vector<double> &y)
  {
    const unsigned int m  = x.size();
    double             mx = 0., my = 0., sxy = 0., sxx = 0.;
    for (unsigned int i = 0; i < m; ++i)
      {
        mx += x[i] / m;
        my += y[i] / m;
      }
    for (unsigned int i = 0; i < m; ++i)
      {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
      }
    return sxx > 0. ? sxy / sxx : 0.;
  }

  /// N faces of size about 1 mm, with random positions and orientations at
  /// a density of one face per mm^dim (2-D: 2.5 per mm^2); this rank's
  /// share lies in its slab of x.
  template <int dim>
  std::vector<ContactFace<dim>>
  local_faces(const unsigned long n, double &buffer)
  {
    const unsigned int my_rank =
      Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    const double        size    = std::pow(n / (dim == 2 ? 2.5 : 1.), 1. / dim);
    const unsigned long n_local = n / n_ranks + (my_rank < n % n_ranks);
    unsigned long       first   = 0;
    for (unsigned int r = 0; r < my_rank; ++r)
      first += n / n_ranks + (r < n % n_ranks);
    buffer = 0.1;
    std::mt19937_64                        rng(12345 + my_rank);
    std::uniform_real_distribution<double> U(0., 1.);
    std::vector<ContactFace<dim>>          faces(n_local);
    for (unsigned long f = 0; f < n_local; ++f)
      {
        ContactFace<dim> &face = faces[f];
        face.id                = first + f;
        face.body              = (first + f) / 4; // bodies of 4 faces
        face.n_vertices        = (dim == 2 ? 2 : 4);
        Point<dim> origin;
        origin[0] = size * (my_rank + U(rng)) / n_ranks;
        for (unsigned int d = 1; d < dim; ++d)
          origin[d] = size * U(rng);
        Tensor<1, dim> a, b;
        for (unsigned int d = 0; d < dim; ++d)
          {
            a[d] = U(rng) - 0.5;
            b[d] = U(rng) - 0.5;
          }
        a *= 1. / std::max(a.norm(), 1e-3);
        if constexpr (dim == 2)
          {
            face.vertices[0] = origin;
            face.vertices[1] = origin + a;
          }
        else
          {
            b -= (b * a) * a;
            b *= 1. / std::max(b.norm(), 1e-3);
            face.vertices[0] = origin;
            face.vertices[1] = origin + a;
            face.vertices[2] = origin + b;
            face.vertices[3] = origin + a + b;
          }
      }
    return faces;
  }

  template <int dim>
  void
  run(const unsigned long n_max)
  {
    const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    std::vector<double> log_n, log_t, log_cpu;
    for (unsigned long n = 1000; n <= n_max; n *= 10)
      {
        double             buffer = 0.;
        const auto         faces  = local_faces<dim>(n, buffer);
        const unsigned int n_runs = (n <= 10000 ? 20 : n <= 100000 ? 7 : 4);
        double             best = 1e300, best_cpu = 1e300;
        SearchStatistics   stats;
        for (unsigned int run = 0; run < n_runs; ++run)
          {
            ContactSearch<dim> search(MPI_COMM_WORLD, buffer);
            MPI_Barrier(MPI_COMM_WORLD);
            const auto   t0 = std::chrono::steady_clock::now();
            const double c0 = cpu_seconds();
            search.search(faces);
            const double c = cpu_seconds() - c0;
            const double t = std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - t0)
                               .count();
            best = std::min(best, Utilities::MPI::max(t, MPI_COMM_WORLD));
            best_cpu =
              std::min(best_cpu, Utilities::MPI::sum(c, MPI_COMM_WORLD));
            stats = search.statistics();
          }
        log_n.push_back(std::log(double(n)));
        log_t.push_back(std::log(best));
        log_cpu.push_back(std::log(best_cpu));
        if (root)
          std::printf("%5d %9lu %5u %9lu %9lu %10.2f %8.0f %11.0f\n",
                      dim,
                      n,
                      n_ranks,
                      (unsigned long)stats.n_pairs,
                      (unsigned long)stats.n_faces_sent,
                      1e3 * best,
                      1e9 * best / n,
                      1e9 * best_cpu / n);
      }
    const double s_wall = slope(log_n, log_t), s_cpu = slope(log_n, log_cpu);
    if (root)
      std::printf("%d-D, %u rank(s): log-log slope of time vs N = %.3f "
                  "(limit 1.2): %s; of CPU time: %.3f\n",
                  dim,
                  n_ranks,
                  s_wall,
                  s_wall <= 1.2 ? "ok" : "ABOVE",
                  s_cpu);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned long n_max = (argc > 1 ? std::atof(argv[1]) : 1e6);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::printf("  dim     faces ranks     pairs      sent  time (ms)  ns/face "
                "cpu ns/face\n");
  run<2>(n_max);
  run<3>(n_max);
  return 0;
}
