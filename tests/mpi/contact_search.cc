// Global contact search (contact/contact_search.h):
//  - 52 random fragment configurations (26 in 2-D of segments, 26 in 3-D of
//    bilinear quads and triangles), 10 000 to 12 000 faces each: chains,
//    closed polygons and warped patches of random bodies scattered in a box.
//    The faces are dealt to the ranks by position (each rank a slab along
//    x), at random, and all to one rank; in each case the set of (id, id) pairs
//    found by the search equals a brute-force check of the inflated boxes on
//    rank 0 after gathering every rank's faces (sort and sweep along x, and for
//    the first two configurations of each dimension also the plain double loop
//    over all N (N - 1) / 2 pairs); every pair is reported once, on the rank of
//    its lower id, with the right owner, index and vertices of the partner;
//  - the same with a custom exclusion predicate (bodies whose numbers differ
//    by at most 1 are not paired);
//  - fragments that cross the rank boundary between two searches (half of
//    the bodies moved by +0.35 L, the others by -0.35 L, owners unchanged)
//    lose no pair; a small motion (a quarter of the buffer) does not
//    trigger a new search and update_partner_vertices() brings the partner
//    copies to the new positions, a larger one does trigger;
//  - two rows of segments approaching each other: with a search whenever
//    the trigger asks no pair is found late (already in contact); with
//    too rare searches the late pairs are counted;
//  - closest-point projection against closed forms (1e-12): a point above
//    and below a tilted segment and beyond its end; a tilted rectangle, a
//    tilted parallelogram and a tilted triangle; on a warped quad the
//    projection is orthogonal to both tangents and no farther than the
//    nearest of 10^6 sample points.
// Printed counts do not depend on the number of ranks.
#include <plyfrac/contact/contact_search.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

using namespace dealii;
using namespace plyfrac::contact;

namespace
{
  int failures = 0;

