#ifndef plyfrac_contact_contact_search_h
#define plyfrac_contact_contact_search_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace plyfrac
{
  namespace contact
  {
    /**
     * @defgroup contact_search Global contact search
     *
     * A mesh-independent search for pairs of nearby surface faces between
     * fragments (doc/theory/contact.md, eqs. (C.2)-(C.3)). It knows
     * nothing of finite element spaces or triangulations: the caller hands
     * over, on every MPI rank, the list of its locally owned open faces as
     * point sets at their current (deformed) positions, and gets back the
     * pairs of faces whose boxes, inflated by a search buffer, meet. Each
     * pair is reported on exactly one rank, together with a copy of the
     * partner face, so that the closest-point projection (project_point())
     * runs locally.
     *
     * All lengths are in mm.
     */

    /// Globally unique identifier of a contact face.
    using FaceId = std::uint64_t;

    /// An identifier no face has.
    constexpr FaceId invalid_face_id = std::numeric_limits<FaceId>::max();

    /**
     * One surface face as the search sees it: a segment in 2-D; a bilinear
     * quadrilateral (4 vertices in deal.II's lexicographic order,
     * x(xi, eta) = sum of the vertices times (1-xi)(1-eta), xi(1-eta),
     * (1-xi)eta, xi eta) or a linear triangle (3 vertices,
     * x = x0 + xi (x1 - x0) + eta (x2 - x0)) in 3-D.
     *
     * The vertex order defines the normal: in 2-D the unit normal of the
     * segment from vertex 0 to vertex 1 with tangent t is (t_y, -t_x), i.e.
     * the body lies on the left when the boundary is walked from vertex 0 to
     * vertex 1 (counter-clockwise); in 3-D it is dx/dxi x dx/deta. Faces of
     * deal.II cells whose GeometryInfo<dim>::unit_normal_orientation is -1
     * have the inward normal in this order; orient() turns any face so that
     * its normal points along a given outward direction.
     */
    template <int dim>
    struct ContactFace
    {
      static_assert(dim == 2 || dim == 3, "ContactFace: dim must be 2 or 3");

      /// Largest number of vertices: 2 in 2-D, 4 in 3-D.
      static constexpr unsigned int max_vertices = (dim == 2 ? 2 : 4);

      /// Globally unique id (e.g. cell id and face number, or a DoF index).
      FaceId id = invalid_face_id;

      /// The body or fragment the face belongs to: by default, faces of the
      /// same body are never paired.
      std::uint64_t body = 0;

      /// Number of vertices: 2 in 2-D; 3 (triangle) or 4 (quad) in 3-D.
      unsigned int n_vertices = 0;

      /// Current (deformed) vertex positions (mm); only the first
      /// n_vertices entries are used.
      std::array<dealii::Point<dim>, max_vertices> vertices;

      ContactFace() = default;

      /// A face with the given id, body and vertices (2, 3 or 4 points).
      ContactFace(const FaceId                           id,
                  const std::uint64_t                    body,
                  const std::vector<dealii::Point<dim>> &vertices);

      /// Position of the face at the reference point @p xi (mm).
      dealii::Point<dim>
      point(const dealii::Point<dim - 1> &xi) const;

      /// Unit normal at the reference point @p xi (see the class comment).
      dealii::Tensor<1, dim>
      normal(const dealii::Point<dim - 1> &xi) const;

      /// Reference coordinates of the face's centre.
      dealii::Point<dim - 1>
      reference_center() const;

      /// Axis-aligned box of the vertices, extended by @p buffer / 2 on every
      /// side (mm): two such boxes meet when the faces' own boxes are at most
      /// @p buffer apart along every axis.
      dealii::BoundingBox<dim>
      bounding_box(const double buffer = 0.) const;

      /// Reverse the orientation (the normal changes sign; the reference
      /// coordinates change accordingly).
      void
      reverse_orientation();

      /// Reverse the orientation if the normal at the centre points against
      /// @p outward (e.g. from the cell centre to the face centre).
      void
      orient(const dealii::Tensor<1, dim> &outward);
    };

    /**
     * Closest point of a face to a point (the fine phase of the search).
     */
    template <int dim>
    struct Projection
    {
      /// The closest point of the face (mm).
      dealii::Point<dim> point;

      /// Its reference coordinates on the face (ContactFace::point()).
      dealii::Point<dim - 1> reference_point;

      /// The face's unit normal at the closest point.
      dealii::Tensor<1, dim> normal;

      /// Signed gap (p - point) . normal (mm): positive on the side the
      /// normal points to, negative for penetration.
      double gap = std::numeric_limits<double>::max();

      /// Distance from the point to the face (mm).
      double distance = std::numeric_limits<double>::max();

      /// True when the closest point is the orthogonal projection onto the
      /// face, i.e. the point lies above (or below) the face and not beyond
      /// its boundary; false when it was clamped to an edge or vertex.
      bool inside = false;
    };

    /**
     * Closest-point projection of @p p onto @p face: the exact projection
     * onto a segment or triangle; on a bilinear quad Newton's method from
     * the centre (Gauss-Newton where the Hessian is not positive definite),
     * compared with the closest points of the four straight edges, the
     * nearest being taken.
     */
    template <int dim>
    Projection<dim>
    project_point(const dealii::Point<dim> &p, const ContactFace<dim> &face);

    /// A projected point is in contact when it projects inside the face
    /// with a gap below @p tolerance (mm).
    template <int dim>
    bool
    in_contact(const Projection<dim> &projection, const double tolerance);

    /**
     * A pair found by the search, reported on the rank that owns the face
     * with the lower id; the local face always has the lower id.
     */
    struct ContactPair
    {
      /// Index of the local face in the list passed to ContactSearch::search().
      unsigned int local_face;

      /// Ids of the local and of the partner face (local_id < partner_id
      /// unless AdditionalData::both_sides).
      FaceId local_id;
      FaceId partner_id;

      /// Rank that owns the partner (this rank for local partners) and the
      /// partner's index in that rank's face list: the address to send
      /// the partner's share of the contact force to.
      unsigned int partner_rank;
      unsigned int partner_index;

      /// Index of the partner's copy in ContactSearch::partner_faces().
      unsigned int partner_copy;
    };

    /**
     * The re-search trigger: tracks the largest displacement of any face
     * vertex since the last search (maximum over all ranks) and asks for a
     * new search when it exceeds safety_fraction times the buffer. Two
     * faces that were not paired were more than one buffer apart (along
     * some axis), and each of them has moved at most the tracked
     * displacement d, so they are still at least buffer - 2 d apart: with
     * the default fraction 0.5 no unpaired faces can touch before the
     * trigger fires.
     *
     * The face list must keep its order and size between reset() and the
     * queries; if any rank's list changed (faces opened or removed), the
     * displacement is reported as infinite, i.e. a new search is needed.
     */
    template <int dim>
    class SearchTrigger
    {
    public:
      SearchTrigger(const MPI_Comm comm,
                    const double   buffer,
                    const double   safety_fraction = 0.5);

      /// Remember the current positions (called by ContactSearch::search()).
      void
      reset(const std::vector<ContactFace<dim>> &faces);

      /// Largest vertex displacement since reset() over all ranks (mm);
      /// infinite before the first reset() or when a face list changed.
      /// Collective.
      double
      max_displacement(const std::vector<ContactFace<dim>> &faces) const;

      /// max_displacement() > threshold(). Collective.
      bool
      search_needed(const std::vector<ContactFace<dim>> &faces) const;

      /// safety_fraction * buffer (mm).
      double
      threshold() const;

    private:
      MPI_Comm                        comm;
      double                          buffer;
      double                          safety_fraction;
      bool                            initialized = false;
      std::vector<unsigned int>       n_vertices;
      std::vector<dealii::Point<dim>> reference;
    };

    /// Global counts of the last search (the same on every rank).
    struct SearchStatistics
    {
      /// Faces taking part, over all ranks.
      std::uint64_t n_faces = 0;

      /// Pairs found (each counted once).
      std::uint64_t n_pairs = 0;

      /// Pairs that were not pairs at the previous search (all pairs at the
      /// first search). Pairs are compared by the local face's index in the
      /// list and its id: after the list changed, the pairs of every face
      /// whose index changed count as new.
      std::uint64_t n_new_pairs = 0;

      /**
       * New pairs that were already in contact when found (a vertex of one
       * face projects inside the other with a gap below the contact
       * tolerance): contacts that began before the search saw them, i.e.
       * that the buffer missed because the search came too late (or bodies
       * that overlap anyway). Zero at the first search. Reported, never
       * asserted.
       */
      std::uint64_t n_late_pairs = 0;

      /// Face copies sent to other ranks.
      std::uint64_t n_faces_sent = 0;

      /// Rank-level boxes exchanged (sum over ranks).
      std::uint64_t n_rank_boxes = 0;
    };

    /**
     * Global contact search between the open surface faces of all ranks.
     *
     * search() is collective:
     * 1. the box of each local face, inflated by the buffer
     *    (ContactFace::bounding_box()), goes into an R-tree
     *    (dealii::pack_rtree(), the faces first renumbered along a Morton
     *    curve for cache locality); the boxes of one of the tree's upper
     *    levels describe the rank and are shared with all ranks
     *    (Utilities::MPI::all_gather());
     * 2. each face is sent (Utilities::MPI::some_to_some()) to every other
     *    rank one of whose boxes it meets: since a rank's boxes cover all
     *    of its inflated face boxes, each rank receives every remote face
     *    that can pair with one of its own;
     * 3. each rank queries its tree with its own and the received boxes
     *    (boost::geometry::index::intersects, closed boxes) and keeps a pair
     *    when its local face has the lower id and the exclusion predicate
     *    does not reject it. So every pair is found on exactly one rank,
     *    whatever the distribution of the faces over the ranks.
     *
     * The pairs and copies of their partner faces stay valid until the next
     * search; update_partner_vertices() refreshes the partners' positions
     * in between (a small exchange with the ranks that own them).
     */
    template <int dim>
    class ContactSearch
    {
    public:
      /// Settings beyond the buffer.
      struct AdditionalData
      {
        /// Fraction of the buffer a vertex may move before search_needed()
        /// says yes.
        double safety_fraction = 0.5;

        /// Gap below which a new pair counts as "late" (mm).
        double contact_tolerance = 0.;

        /// Report each pair on both faces' ranks (each side as the local
        /// face), e.g. for contact where every face pushes its own points
        /// out of its partners; the statistics still count each pair once.
        bool both_sides = false;

        /// Level of the local R-tree whose boxes describe the rank (0: at
        /// most 16 boxes, 1: at most 256, ...).
        unsigned int rank_box_level = 1;
      };

      /**
       * Decides whether a pair of faces is never reported. Called on the
       * rank that keeps the pair, with its local face (the lower id) first;
       * it must depend only on the two faces' data (and, for the local face,
       * on data the calling rank holds) and be symmetric.
       */
      using ExclusionPredicate =
        std::function<bool(const ContactFace<dim> &local,
                           const ContactFace<dim> &other)>;

      /**
       * A search on @p comm with the buffer @p buffer (mm): faces whose
       * boxes are at most @p buffer apart along every axis are paired
       * (the boxes, each extended by half the buffer on every side, meet;
       * closed boxes, so touching counts).
       */
      ContactSearch(const MPI_Comm        comm,
                    const double          buffer,
                    const AdditionalData &data = AdditionalData());

      /// The default exclusion: faces of the same body.
      static bool
      same_body(const ContactFace<dim> &a, const ContactFace<dim> &b);

      /// Replace the exclusion predicate (default same_body(), evaluated
      /// on the stored bodies without a call; pass nullptr to pair every
      /// two distinct faces). Not collective, but set it alike on all ranks.
      void
      set_exclusion(const ExclusionPredicate &predicate);

      /**
       * Find all pairs among the locally owned @p faces of all ranks
       * (collective). Face ids must be unique over all ranks.
       */
      void
      search(const std::vector<ContactFace<dim>> &faces);

      /// The pairs kept on this rank: all pairs of a local face are
      /// consecutive, ordered by partner id; the faces in a spatially
      /// coherent (Morton) order. The order depends only on the input.
      const std::vector<ContactPair> &
      pairs() const;

      /// Copies of the partner faces of this rank's pairs.
      const std::vector<ContactFace<dim>> &
      partner_faces() const;

      /// The partner face of @p pair.
      const ContactFace<dim> &
      partner(const ContactPair &pair) const;

      /**
       * Copy the current positions of all partner faces from their owners
       * (collective); @p faces is this rank's list in the order given to
       * search().
       */
      void
      update_partner_vertices(const std::vector<ContactFace<dim>> &faces);

      /// Largest vertex displacement since the last search (collective).
      double
      max_displacement_since_search(
        const std::vector<ContactFace<dim>> &faces) const;

      /// Whether the faces moved too far for the pairs to be trusted
      /// (collective); see SearchTrigger.
      bool
      search_needed(const std::vector<ContactFace<dim>> &faces) const;

      /// Counts of the last search.
      const SearchStatistics &
      statistics() const;

      /// The search buffer (mm).
      double
      buffer() const;

      /// The trigger (reset by every search).
      const SearchTrigger<dim> &
      trigger() const;

    private:
      MPI_Comm                      comm;
      double                        search_buffer;
      AdditionalData                data;
      ExclusionPredicate            exclude;
      bool                          default_exclusion;
      SearchTrigger<dim>            search_trigger;
      std::vector<ContactPair>      found_pairs;
      std::vector<ContactFace<dim>> partners;
      SearchStatistics              stats;

      /// Pairs of the previous search on this rank, by local face index f:
      /// the face's id (invalid_face_id without pairs), and its partners'
      /// ids, sorted, at previous_start[f] ... previous_start[f + 1].
      std::vector<FaceId>       previous_ids;
      std::vector<unsigned int> previous_start;
      std::vector<FaceId>       previous_partner_ids;

      /// Whether search() ran before.
      bool searched_before = false;

      /// Partner copies that are local faces: (copy, local index).
      std::vector<std::pair<unsigned int, unsigned int>> local_partners;

      /// Per owner rank, the copies filled by its messages, in order.
      std::map<unsigned int, std::vector<unsigned int>> imports;

      /// Per rank, the local faces it holds copies of, in order.
      std::map<unsigned int, std::vector<unsigned int>> exports;
    };
  } // namespace contact
} // namespace plyfrac

#endif
