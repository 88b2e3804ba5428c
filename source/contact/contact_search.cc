#include <plyfrac/contact/contact_search.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/numerics/rtree.h>

#include <algorithm>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <iterator>
#include <type_traits>

namespace plyfrac
{
  namespace contact
  {
    using namespace dealii;
    namespace bgi = boost::geometry::index;

    namespace
    {
      /// A face as it travels between ranks: trivially copyable, so that
      /// Utilities::pack() copies vectors of it bytewise.
      template <int dim>
      struct FaceMessage
      {
        FaceId        id;
        std::uint64_t body;
        std::uint32_t index;
        std::uint32_t n_vertices;
        double        x[ContactFace<dim>::max_vertices * dim];

        /// Only for BOOST's generic path, which pack() never takes here.
        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &id &body &index &n_vertices &x;
        }
      };
      static_assert(std::is_trivially_copyable<FaceMessage<3>>::value,
                    "FaceMessage must be trivially copyable");

      template <int dim>
      FaceMessage<dim>
      to_message(const ContactFace<dim> &face, const unsigned int index)
      {
        FaceMessage<dim> m;
        m.id         = face.id;
        m.body       = face.body;
        m.index      = index;
        m.n_vertices = face.n_vertices;
        for (unsigned int v = 0; v < ContactFace<dim>::max_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            m.x[v * dim + d] = (v < face.n_vertices ? face.vertices[v][d] : 0.);
        return m;
      }

      template <int dim>
      ContactFace<dim>
      from_message(const FaceMessage<dim> &m)
      {
        ContactFace<dim> face;
        face.id         = m.id;
        face.body       = m.body;
        face.n_vertices = m.n_vertices;
        for (unsigned int v = 0; v < ContactFace<dim>::max_vertices; ++v)
          for (unsigned int d = 0; d < dim; ++d)
            face.vertices[v][d] = m.x[v * dim + d];
        return face;
      }

      /// Closest point of the segment a-b to p: parameter in [0, 1] and
      /// whether the unclamped parameter was already in [0, 1].
      template <int dim>
      std::pair<double, bool>
      closest_on_segment(const Point<dim> &p,
                         const Point<dim> &a,
                         const Point<dim> &b)
      {
        const Tensor<1, dim> t      = b - a;
        const double         length = t * t;
        if (length == 0.)
          return {0., false};
        const double s = ((p - a) * t) / length;
        if (s < 0.)
          return {0., false};
        if (s > 1.)
          return {1., false};
        return {s, true};
      }

      /// Fill the gap and distance of a projection from its point and
      /// normal.
      template <int dim>
      void
      finish(const Point<dim> &p, Projection<dim> &r)
      {
        r.gap      = (p - r.point) * r.normal;
        r.distance = p.distance(r.point);
      }

      Projection<2>
      project_on_segment(const Point<2> &p, const ContactFace<2> &face)
      {
        Projection<2> r;
        const auto [s, inside] =
          closest_on_segment(p, face.vertices[0], face.vertices[1]);
        r.reference_point = Point<1>(s);
        r.point           = face.point(r.reference_point);
        r.normal          = face.normal(r.reference_point);
        r.inside          = inside;
        finish(p, r);
        return r;
      }

      /// Candidates on the straight edges of a triangle or quad: the edge's
      /// end vertices and the reference coordinates of its two ends.
      struct Edge
      {
        unsigned int a, b;
        double       xi0, eta0, xi1, eta1;
      };

      const Edge triangle_edges[3] = {{0, 1, 0., 0., 1., 0.},
                                      {1, 2, 1., 0., 0., 1.},
                                      {0, 2, 0., 0., 0., 1.}};
      const Edge quad_edges[4]     = {{0, 1, 0., 0., 1., 0.},
                                      {2, 3, 0., 1., 1., 1.},
                                      {0, 2, 0., 0., 0., 1.},
                                      {1, 3, 1., 0., 1., 1.}};

      /// The nearest of the edge points to p (3-D), as a projection with
      /// inside = false.
      Projection<3>
      nearest_on_edges(const Point<3>       &p,
                       const ContactFace<3> &face,
                       const Edge           *edges,
                       const unsigned int    n_edges)
      {
        Projection<3> best;
        for (unsigned int e = 0; e < n_edges; ++e)
          {
            const Edge  &edge = edges[e];
            const double s    = closest_on_segment(p,
                                                face.vertices[edge.a],
                                                face.vertices[edge.b])
                               .first;
            const Point<2> xi((1. - s) * edge.xi0 + s * edge.xi1,
                              (1. - s) * edge.eta0 + s * edge.eta1);
            const Point<3> x = face.point(xi);
            const double   d = p.distance(x);
            if (d < best.distance)
              {
                best.distance        = d;
                best.point           = x;
                best.reference_point = xi;
              }
          }
        best.normal = face.normal(best.reference_point);
        best.inside = false;
        finish(p, best);
        return best;
      }

      Projection<3>
      project_on_triangle(const Point<3> &p, const ContactFace<3> &face)
      {
        const Tensor<1, 3> e1 = face.vertices[1] - face.vertices[0];
        const Tensor<1, 3> e2 = face.vertices[2] - face.vertices[0];
        const Tensor<1, 3> w  = p - face.vertices[0];
        const double       a = e1 * e1, b = e1 * e2, c = e2 * e2;
        const double       f = w * e1, g = w * e2;
        const double       det = a * c - b * b;
        if (det > 0.)
          {
            const double xi  = (c * f - b * g) / det;
            const double eta = (a * g - b * f) / det;
            if (xi >= 0. && eta >= 0. && xi + eta <= 1.)
              {
                Projection<3> r;
                r.reference_point = Point<2>(xi, eta);
                r.point           = face.point(r.reference_point);
                r.normal          = face.normal(r.reference_point);
                r.inside          = true;
                finish(p, r);
                return r;
              }
          }
        return nearest_on_edges(p, face, triangle_edges, 3);
      }

      Projection<3>
      project_on_quad(const Point<3> &p, const ContactFace<3> &face)
      {
        const auto        &x   = face.vertices;
        const Tensor<1, 3> a   = x[1] - x[0];               // d/dxi at eta=0
        const Tensor<1, 3> b   = x[2] - x[0];               // d/deta at xi=0
        const Tensor<1, 3> cxe = x[0] - x[1] - x[2] + x[3]; // d2/dxi deta

        // Newton on f(xi) = |x(xi) - p|^2 / 2 from the centre.
        double xi = 0.5, eta = 0.5;
        bool   converged = false;
        for (unsigned int it = 0; it < 50; ++it)
          {
            const Point<3>     q  = face.point(Point<2>(xi, eta));
            const Tensor<1, 3> r  = q - p;
            const Tensor<1, 3> tx = a + eta * cxe;
            const Tensor<1, 3> te = b + xi * cxe;
            const double       g0 = r * tx, g1 = r * te;
            const double       h00 = tx * tx, h11 = te * te;
            double             h01 = tx * te + r * cxe;
            if (h00 * h11 - h01 * h01 <= 1e-14 * h00 * h11)
              h01 = tx * te; // Gauss-Newton where not convex
            const double det = h00 * h11 - h01 * h01;
            if (!(det > 0.))
              break;
            const double dxi  = -(h11 * g0 - h01 * g1) / det;
            const double deta = -(h00 * g1 - h01 * g0) / det;
            xi += dxi;
            eta += deta;
            if (std::abs(xi) > 1e3 || std::abs(eta) > 1e3)
              break;
            if (std::abs(dxi) + std::abs(deta) < 1e-15)
              {
                converged = true;
                break;
              }
            // Newton's last steps change nothing representable: accept.
            if (it > 3 && std::abs(dxi) + std::abs(deta) < 1e-12)
              {
                converged = true;
                break;
              }
          }

        Projection<3> edge = nearest_on_edges(p, face, quad_edges, 4);
        if (converged && xi >= 0. && xi <= 1. && eta >= 0. && eta <= 1.)
          {
            Projection<3> r;
            r.reference_point = Point<2>(xi, eta);
            r.point           = face.point(r.reference_point);
            r.normal          = face.normal(r.reference_point);
            r.inside          = true;
            finish(p, r);
            if (r.distance <= edge.distance)
              return r;
          }
        return edge;
      }

      /// Spread the lowest 21 (3-D) or 32 (2-D) bits of x to every
      /// dim-th bit.
      template <int dim>
      std::uint64_t
      spread_bits(std::uint64_t x)
      {
        if (dim == 2)
          {
            x &= 0xFFFFFFFFull;
            x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
            x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
            x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
            x = (x | (x << 2)) & 0x3333333333333333ull;
            x = (x | (x << 1)) & 0x5555555555555555ull;
          }
        else
          {
            x &= 0x1FFFFFull;
            x = (x | (x << 32)) & 0x1F00000000FFFFull;
            x = (x | (x << 16)) & 0x1F0000FF0000FFull;
            x = (x | (x << 8)) & 0x100F00F00F00F00Full;
            x = (x | (x << 4)) & 0x10C30C30C30C30C3ull;
            x = (x | (x << 2)) & 0x1249249249249249ull;
          }
        return x;
      }

      /// The indices of the boxes sorted along a Morton (Z-order) curve of
      /// their centres.
      template <int dim>
      std::vector<unsigned int>
      morton_order(const std::vector<BoundingBox<dim>> &boxes)
      {
        std::vector<unsigned int> order(boxes.size());
        if (boxes.empty())
          return order;
        Point<dim> lo = boxes[0].center(), hi = lo;
        for (const auto &box : boxes)
          {
            const Point<dim> c = box.center();
            for (unsigned int d = 0; d < dim; ++d)
              {
                lo[d] = std::min(lo[d], c[d]);
                hi[d] = std::max(hi[d], c[d]);
              }
          }
        const double cells = (dim == 2 ? 4294967295. : 2097151.);
        std::vector<std::pair<std::uint64_t, unsigned int>> keys(boxes.size());
        for (unsigned int i = 0; i < boxes.size(); ++i)
          {
            const Point<dim> c   = boxes[i].center();
            std::uint64_t    key = 0;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const double t =
                  hi[d] > lo[d] ? (c[d] - lo[d]) / (hi[d] - lo[d]) : 0.;
                key |= spread_bits<dim>(static_cast<std::uint64_t>(t * cells))
                       << d;
              }
            keys[i] = {key, i};
          }
        std::sort(keys.begin(), keys.end());
        for (unsigned int i = 0; i < boxes.size(); ++i)
          order[i] = keys[i].second;
        return order;
      }