  bool
  root()
  {
    return Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  /// Print "name: ok|FAILED" on rank 0; the condition must be the same on
  /// every rank.
  void
  check(const std::string &name, const bool ok)
  {
    if (!ok)
      ++failures;
    if (root())
      std::cout << name << ": " << (ok ? "ok" : "FAILED") << std::endl;
  }

  bool
  all_ranks(const bool ok)
  {
    return Utilities::MPI::min(ok ? 1u : 0u, MPI_COMM_WORLD) == 1u;
  }

  using IdPair = std::pair<FaceId, FaceId>;

  /// Every rank's vector on rank 0 (plain MPI_Gatherv, no compression).
  std::vector<std::vector<double>>
  gather_to_root(const std::vector<double> &v)
  {
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    int              n = v.size();
    std::vector<int> counts(n_ranks), offsets(n_ranks + 1, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    for (unsigned int r = 0; r < n_ranks; ++r)
      offsets[r + 1] = offsets[r] + counts[r];
    std::vector<double> all(root() ? offsets[n_ranks] : 0);
    MPI_Gatherv(v.data(),
                n,
                MPI_DOUBLE,
                all.data(),
                counts.data(),
                offsets.data(),
                MPI_DOUBLE,
                0,
                MPI_COMM_WORLD);
    std::vector<std::vector<double>> result;
    if (root())
      for (unsigned int r = 0; r < n_ranks; ++r)
        result.emplace_back(all.begin() + offsets[r],
                            all.begin() + offsets[r + 1]);
    return result;
  }

  /// A random configuration: faces, box size L (mm), buffer (mm).
  template <int dim>
  struct Configuration
  {
    std::vector<ContactFace<dim>> faces;
    double                        size;
    double                        buffer;
  };

  /// Bodies in a box of side L chosen for a mean density of
  /// "faces_per_volume" faces of size about 1 mm: in 2-D chains of 1 to 12
  /// segments with random turns and closed polygons of 3 to 8 sides; in
  /// 3-D patches of 1 x 1 to 4 x 4 slightly warped quads in random planes,
  /// a third of them split into triangles. Face orientation (vertex order)
  /// is random, ids are unique and random, the same on every rank.
  template <int dim>
  Configuration<dim>
  random_configuration(const unsigned int seed, const unsigned int n_min)
  {
    std::mt19937_64                        rng(seed);
    std::uniform_real_distribution<double> U(0., 1.);
    Configuration<dim>                     c;
    const double       faces_per_volume = (dim == 2 ? 2.5 : 1.);
    const unsigned int n_target         = n_min + rng() % (n_min / 5);
    c.size   = std::pow(n_target / faces_per_volume, 1. / dim);
    c.buffer = 0.05 + 0.2 * U(rng);
    std::vector<std::vector<Point<dim>>> vertices;
    std::vector<std::uint64_t>           bodies;
    std::uint64_t                        body = 0;
    while (vertices.size() < n_target)
      {
        ++body;
        Point<dim> origin;
        for (unsigned int d = 0; d < dim; ++d)
          origin[d] = c.size * U(rng);
        if constexpr (dim == 2)
          {
            if (U(rng) < 0.7)
              {
                const unsigned int k     = 1 + rng() % 12;
                double             angle = 2. * M_PI * U(rng);
                Point<2>           x     = origin;
                for (unsigned int i = 0; i < k; ++i)
                  {
                    const double h = 0.5 + U(rng);
                    Point<2>     y =
                      x + h * Point<2>(std::cos(angle), std::sin(angle));
                    vertices.push_back({x, y});
                    bodies.push_back(body);
                    x = y;
                    angle += 1.2 * (U(rng) - 0.5);
                  }
              }
            else
              {
                const unsigned int k      = 3 + rng() % 6;
                const double       radius = 0.3 + 0.7 * U(rng);
                const double       phase  = 2. * M_PI * U(rng);
                for (unsigned int i = 0; i < k; ++i)
                  {
                    const double a0 = phase + 2. * M_PI * i / k,
                                 a1 = phase + 2. * M_PI * (i + 1) / k;
                    vertices.push_back(
                      {origin + radius * Point<2>(std::cos(a0), std::sin(a0)),
                       origin + radius * Point<2>(std::cos(a1), std::sin(a1))});
                    bodies.push_back(body);
                  }
              }
          }
        else
          {
            // A random orthonormal frame (t1, t2, n).
            Tensor<1, 3> n;
            do
              {
                for (unsigned int d = 0; d < 3; ++d)
                  n[d] = 2. * U(rng) - 1.;
            } while (n.norm() < 0.1 || n.norm() > 1.);
            n /= n.norm();
            Tensor<1, 3> t1 =
              cross_product_3d(n,
                               std::abs(n[0]) < 0.9
                                 ? Tensor<1, 3>(Point<3>(1., 0., 0.))
                                 : Tensor<1, 3>(Point<3>(0., 1., 0.)));
            t1 /= t1.norm();
            const Tensor<1, 3>    t2 = cross_product_3d(n, t1);
            const unsigned int    m = 1 + rng() % 4, k = 1 + rng() % 4;
            const double          h         = 0.6 + 0.6 * U(rng);
            const bool            triangles = U(rng) < 0.33;
            std::vector<Point<3>> grid((m + 1) * (k + 1));
            for (unsigned int j = 0; j <= k; ++j)
              for (unsigned int i = 0; i <= m; ++i)
                grid[j * (m + 1) + i] =
                  origin + h * (i * t1 + j * t2 + 0.1 * (U(rng) - 0.5) * n);
            for (unsigned int j = 0; j < k; ++j)
              for (unsigned int i = 0; i < m; ++i)
                {
                  const Point<3> &v0 = grid[j * (m + 1) + i],
                                 &v1 = grid[j * (m + 1) + i + 1],
                                 &v2 = grid[(j + 1) * (m + 1) + i],
                                 &v3 = grid[(j + 1) * (m + 1) + i + 1];
                  if (triangles)
                    {
                      vertices.push_back({v0, v1, v2});
                      vertices.push_back({v1, v3, v2});
                      bodies.push_back(body);
                      bodies.push_back(body);
                    }
                  else
                    {
                      vertices.push_back({v0, v1, v2, v3});
                      bodies.push_back(body);
                    }
                }
          }
      }
    std::vector<std::uint64_t> permutation(vertices.size());
    std::iota(permutation.begin(), permutation.end(), 0);
    std::shuffle(permutation.begin(), permutation.end(), rng);
    for (unsigned int f = 0; f < vertices.size(); ++f)
      {
        const FaceId id = (permutation[f] << 20) | (rng() & 0xFFFFF);
        c.faces.emplace_back(id, bodies[f], vertices[f]);
        if (U(rng) < 0.5)
          c.faces.back().reverse_orientation();
      }
    return c;
  }

  /// How faces are dealt to the ranks.
  enum class Dealing
  {
    by_position, // slabs along x
    at_random,
    on_last_rank // all faces on the last rank, the others empty
  };

  /// Owner rank of each face (the same on every rank).
  template <int dim>
  std::vector<unsigned int>
  deal(const Configuration<dim> &c,
       const Dealing             dealing,
       const unsigned int        seed)
  {
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    std::mt19937              rng(seed);
    std::vector<unsigned int> owner(c.faces.size());
    for (unsigned int f = 0; f < c.faces.size(); ++f)
      if (dealing == Dealing::by_position)
        {
          const double x = c.faces[f].point(c.faces[f].reference_center())[0];
          const int slab = static_cast<int>(std::floor(x / c.size * n_ranks));
          owner[f]       = std::min<int>(n_ranks - 1, std::max(0, slab));
        }
      else if (dealing == Dealing::at_random)
        owner[f] = rng() % n_ranks;
      else
        owner[f] = n_ranks - 1;
    return owner;
  }

  /// The faces this rank owns and their positions in the global list.
  template <int dim>
  std::vector<ContactFace<dim>>
  local_faces(const std::vector<ContactFace<dim>> &faces,
              const std::vector<unsigned int>     &owner,
              std::vector<unsigned int>           &global_index)
  {
    const unsigned int my_rank =
      Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    std::vector<ContactFace<dim>> local;
    global_index.clear();
    for (unsigned int f = 0; f < faces.size(); ++f)
      if (owner[f] == my_rank)
        {
          local.push_back(faces[f]);
          global_index.push_back(f);
        }
    return local;
  }

  /// Flatten faces to doubles: id, body, n_vertices, then 4 x dim coordinates.
  template <int dim>
  std::vector<double>
  flatten(const std::vector<ContactFace<dim>> &faces)
  {
    std::vector<double> v;
    for (const auto &f : faces)
      {
        v.push_back(static_cast<double>(f.id >> 32));
        v.push_back(static_cast<double>(f.id & 0xFFFFFFFFu));
        v.push_back(static_cast<double>(f.body));
        v.push_back(f.n_vertices);
        for (unsigned int i = 0; i < ContactFace<dim>::max_vertices; ++i)
          for (unsigned int d = 0; d < dim; ++d)
            v.push_back(f.vertices[i][d]);
      }
    return v;
  }

  template <int dim>
  std::vector<ContactFace<dim>>
  unflatten(const std::vector<double> &v)
  {
    const unsigned int stride = 4 + ContactFace<dim>::max_vertices * dim;
    std::vector<ContactFace<dim>> faces(v.size() / stride);
    for (unsigned int f = 0; f < faces.size(); ++f)
      {
        const double *x = &v[f * stride];
        faces[f].id =
          (static_cast<FaceId>(x[0]) << 32) | static_cast<FaceId>(x[1]);
        faces[f].body       = static_cast<std::uint64_t>(x[2]);
        faces[f].n_vertices = static_cast<unsigned int>(x[3]);
        for (unsigned int i = 0; i < ContactFace<dim>::max_vertices; ++i)
          for (unsigned int d = 0; d < dim; ++d)
            faces[f].vertices[i][d] = x[4 + i * dim + d];
      }
    return faces;
  }

  /// Inflated boxes (extended by half the buffer on every side), computed
  /// here from the vertices: lower and upper corners, dim values per face.
  template <int dim>
  void
  inflated_boxes(const std::vector<ContactFace<dim>> &faces,
                 const double                         buffer,
                 std::vector<double>                 &lo,
                 std::vector<double>                 &hi)
  {
    lo.resize(faces.size() * dim);
    hi.resize(faces.size() * dim);
    for (unsigned int f = 0; f < faces.size(); ++f)
      for (unsigned int d = 0; d < dim; ++d)
        {
          double a = faces[f].vertices[0][d], b = a;
          for (unsigned int v = 1; v < faces[f].n_vertices; ++v)
            {
              a = std::min(a, faces[f].vertices[v][d]);
              b = std::max(b, faces[f].vertices[v][d]);
            }
          lo[f * dim + d] = a - 0.5 * buffer;
          hi[f * dim + d] = b + 0.5 * buffer;
        }
  }

  /// Faces whose bodies differ by at most this are not paired (0: the
  /// search's default, faces of the same body).
  std::uint64_t excluded_body_distance = 0;

  template <int dim>
  bool
  paired(const ContactFace<dim> &a, const ContactFace<dim> &b)
  {
    const std::uint64_t d =
      (a.body > b.body ? a.body - b.body : b.body - a.body);
    return d > excluded_body_distance;
  }

  /// Whether the closed boxes i and j meet.
  template <int dim>
  bool
  meet(const std::vector<double> &lo,
       const std::vector<double> &hi,
       const unsigned int         i,
       const unsigned int         j)
  {
    for (unsigned int d = 0; d < dim; ++d)
      if (lo[i * dim + d] > hi[j * dim + d] ||
          lo[j * dim + d] > hi[i * dim + d])
        return false;
    return true;
  }

  /// All pairs of faces of different bodies whose inflated boxes meet: a
  /// double loop over all N (N - 1) / 2 pairs.
  template <int dim>
  std::vector<IdPair>
  all_pairs_check(const std::vector<ContactFace<dim>> &faces,
                  const double                         buffer)
  {
    std::vector<double> lo, hi;
    inflated_boxes(faces, buffer, lo, hi);
    std::vector<IdPair> pairs;
    for (unsigned int i = 0; i < faces.size(); ++i)
      for (unsigned int j = i + 1; j < faces.size(); ++j)
        if (meet<dim>(lo, hi, i, j) && paired(faces[i], faces[j]))
          pairs.emplace_back(std::min(faces[i].id, faces[j].id),
                             std::max(faces[i].id, faces[j].id));
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  }

  /// The same pairs by sort and sweep: with the faces sorted by the lower x
  /// bound of their boxes, face j after face i can only meet i while
  /// lo_x(j) <= hi_x(i), so the inner loop stops at the first j beyond.
  template <int dim>
  std::vector<IdPair>
  sweep_check(const std::vector<ContactFace<dim>> &faces, const double buffer)
  {
    std::vector<double> lo, hi;
    inflated_boxes(faces, buffer, lo, hi);
    std::vector<unsigned int> order(faces.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) {
      return lo[a * dim] < lo[b * dim];
    });
    std::vector<IdPair> pairs;
    for (unsigned int a = 0; a < order.size(); ++a)
      for (unsigned int b = a + 1;
           b < order.size() && lo[order[b] * dim] <= hi[order[a] * dim];
           ++b)
        {
          const unsigned int i = order[a], j = order[b];
          if (meet<dim>(lo, hi, i, j) && paired(faces[i], faces[j]))
            pairs.emplace_back(std::min(faces[i].id, faces[j].id),
                               std::max(faces[i].id, faces[j].id));
        }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
  }

  /**
   * Check the search's result on all ranks against the global face list
   * (owner, index, vertices of every partner) and, on rank 0, the gathered
   * pair set against brute force over the gathered faces. Returns whether
   * everything agrees (the same on every rank); n_pairs is the brute-force
   * count.
   */
  template <int dim>
  bool
  verify(const ContactSearch<dim>            &search,
         const std::vector<ContactFace<dim>> &faces,
         const std::vector<unsigned int>     &owner,
         const std::vector<ContactFace<dim>> &local,
         const double                         buffer,
         std::size_t                         &n_pairs,
         const bool                           all_pairs = false)
  {
    const unsigned int my_rank =
      Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    // Position of each face in the global list and in its owner's list.
    std::unordered_map<FaceId, unsigned int> global_of;
    std::vector<unsigned int>                index_on_owner(faces.size());
    {
      std::vector<unsigned int> count(
        Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD), 0);
      for (unsigned int f = 0; f < faces.size(); ++f)
        {
          global_of[faces[f].id] = f;
          index_on_owner[f]      = count[owner[f]]++;
        }
    }
    bool                ok = true;
    std::vector<double> found;
    for (const ContactPair &p : search.pairs())
      {
        const auto it = global_of.find(p.partner_id);
        ok = ok && it != global_of.end() && p.local_id < p.partner_id &&
             local[p.local_face].id == p.local_id;
        if (it == global_of.end())
          continue;
        const ContactFace<dim> &partner = search.partner(p);
        const ContactFace<dim> &truth   = faces[it->second];
        ok                              = ok && partner.id == p.partner_id &&
             partner.n_vertices == truth.n_vertices &&
             partner.body == truth.body &&
             p.partner_rank == owner[it->second] &&
             p.partner_index == index_on_owner[it->second];
        for (unsigned int v = 0; v < truth.n_vertices; ++v)
          ok = ok && partner.vertices[v] == truth.vertices[v];
        found.push_back(static_cast<double>(p.local_id >> 32));
        found.push_back(static_cast<double>(p.local_id & 0xFFFFFFFFu));
        found.push_back(static_cast<double>(p.partner_id >> 32));
        found.push_back(static_cast<double>(p.partner_id & 0xFFFFFFFFu));
      }
    (void)my_rank;

    const auto gathered_pairs = gather_to_root(found);
    const auto gathered_faces = gather_to_root(flatten(local));
    bool       equal          = true;
    n_pairs                   = 0;
    if (root())
      {
        std::vector<IdPair> production;
        for (const auto &v : gathered_pairs)
          for (unsigned int k = 0; k + 4 <= v.size(); k += 4)
            production.emplace_back((static_cast<FaceId>(v[k]) << 32) |
                                      static_cast<FaceId>(v[k + 1]),
                                    (static_cast<FaceId>(v[k + 2]) << 32) |
                                      static_cast<FaceId>(v[k + 3]));
        std::sort(production.begin(), production.end());
        std::vector<ContactFace<dim>> all;
        for (const auto &v : gathered_faces)
          {
            const auto part = unflatten<dim>(v);
            all.insert(all.end(), part.begin(), part.end());
          }
        const std::vector<IdPair> reference = sweep_check(all, buffer);
        if (all_pairs)
          equal = all_pairs_check(all, buffer) == reference;
        equal = equal && all.size() == faces.size() &&
                production == reference &&
                search.statistics().n_pairs == reference.size();
        n_pairs = reference.size();
      }
    n_pairs = Utilities::MPI::broadcast(MPI_COMM_WORLD, n_pairs, 0);
    return all_ranks(ok) && Utilities::MPI::broadcast(MPI_COMM_WORLD, equal, 0);
  }

  /// Random configurations, each searched with faces dealt by position and
  /// at random.
  template <int dim>
  void
  random_configurations(const unsigned int n_configurations,
                        unsigned long     &n_faces_total,
                        unsigned long     &n_pairs_total,
                        unsigned int      &n_equal)
  {
    // The first configurations also compare the sweep with the plain
    // double loop over all pairs.
    const unsigned int n_all_pairs = 2;
    for (unsigned int k = 0; k < n_configurations; ++k)
      {
        const auto  c       = random_configuration<dim>(1000 * dim + k, 10000);
        bool        ok      = true;
        std::size_t n_pairs = 0;
        for (const Dealing dealing :
             {Dealing::by_position, Dealing::at_random, Dealing::on_last_rank})
          {
            const auto                owner = deal(c, dealing, 77 + k);
            std::vector<unsigned int> index;
            const auto         local = local_faces(c.faces, owner, index);
            ContactSearch<dim> search(MPI_COMM_WORLD, c.buffer);
            search.search(local);
            ok = verify(search,
                        c.faces,
                        owner,
                        local,
                        c.buffer,
                        n_pairs,
                        k < n_all_pairs && dealing == Dealing::by_position) &&
                 ok;
          }
        if (root())
          std::cout
            << dim << "-D configuration " << k << ": " << c.faces.size()
            << " faces, " << n_pairs
            << " pairs; pairs equal (by position, at random, on one rank"
            << (k < n_all_pairs ? "; reference = all-pairs check" : "")
            << "): " << (ok ? "yes" : "NO") << std::endl;
        if (!ok)
          ++failures;
        n_faces_total += c.faces.size();
        n_pairs_total += n_pairs;
        n_equal += ok;
      }
  }