      /// Flatten boxes to doubles (lower corner, upper corner) for
      /// all_gather.
      template <int dim>
      std::vector<double>
      flatten(const std::vector<BoundingBox<dim>> &boxes)
      {
        std::vector<double> v;
        v.reserve(2 * dim * boxes.size());
        for (const auto &box : boxes)
          {
            for (unsigned int d = 0; d < dim; ++d)
              v.push_back(box.get_boundary_points().first[d]);
            for (unsigned int d = 0; d < dim; ++d)
              v.push_back(box.get_boundary_points().second[d]);
          }
        return v;
      }
    } // namespace



    // ------------------------------------------------------------ ContactFace

    template <int dim>
    ContactFace<dim>::ContactFace(const FaceId                   id,
                                  const std::uint64_t            body,
                                  const std::vector<Point<dim>> &vertices)
        : id(id)
        , body(body)
        , n_vertices(vertices.size())
    {
      AssertThrow((dim == 2 && vertices.size() == 2) ||
                    (dim == 3 &&
                     (vertices.size() == 3 || vertices.size() == 4)),
                  ExcMessage("A contact face has 2 vertices in 2-D and 3 or "
                             "4 in 3-D."));
      for (unsigned int v = 0; v < vertices.size(); ++v)
        this->vertices[v] = vertices[v];
    }