  /// A custom exclusion predicate: faces of bodies that differ by at most
  /// 1 are not paired; compared with brute force under the same rule.
  template <int dim>
  void
  custom_exclusion()
  {
    const auto                c = random_configuration<dim>(5151 + dim, 10000);
    const auto                owner = deal(c, Dealing::by_position, 3);
    std::vector<unsigned int> index;
    const auto                local = local_faces(c.faces, owner, index);
    ContactSearch<dim>        search(MPI_COMM_WORLD, c.buffer);
    search.set_exclusion(
      [](const ContactFace<dim> &a, const ContactFace<dim> &b) {
        return !paired(a, b);
      });
    excluded_body_distance = 1;
    search.search(local);
    std::size_t n_pairs = 0;
    const bool  ok = verify(search, c.faces, owner, local, c.buffer, n_pairs);
    excluded_body_distance = 0;
    if (root())
      std::cout << dim
                << "-D custom exclusion (bodies differing by at most 1): "
                << c.faces.size() << " faces, " << n_pairs
                << " pairs; pairs equal: " << (ok ? "yes" : "NO") << std::endl;
    if (!ok)
      ++failures;
  }

  /// Bodies cross the rank boundary between two searches; small motions
  /// and the trigger.
  template <int dim>
  void
  moving_fragments()
  {
    auto                      c = random_configuration<dim>(4242 + dim, 10000);
    const auto                owner = deal(c, Dealing::by_position, 1);
    std::vector<unsigned int> index;
    auto                      local = local_faces(c.faces, owner, index);
    ContactSearch<dim>        search(MPI_COMM_WORLD, c.buffer);
    search.search(local);
    std::size_t n_pairs = 0;
    bool        ok = verify(search, c.faces, owner, local, c.buffer, n_pairs);

    // A small rigid translation of each body, at most a quarter of the
    // buffer: no new search needed; the partner copies follow.
    auto move = [&](const auto &shift) {
      for (auto &f : c.faces)
        for (unsigned int v = 0; v < f.n_vertices; ++v)
          f.vertices[v] += shift(f.body);
      for (unsigned int i = 0; i < local.size(); ++i)
        local[i] = c.faces[index[i]];
    };
    auto small = [&](const std::uint64_t body) {
      std::mt19937_64 rng(body);
      Tensor<1, dim>  t;
      for (unsigned int d = 0; d < dim; ++d)
        t[d] = std::uniform_real_distribution<double>(-1., 1.)(rng);
      return (0.25 * c.buffer / std::sqrt(1. * dim)) * t;
    };
    move(small);
    const bool quiet = !search.search_needed(local);
    search.update_partner_vertices(local);
    bool follow = true;
    {
      std::unordered_map<FaceId, unsigned int> global_of;
      for (unsigned int f = 0; f < c.faces.size(); ++f)
        global_of[c.faces[f].id] = f;
      for (const auto &p : search.pairs())
        for (unsigned int v = 0;
             v < c.faces[global_of[p.partner_id]].n_vertices;
             ++v)
          follow = follow && search.partner(p).vertices[v] ==
                               c.faces[global_of[p.partner_id]].vertices[v];
    }
    check(std::to_string(dim) +
            "-D small motion (1/4 buffer): no new search needed",
          quiet && search.max_displacement_since_search(local) <=
                     0.25 * c.buffer * (1. + 1e-12));
    check(std::to_string(dim) +
            "-D small motion: partner copies follow their owners",
          all_ranks(follow));

    // Bodies left of the middle jump by +0.35 L, the others by -0.35 L: most
    // fragments now lie on the other rank's side.
    std::unordered_map<std::uint64_t, double> centre, count;
    for (const auto &f : c.faces)
      {
        centre[f.body] += f.point(f.reference_center())[0];
        count[f.body] += 1.;
      }
    move([&](const std::uint64_t body) {
      Tensor<1, dim> t;
      t[0] =
        (centre[body] / count[body] < 0.5 * c.size ? 0.35 : -0.35) * c.size;
      return t;
    });
    const bool needed = search.search_needed(local);
    search.search(local);
    std::size_t n_pairs_after = 0;
    const bool  kept =
      verify(search, c.faces, owner, local, c.buffer, n_pairs_after);
    check(std::to_string(dim) + "-D large motion: new search needed", needed);
    if (root())
      std::cout << dim
                << "-D fragments crossing the rank boundary: " << c.faces.size()
                << " faces, " << n_pairs << " pairs before, " << n_pairs_after
                << " after (" << search.statistics().n_new_pairs << " new, "
                << search.statistics().n_late_pairs
                << " already in contact); pairs equal: "
                << (ok && kept ? "yes" : "NO") << std::endl;
    if (!(ok && kept))
      ++failures;
  }

  /// Two rows of 50 unit segments, normals facing, the upper row moving
  /// down by 0.2 buffers per step through the lower one: a search whenever
  /// the trigger asks finds every pair before contact (no late pair);
  /// searches every 18 steps (3.6 buffers of motion) find them only after
  /// penetration.
  void
  approaching_rows()
  {
    const double       buffer = 0.1;
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    const unsigned int my_rank =
      Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    auto faces_at = [&](const double y) {
      std::vector<ContactFace<2>> faces;
      for (unsigned int i = 0; i < 50; ++i)
        if (i % n_ranks == my_rank)
          {
            // Lower row, normal +y: from right to left.
            faces.emplace_back(2 * i,
                               1,
                               std::vector<Point<2>>{Point<2>(i + 1., 0.),
                                                     Point<2>(i, 0.)});
            // Upper row, normal -y: from left to right, shifted by 0.5.
            faces.emplace_back(2 * i + 1,
                               2,
                               std::vector<Point<2>>{Point<2>(i + 0.5, y),
                                                     Point<2>(i + 1.5, y)});
          }
      return faces;
    };
    for (const bool by_trigger : {true, false})
      {
        ContactSearch<2> search(MPI_COMM_WORLD, buffer);
        std::uint64_t    n_searches = 0, n_late = 0, n_pairs = 0;
        for (unsigned int step = 0; step <= 25; ++step)
          {
            const auto faces = faces_at(3. * buffer - 0.2 * buffer * step);
            if (by_trigger ? search.search_needed(faces) : step % 18 == 0)
              {
                search.search(faces);
                ++n_searches;
                n_late += search.statistics().n_late_pairs;
                n_pairs = std::max(n_pairs, search.statistics().n_pairs);
              }
          }
        if (root())
          std::cout << "approaching rows, "
                    << (by_trigger ? "search when the trigger asks"
                                   : "search every 18 steps")
                    << ": " << n_searches << " searches, " << n_pairs
                    << " pairs, " << n_late << " late pairs" << std::endl;
        if (by_trigger && n_late != 0)
          ++failures;
      }
  }