    template <int dim>
    Point<dim>
    ContactFace<dim>::point(const Point<dim - 1> &xi) const
    {
      if constexpr (dim == 2)
        return vertices[0] + xi[0] * (vertices[1] - vertices[0]);
      else
        {
          if (n_vertices == 3)
            return vertices[0] + xi[0] * (vertices[1] - vertices[0]) +
                   xi[1] * (vertices[2] - vertices[0]);
          const double s = xi[0], t = xi[1];
          Point<dim>   x;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] = (1. - s) * (1. - t) * vertices[0][d] +
                   s * (1. - t) * vertices[1][d] +
                   (1. - s) * t * vertices[2][d] + s * t * vertices[3][d];
          return x;
        }
    }



    template <int dim>
    Tensor<1, dim>
    ContactFace<dim>::normal(const Point<dim - 1> &xi) const
    {
      Tensor<1, dim> n;
      if constexpr (dim == 2)
        {
          (void)xi;
          const Tensor<1, 2> t = vertices[1] - vertices[0];
          n[0]                 = t[1];
          n[1]                 = -t[0];
        }
      else
        {
          Tensor<1, 3> tx, te;
          if (n_vertices == 3)
            {
              tx = vertices[1] - vertices[0];
              te = vertices[2] - vertices[0];
            }
          else
            {
              const Tensor<1, 3> c =
                vertices[0] - vertices[1] - vertices[2] + vertices[3];
              tx = vertices[1] - vertices[0] + xi[1] * c;
              te = vertices[2] - vertices[0] + xi[0] * c;
            }
          n = cross_product_3d(tx, te);
        }
      const double norm = n.norm();
      return norm > 0. ? n / norm : n;
    }



    template <int dim>
    Point<dim - 1>
    ContactFace<dim>::reference_center() const
    {
      if constexpr (dim == 2)
        return Point<1>(0.5);
      else
        return n_vertices == 3 ? Point<2>(1. / 3., 1. / 3.)
                               : Point<2>(0.5, 0.5);
    }



    template <int dim>
    BoundingBox<dim>
    ContactFace<dim>::bounding_box(const double buffer) const
    {
      Point<dim> lo = vertices[0], hi = vertices[0];
      for (unsigned int v = 1; v < n_vertices; ++v)
        for (unsigned int d = 0; d < dim; ++d)
          {
            lo[d] = std::min(lo[d], vertices[v][d]);
            hi[d] = std::max(hi[d], vertices[v][d]);
          }
      BoundingBox<dim> box(std::make_pair(lo, hi));
      if (buffer > 0.)
        box.extend(0.5 * buffer);
      return box;
    }



    template <int dim>
    void
    ContactFace<dim>::reverse_orientation()
    {
      if (dim == 2)
        std::swap(vertices[0], vertices[1]);
      else
        std::swap(vertices[1], vertices[2]);
    }



    template <int dim>
    void
    ContactFace<dim>::orient(const Tensor<1, dim> &outward)
    {
      if (normal(reference_center()) * outward < 0.)
        reverse_orientation();
    }



    // --------------------------------------------------------- fine phase

    template <int dim>
    Projection<dim>
    project_point(const Point<dim> &p, const ContactFace<dim> &face)
    {
      if constexpr (dim == 2)
        return project_on_segment(p, face);
      else
        return face.n_vertices == 3 ? project_on_triangle(p, face)
                                    : project_on_quad(p, face);
    }



    template <int dim>
    bool
    in_contact(const Projection<dim> &projection, const double tolerance)
    {
      return projection.inside && projection.gap < tolerance;
    }



    // ---------------------------------------------------------- SearchTrigger

    template <int dim>
    SearchTrigger<dim>::SearchTrigger(const MPI_Comm comm,
                                      const double   buffer,
                                      const double   safety_fraction)
        : comm(comm)
        , buffer(buffer)
        , safety_fraction(safety_fraction)
    {
      AssertThrow(buffer >= 0. && safety_fraction > 0.,
                  ExcMessage("The search buffer must not be negative and the "
                             "safety fraction must be positive."));
    }



    template <int dim>
    void
    SearchTrigger<dim>::reset(const std::vector<ContactFace<dim>> &faces)
    {
      n_vertices.resize(faces.size());
      reference.clear();
      for (unsigned int f = 0; f < faces.size(); ++f)
        {
          n_vertices[f] = faces[f].n_vertices;
          for (unsigned int v = 0; v < faces[f].n_vertices; ++v)
            reference.push_back(faces[f].vertices[v]);
        }
      initialized = true;
    }



    template <int dim>
    double
    SearchTrigger<dim>::max_displacement(
      const std::vector<ContactFace<dim>> &faces) const
    {
      double local = 0.;
      if (!initialized || faces.size() != n_vertices.size())
        local = std::numeric_limits<double>::infinity();
      else
        {
          unsigned int k = 0;
          for (unsigned int f = 0; f < faces.size(); ++f)
            {
              if (faces[f].n_vertices != n_vertices[f])
                {
                  local = std::numeric_limits<double>::infinity();
                  break;
                }
              for (unsigned int v = 0; v < n_vertices[f]; ++v, ++k)
                local =
                  std::max(local,
                           faces[f].vertices[v].distance_square(reference[k]));
            }
          local = std::sqrt(local);
        }
      return Utilities::MPI::max(local, comm);
    }



    template <int dim>
    bool
    SearchTrigger<dim>::search_needed(
      const std::vector<ContactFace<dim>> &faces) const
    {
      return max_displacement(faces) > threshold();
    }



    template <int dim>
    double
    SearchTrigger<dim>::threshold() const
    {
      return safety_fraction * buffer;
    }



    // ---------------------------------------------------------- ContactSearch

    template <int dim>
    ContactSearch<dim>::ContactSearch(const MPI_Comm        comm,
                                      const double          buffer,
                                      const AdditionalData &data)
        : comm(comm)
        , search_buffer(buffer)
        , data(data)
        , exclude(&ContactSearch<dim>::same_body)
        , default_exclusion(true)
        , search_trigger(comm, buffer, data.safety_fraction)
    {}



    template <int dim>
    bool
    ContactSearch<dim>::same_body(const ContactFace<dim> &a,
                                  const ContactFace<dim> &b)
    {
      return a.body == b.body;
    }



    template <int dim>
    void
    ContactSearch<dim>::set_exclusion(const ExclusionPredicate &predicate)
    {
      exclude           = predicate;
      default_exclusion = false;
    }



    template <int dim>
    void
    ContactSearch<dim>::search(const std::vector<ContactFace<dim>> &faces)
    {
      const unsigned int my_rank = Utilities::MPI::this_mpi_process(comm);
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      AssertThrow(faces.size() < std::numeric_limits<std::uint32_t>::max(),
                  ExcMessage("Too many faces on one rank."));

      // Coarse phase 1: inflated boxes, local R-tree, rank-level boxes.
      // The faces are renumbered along a Morton curve (position p, face
      // order[p]), so that the queries, made in this order, and the data
      // they touch (the ids and bodies in the same order) stay in the cache.
      const unsigned int            n_faces = faces.size();
      std::vector<BoundingBox<dim>> boxes(n_faces);
      for (unsigned int f = 0; f < n_faces; ++f)
        {
          Assert(faces[f].n_vertices >= 2 &&
                   faces[f].n_vertices <= ContactFace<dim>::max_vertices,
                 ExcMessage("A contact face has a wrong number of vertices."));
          boxes[f] = faces[f].bounding_box(search_buffer);
        }
      const std::vector<unsigned int> order = morton_order(boxes);
      std::vector<std::pair<BoundingBox<dim>, unsigned int>> leaves(n_faces);
      std::vector<FaceId>                                    ids(n_faces);
      std::vector<std::uint64_t>                             bodies(n_faces);
      for (unsigned int p = 0; p < n_faces; ++p)
        {
          leaves[p] = {boxes[order[p]], p};
          ids[p]    = faces[order[p]].id;
          bodies[p] = faces[order[p]].body;
        }
      boxes           = std::vector<BoundingBox<dim>>();
      const auto tree = pack_rtree(leaves);
      // Whether the local face at position p and a face of body
      // other_body are not paired.
      auto excluded = [&](const unsigned int      p,
                          const std::uint64_t     other_body,
                          const ContactFace<dim> &other) {
        return default_exclusion ? bodies[p] == other_body
                                 : (exclude && exclude(faces[order[p]], other));
      };

      std::vector<BoundingBox<dim>> rank_boxes;
      if (!faces.empty())
        rank_boxes = extract_rtree_level(tree, data.rank_box_level);
      const std::vector<std::vector<double>> all_rank_boxes =
        Utilities::MPI::all_gather(comm, flatten(rank_boxes));

      // Coarse phase 2: send each face to the other ranks whose boxes it
      // meets (an R-tree over those boxes).
      std::vector<std::pair<BoundingBox<dim>, unsigned int>> remote_boxes;
      std::uint64_t                                          n_rank_boxes = 0;
      for (unsigned int r = 0; r < n_ranks; ++r)
        {
          const auto &v = all_rank_boxes[r];
          n_rank_boxes += v.size() / (2 * dim);
          if (r == my_rank)
            continue;
          for (unsigned int k = 0; k + 2 * dim <= v.size(); k += 2 * dim)
            {
              Point<dim> lo, hi;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lo[d] = v[k + d];
                  hi[d] = v[k + dim + d];
                }
              remote_boxes.emplace_back(
                BoundingBox<dim>(std::make_pair(lo, hi)), r);
            }
        }
      const auto rank_tree = pack_rtree(remote_boxes);

      std::map<unsigned int, std::vector<FaceMessage<dim>>> outgoing;
      std::uint64_t                                         n_sent = 0;
      {
        std::vector<std::pair<BoundingBox<dim>, unsigned int>> hits;
        std::vector<unsigned int>                              targets;
        for (const auto &[box, p] : leaves)
          {
            const unsigned int f = order[p];
            hits.clear();
            rank_tree.query(bgi::intersects(box), std::back_inserter(hits));
            targets.clear();
            for (const auto &h : hits)
              targets.push_back(h.second);
            std::sort(targets.begin(), targets.end());
            targets.erase(std::unique(targets.begin(), targets.end()),
                          targets.end());
            for (const unsigned int r : targets)
              outgoing[r].push_back(to_message(faces[f], f));
            n_sent += targets.size();
          }
      }
      const std::map<unsigned int, std::vector<FaceMessage<dim>>> incoming =
        Utilities::MPI::some_to_some(comm, outgoing);
      outgoing.clear();

      // Coarse phase 3: pairs with a local face of lower id. A candidate
      // is its local face's position p and the partner: (rank, index on
      // that rank) and its position in the local or the received list.
      struct Candidate
      {
        unsigned int p;
        FaceId       partner_id;
        unsigned int rank, index;
        unsigned int position;
      };
      std::vector<Candidate>    candidates;
      std::vector<unsigned int> hits;
      const auto                collect = boost::make_function_output_iterator(
        [&hits](const std::pair<BoundingBox<dim>, unsigned int> &leaf) {
          hits.push_back(leaf.second);
        });
      for (const auto &[box, p] : leaves)
        {
          hits.clear();
          tree.query(bgi::intersects(box), collect);
          for (const unsigned int q : hits)
            if ((data.both_sides ? ids[p] != ids[q] : ids[p] < ids[q]) &&
                !excluded(p, bodies[q], faces[order[q]]))
              candidates.push_back({p, ids[q], my_rank, order[q], order[q]});
            else
              Assert(q == p || ids[p] != ids[q],
                     ExcMessage("Two faces have the same id."));
        }
      // Received faces, converted once, by rank.
      std::map<unsigned int, std::vector<ContactFace<dim>>> received;
      for (const auto &[rank, messages] : incoming)
        {
          auto &list = received[rank];
          list.reserve(messages.size());
          for (unsigned int k = 0; k < messages.size(); ++k)
            {
              const FaceMessage<dim> &m = messages[k];
              list.push_back(from_message(m));
              const ContactFace<dim> &other = list.back();
              hits.clear();
              tree.query(bgi::intersects(other.bounding_box(search_buffer)),
                         collect);
              for (const unsigned int q : hits)
                {
                  AssertThrow(ids[q] != other.id,
                              ExcMessage("Two faces on different ranks have "
                                         "the same id."));
                  if ((data.both_sides || ids[q] < other.id) &&
                      !excluded(q, other.body, other))
                    candidates.push_back({q, other.id, rank, m.index, k});
                }
            }
        }
      // Group the pairs by local face, in the order of the positions, each
      // group ordered by partner id: a counting sort by position and small
      // sorts within each group.
      std::vector<unsigned int> offsets(n_faces + 1, 0);
      for (const Candidate &c : candidates)
        ++offsets[c.p + 1];
      for (unsigned int p = 0; p < n_faces; ++p)
        offsets[p + 1] += offsets[p];
      std::vector<Candidate> sorted(candidates.size());
      {
        std::vector<unsigned int> next(offsets.begin(), offsets.end() - 1);
        for (const Candidate &c : candidates)
          sorted[next[c.p]++] = c;
      }
      candidates = std::vector<Candidate>();
      for (unsigned int p = 0; p < n_faces; ++p)
        std::sort(sorted.begin() + offsets[p],
                  sorted.begin() + offsets[p + 1],
                  [](const Candidate &a, const Candidate &b) {
                    return a.partner_id < b.partner_id;
                  });

      // The pairs and one copy per partner face.
      found_pairs.clear();
      partners.clear();
      local_partners.clear();
      imports.clear();
      constexpr unsigned int    none = std::numeric_limits<unsigned int>::max();
      std::vector<unsigned int> local_copy(faces.size(), none);
      std::map<unsigned int, std::vector<unsigned int>> remote_copy;
      for (const auto &[rank, list] : received)
        remote_copy[rank].assign(list.size(), none);
      std::map<unsigned int, std::vector<unsigned int>> requests;
      found_pairs.reserve(sorted.size());
      for (const Candidate &c : sorted)
        {
          unsigned int &copy =
            (c.rank == my_rank ? local_copy[c.position]
                               : remote_copy[c.rank][c.position]);
          if (copy == none)
            {
              copy = partners.size();
              if (c.rank == my_rank)
                {
                  partners.push_back(faces[c.position]);
                  local_partners.emplace_back(copy, c.position);
                }
              else
                {
                  partners.push_back(received[c.rank][c.position]);
                  imports[c.rank].push_back(copy);
                  requests[c.rank].push_back(c.index);
                }
            }
          found_pairs.push_back(
            {order[c.p], ids[c.p], c.partner_id, c.rank, c.index, copy});
        }
      sorted  = std::vector<Candidate>();
      exports = Utilities::MPI::some_to_some(comm, requests);

      // Statistics: new pairs and the late ones among them. The previous
      // search's pairs are kept by local face index (with the face's id,
      // to notice a changed list): a walk through both sorted partner lists
      // of each face.
      std::vector<FaceId>       group_id(n_faces, invalid_face_id);
      std::vector<unsigned int> group_start(n_faces + 1, 0);
      for (unsigned int p = 0; p < n_faces; ++p)
        group_start[order[p] + 1] = offsets[p + 1] - offsets[p];
      for (unsigned int f = 0; f < n_faces; ++f)
        group_start[f + 1] += group_start[f];
      std::vector<FaceId> partner_ids(found_pairs.size());
      std::uint64_t       n_new = 0, n_late = 0;
      for (unsigned int p = 0; p < n_faces; ++p)
        {
          if (offsets[p + 1] == offsets[p])
            continue;
          const unsigned int f = order[p];
          group_id[f]          = ids[p];
          std::size_t old_k = 0, old_end = 0;
          if (f < previous_ids.size() && previous_ids[f] == ids[p])
            {
              old_k   = previous_start[f];
              old_end = previous_start[f + 1];
            }
          unsigned int slot = group_start[f];
          for (unsigned int k = offsets[p]; k < offsets[p + 1]; ++k, ++slot)
            {
              const ContactPair &pair = found_pairs[k];
              partner_ids[slot]       = pair.partner_id;
              // With both sides, each pair is counted by its lower id.
              const bool counted = pair.local_id < pair.partner_id;
              while (old_k < old_end &&
                     previous_partner_ids[old_k] < pair.partner_id)
                ++old_k;
              if (old_k < old_end &&
                  previous_partner_ids[old_k] == pair.partner_id)
                continue;
              if (!counted)
                continue;
              ++n_new;
              if (!searched_before)
                continue; // initial contacts are not late
              const ContactFace<dim> &a    = faces[pair.local_face];
              const ContactFace<dim> &b    = partners[pair.partner_copy];
              bool                    late = false;
              for (unsigned int v = 0; v < a.n_vertices && !late; ++v)
                late = in_contact(project_point(a.vertices[v], b),
                                  data.contact_tolerance);
              for (unsigned int v = 0; v < b.n_vertices && !late; ++v)
                late = in_contact(project_point(b.vertices[v], a),
                                  data.contact_tolerance);
              if (late)
                ++n_late;
            }
        }
      previous_ids.swap(group_id);
      previous_start.swap(group_start);
      previous_partner_ids.swap(partner_ids);
      searched_before = true;

      const std::uint64_t n_counted =
        std::count_if(found_pairs.begin(),
                      found_pairs.end(),
                      [](const ContactPair &pair) {
                        return pair.local_id < pair.partner_id;
                      });
      const std::vector<std::uint64_t> local_counts = {
        faces.size(), n_counted, n_new, n_late, n_sent};
      std::vector<std::uint64_t> global_counts(local_counts.size());
      Utilities::MPI::sum(local_counts, comm, global_counts);
      stats.n_faces      = global_counts[0];
      stats.n_pairs      = global_counts[1];
      stats.n_new_pairs  = global_counts[2];
      stats.n_late_pairs = global_counts[3];
      stats.n_faces_sent = global_counts[4];
      stats.n_rank_boxes = n_rank_boxes;

      search_trigger.reset(faces);
    }



    template <int dim>
    const std::vector<ContactPair> &
    ContactSearch<dim>::pairs() const
    {
      return found_pairs;
    }



    template <int dim>
    const std::vector<ContactFace<dim>> &
    ContactSearch<dim>::partner_faces() const
    {
      return partners;
    }



    template <int dim>
    const ContactFace<dim> &
    ContactSearch<dim>::partner(const ContactPair &pair) const
    {
      AssertIndexRange(pair.partner_copy, partners.size());
      return partners[pair.partner_copy];
    }



    template <int dim>
    void
    ContactSearch<dim>::update_partner_vertices(
      const std::vector<ContactFace<dim>> &faces)
    {
      for (const auto &[copy, index] : local_partners)
        {
          AssertIndexRange(index, faces.size());
          partners[copy].vertices = faces[index].vertices;
        }
      constexpr unsigned int n_doubles = ContactFace<dim>::max_vertices * dim;
      std::map<unsigned int, std::vector<double>> outgoing;
      for (const auto &[rank, indices] : exports)
        {
          auto &buffer = outgoing[rank];
          buffer.reserve(indices.size() * n_doubles);
          for (const unsigned int f : indices)
            {
              AssertIndexRange(f, faces.size());
              for (unsigned int v = 0; v < ContactFace<dim>::max_vertices; ++v)
                for (unsigned int d = 0; d < dim; ++d)
                  buffer.push_back(faces[f].vertices[v][d]);
            }
        }
      const auto incoming = Utilities::MPI::some_to_some(comm, outgoing);
      for (const auto &[rank, buffer] : incoming)
        {
          const auto &copies = imports.at(rank);
          AssertDimension(buffer.size(), copies.size() * n_doubles);
          for (unsigned int k = 0; k < copies.size(); ++k)
            for (unsigned int v = 0; v < ContactFace<dim>::max_vertices; ++v)
              for (unsigned int d = 0; d < dim; ++d)
                partners[copies[k]].vertices[v][d] =
                  buffer[k * n_doubles + v * dim + d];
        }
    }



    template <int dim>
    double
    ContactSearch<dim>::max_displacement_since_search(
      const std::vector<ContactFace<dim>> &faces) const
    {
      return search_trigger.max_displacement(faces);
    }



    template <int dim>
    bool
    ContactSearch<dim>::search_needed(
      const std::vector<ContactFace<dim>> &faces) const
    {
      return search_trigger.search_needed(faces);
    }



    template <int dim>
    const SearchStatistics &
    ContactSearch<dim>::statistics() const
    {
      return stats;
    }



    template <int dim>
    double
    ContactSearch<dim>::buffer() const
    {
      return search_buffer;
    }



    template <int dim>
    const SearchTrigger<dim> &
    ContactSearch<dim>::trigger() const
    {
      return search_trigger;
    }



    template struct ContactFace<2>;
    template struct ContactFace<3>;
    template Projection<2>
    project_point(const Point<2> &, const ContactFace<2> &);
    template Projection<3>
    project_point(const Point<3> &, const ContactFace<3> &);
    template bool
    in_contact(const Projection<2> &, const double);
    template bool
    in_contact(const Projection<3> &, const double);
    template class SearchTrigger<2>;
    template class SearchTrigger<3>;
    template class ContactSearch<2>;
    template class ContactSearch<3>;
  } // namespace contact
} // namespace plyfrac