  /// Rotation about the axis (1, 2, 3) by 0.7 rad.
  Tensor<2, 3>
  rotation()
  {
    Tensor<1, 3> a = Point<3>(1., 2., 3.);
    a /= a.norm();
    const double c = std::cos(0.7), s = std::sin(0.7);
    Tensor<2, 3> r;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        r[i][j] = c * (i == j) + (1. - c) * a[i] * a[j];
    r[0][1] -= s * a[2];
    r[0][2] += s * a[1];
    r[1][0] += s * a[2];
    r[1][2] -= s * a[0];
    r[2][0] -= s * a[1];
    r[2][1] += s * a[0];
    return r;
  }

  bool
  close(const double a, const double b)
  {
    return std::abs(a - b) <= 1e-12;
  }

  void
  analytic_projections()
  {
    // Segment from (1, 1) to (4, 5): tangent (0.6, 0.8), normal (0.8, -0.6).
    const ContactFace<2> segment(1, 1, {Point<2>(1, 1), Point<2>(4, 5)});
    const Tensor<1, 2>   t = Point<2>(0.6, 0.8), n = Point<2>(0.8, -0.6);
    {
      const Point<2> p = Point<2>(1, 1) + 1.5 * t + 0.7 * n;
      const auto     r = project_point(p, segment);
      check("segment: point above, gap 0.7, xi 0.3 (1e-12)",
            close(r.gap, 0.7) && close(r.distance, 0.7) &&
              close(r.reference_point[0], 0.3) &&
              r.point.distance(Point<2>(1.9, 2.2)) < 1e-12 &&
              (r.normal - n).norm() < 1e-12 && r.inside && !in_contact(r, 0.));
    }
    {
      const Point<2> p = Point<2>(1, 1) + 3. * t - 0.2 * n;
      const auto     r = project_point(p, segment);
      check("segment: point below, gap -0.2, xi 0.6, in contact (1e-12)",
            close(r.gap, -0.2) && close(r.reference_point[0], 0.6) &&
              r.inside && in_contact(r, 0.));
    }
    {
      const Point<2> p = Point<2>(4, 5) + 0.5 * t + 0.1 * n;
      const auto     r = project_point(p, segment);
      check("segment: point beyond the end, clamped to xi 1 (1e-12)",
            close(r.reference_point[0], 1.) && !r.inside &&
              close(r.distance, std::sqrt(0.26)) && close(r.gap, 0.1));
    }

    // Tilted planar faces in 3-D: c + R (local coordinates).
    const Tensor<2, 3> R = rotation();
    const Point<3>     c(0.3, -1.2, 2.5);
    auto at = [&](const double x, const double y, const double z) {
      return c + R * Tensor<1, 3>(Point<3>(x, y, z));
    };
    const Tensor<1, 3> normal = R * Tensor<1, 3>(Point<3>(0., 0., 1.));
    {
      const ContactFace<3> quad(
        1, 1, {at(0, 0, 0), at(2, 0, 0), at(0, 1, 0), at(2, 1, 0)});
      const auto r  = project_point(at(0.6, 0.8, 0.45), quad);
      const auto r2 = project_point(at(1.8, 0.1, -0.3), quad);
      check("tilted rectangle: gap 0.45 at (0.3, 0.8), gap -0.3 at (0.9, "
            "0.1) (1e-12)",
            close(r.gap, 0.45) && close(r.reference_point[0], 0.3) &&
              close(r.reference_point[1], 0.8) &&
              r.point.distance(at(0.6, 0.8, 0)) < 1e-12 &&
              (r.normal - normal).norm() < 1e-12 && r.inside &&
              close(r2.gap, -0.3) && close(r2.reference_point[0], 0.9) &&
              close(r2.reference_point[1], 0.1) && in_contact(r2, 0.));
      const auto r3 = project_point(at(2.5, 0.5, 0.2), quad);
      check("tilted rectangle: point beyond an edge, clamped to (1, 0.5) "
            "(1e-12)",
            !r3.inside && close(r3.reference_point[0], 1.) &&
              close(r3.reference_point[1], 0.5) &&
              close(r3.distance, std::sqrt(0.29)) && close(r3.gap, 0.2));
    }
    {
      // Parallelogram: x = (2 xi + 0.5 eta, eta, 0) locally.
      const ContactFace<3> parallelogram(
        2, 1, {at(0, 0, 0), at(2, 0, 0), at(0.5, 1, 0), at(2.5, 1, 0)});
      const auto r =
        project_point(at(2 * 0.4 + 0.5 * 0.7, 0.7, 0.25), parallelogram);
      check("tilted parallelogram: gap 0.25 at (0.4, 0.7) (1e-12)",
            close(r.gap, 0.25) && close(r.reference_point[0], 0.4) &&
              close(r.reference_point[1], 0.7) && r.inside);
    }
    {
      const ContactFace<3> triangle(3,
                                    1,
                                    {at(0, 0, 0), at(2, 0, 0), at(0, 1, 0)});
      const auto           r = project_point(at(0.5, 0.25, 0.3), triangle);
      const auto r2 = project_point(at(1.5, 0.5, -0.1), triangle); // beyond
      check("tilted triangle: gap 0.3 at (0.25, 0.25); a point beyond the "
            "hypotenuse is clamped to it (1e-12)",
            close(r.gap, 0.3) && close(r.reference_point[0], 0.25) &&
              close(r.reference_point[1], 0.25) && r.inside && !r2.inside &&
              close(r2.reference_point[0] + r2.reference_point[1], 1.));
    }
    {
      // Warped quad: orthogonality and no sample point nearer.
      const ContactFace<3> warped(4,
                                  1,
                                  {Point<3>(0, 0, 0),
                                   Point<3>(1.1, 0.1, 0.2),
                                   Point<3>(-0.1, 0.9, -0.15),
                                   Point<3>(1.0, 1.2, 0.3)});
      bool                 ok = true;
      for (const Point<3> &p : {Point<3>(0.4, 0.5, 0.6),
                                Point<3>(0.8, 0.2, -0.4),
                                Point<3>(0.1, 0.7, 0.05)})
        {
          const auto         r = project_point(p, warped);
          const auto        &x = warped.vertices;
          const double       s = r.reference_point[0], e = r.reference_point[1];
          const Tensor<1, 3> cxe        = x[0] - x[1] - x[2] + x[3];
          const Tensor<1, 3> tx         = x[1] - x[0] + e * cxe;
          const Tensor<1, 3> te         = x[2] - x[0] + s * cxe;
          double             sample_min = 1e300;
          for (unsigned int i = 0; i <= 1000; ++i)
            for (unsigned int j = 0; j <= 1000; ++j)
              sample_min = std::min(sample_min,
                                    p.distance(warped.point(
                                      Point<2>(i / 1000., j / 1000.))));
          ok = ok && r.inside && std::abs((p - r.point) * tx) < 1e-12 &&
               std::abs((p - r.point) * te) < 1e-12 &&
               r.distance <= sample_min + 1e-12 &&
               close(std::abs(r.gap), r.distance);
        }
      check("warped quad: projection orthogonal to both tangents (1e-12), no "
            "sample point nearer",
            ok);
    }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  analytic_projections();

  unsigned long n_faces = 0, n_pairs = 0;
  unsigned int  n_equal = 0;
  random_configurations<2>(26, n_faces, n_pairs, n_equal);
  random_configurations<3>(26, n_faces, n_pairs, n_equal);
  if (root())
    std::cout << "random configurations: 52, faces " << n_faces << ", pairs "
              << n_pairs << ", pairs equal in " << n_equal << " of 52"
              << std::endl;

  custom_exclusion<2>();
  custom_exclusion<3>();
  moving_fragments<2>();
  moving_fragments<3>();
  approaching_rows();

  return failures;
}
