#ifndef plyfrac_contact_surface_contact_h
#define plyfrac_contact_surface_contact_h

#include <plyfrac/base/state_record.h>
#include <plyfrac/contact/contact_context.h>
#include <plyfrac/contact/contact_search.h>
#include <plyfrac/discretization/force_term.h>

#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <vector>

namespace plyfrac
{
  namespace contact
  {
    /// Figures of the contact at the last force evaluation (the same on
    /// every rank).
    template <int dim>
    struct ContactStatistics
    {
      /// Contact faces and pairs of the last search, searches so far, and
      /// pairs found already in contact (the buffer missed them).
      std::uint64_t n_faces = 0, n_pairs = 0, n_late_pairs = 0;
      unsigned int  n_searches = 0;
      /// Sample points in contact, and of them slipping.
      std::uint64_t n_points_in_contact = 0, n_slipping_points = 0;
      /// Contact force (N) on the faces of each contact surface id.
      std::map<dealii::types::boundary_id, dealii::Tensor<1, dim>> force;
      /// Energy dissipated by friction so far (mJ).
      double friction_dissipation = 0.;
      /// Penalty energy stored now (mJ).
      double stored_energy = 0.;
      /// Impactor: contact force on it (N), centre (mm), velocity (mm/s).
      dealii::Tensor<1, dim> impactor_force;
      dealii::Point<dim>     impactor_center;
      dealii::Tensor<1, dim> impactor_velocity;
    };

    /**
     * Penalty contact with Coulomb friction between the boundary surfaces of
     * Contact/Surfaces, wherever the bodies move (fragments, separated
     * plies, independent meshes), and between those of Contact/Impactor/
     * Surfaces and a rigid sphere; explicit dynamics.
     *
     * The faces take part at their current positions x = X + u at their
     * vertices (bilinear faces); the global search (contact::ContactSearch,
     * pairs on both sides) pairs them, and is redone when a face has moved
     * by Safety fraction x Search buffer since the last search. Every face
     * pushes its own sample points (Gauss points, degree + 1 per direction)
     * out of the partner faces they penetrate (two-pass, each pass acting on
     * its own face): with gap g < 0 along the partner's normal n, the
     * traction is p n with p = eps_n (-g); the tangential traction comes from
     * a stick anchor on the partner face, t_T = -eps_t g_T, returned to the
     * Coulomb cone |t_T| <= mu p (the anchor moves with the slip). For
     * matching faces the two passes give equal and opposite forces. The
     * friction dissipation and the stored penalty energy count each pass
     * with half its value.
     *
     * The impactor (centre c, radius R, mass m) acts on the points of its
     * surfaces with p = eps_n (R - |x - c|) along (x - c) / |x - c| and
     * moves by central differences under the opposite force.
     */
    template <int dim>
    class SurfaceContact : public discretization::ForceTerm<dim>
    {
    public:
      explicit SurfaceContact(const ContactContext<dim> &context);

      /// The contact forces of an explicit residual
      /// (Evaluation::explicit_residual(), see add_forces()); nothing
      /// otherwise.
      void
      add(const discretization::Evaluation &evaluation) override;

      Profiler::Phase
      phase() const override
      {
        return Profiler::Phase::contact_forces;
      }

      bool
      active() const
      {
        return parameters.active();
      }

      /// Collect the contact faces of the locally owned cells (after setup
      /// and after every mesh change); collective.
      void
      reinit();

      /// Contact/Normal damping ratio (dimensionless).
      double
      damping_ratio() const
      {
        return parameters.damping_ratio;
      }


      /// Bound of the largest eigenvalue of M^-1 K_contact (1/s^2) for the
      /// lumped mass @p mass (Gershgorin); add it to that of M^-1 K.
      double
      max_eigenvalue(const VectorType &mass) const;

      /// Move the impactor by one step (central differences:
      /// v += dt a, c += dt v); call before the contact forces of the new step.
      void
      advance_impactor(const double dt);

      /// Kinetic energy of the impactor (mJ) with its full-step velocity
      /// v + dt / 2 a.
      double
      impactor_kinetic_energy(const double dt) const;

      /// Work of the contact forces on the impactor so far (mJ).
      double
      impactor_work() const
      {
        return impactor_work_done;
      }

      const ContactStatistics<dim> &
      statistics() const
      {
        return stats;
      }

      /**
       * With Contact/Opened DE faces: if the number of opened DE faces
       * changed since the last reinit(), reinit() (the new faces join the
       * search; friction anchors start again) and return true (the caller
       * then renews the stable time step). Collective.
       */
      bool
      update_opened_faces();

      /**
       * A checkpoint (issue 22): the friction anchors, the gaps of the
       * normal damping, the accumulated statistics and the impactor, added
       * to @p state (rank 0 writes it). Faces are named by their cell's
       * CellId and face number, which do not depend on the partition.
       * Collective.
       */
      void
      save_state(StateRecord &state) const;

      /**
       * A restart: what save_state() wrote, after reinit() on the restored
       * model; the search is redone at the displacement of the last one
       * (search_displacement(), restored with the model's vectors), so that
       * the next searches come when they came. Collective.
       */
      void
      restore_state(const StateRecord &state);

      /// The displacement (mm) of the last search since reinit(), kept for
      /// the checkpoints.
      VectorType &
      search_displacement()
      {
        return displacement_at_search;
      }

      /// The opened DE faces of ply k appear under the boundary id
      /// opened_face_id + k (in the statistics' forces).
      static constexpr dealii::types::boundary_id opened_face_id = 200;

      /// Whether @p body is that of an opened DE face.
      static bool
      is_opened(const std::uint64_t body)
      {
        return body >= opened_face_id &&
               body < dealii::numbers::internal_face_boundary_id;
      }

    private:
      /**
       * Contact forces (N) at the displacement @p u (with ghost values)
       * added to @p f (condensed, compressed), and the force on the
       * impactor; updates the friction anchors. The normal damping takes
       * the rate of each point's gap from its gap at the previous call,
       * @p dt (s) earlier (dt = 0: no damping). Collective.
       */
      void
      add_forces(const VectorType &u, const double dt, VectorType &f);

      /// Deformed faces at @p u, and the global search renewed when they
      /// moved by more than its buffer (else only the partner vertices).
      void
      update_search(const VectorType &u);
      /// Shape values of one element at the vertices and the sample points
      /// of one of its faces (in ContactFace order), computed once per
      /// element, face number and orientation: the force loop only
      /// multiplies.
      struct ShapeTable
      {
        /// Vector component of each shape function.
        std::vector<unsigned int> component;
        /// [vertex][shape function] and [sample point][shape function].
        std::vector<std::vector<double>> at_vertices, at_samples;
      };

      /// One contact face of a locally owned cell.
      struct SurfaceFace
      {
        typename dealii::DoFHandler<dim>::active_cell_iterator cell;
        unsigned int                                           face_no;
        dealii::types::boundary_id                             boundary;
        /// Unit-cell points of the face's vertices in ContactFace order.
        std::vector<dealii::Point<dim>> unit_vertices;
        /// Reference vertex positions (mm), same order.
        std::vector<dealii::Point<dim>> vertices;
        /// Its cell's shape values (shared by faces alike).
        std::shared_ptr<const ShapeTable> shapes;
        /// Normal penalty (MPa/mm).
        double penalty;
        /// Normal damping (MPa s/mm): Normal damping ratio x the critical
        /// damping of the penalty against the cell's surface layer.
        double damping = 0.;
        bool   impactor;
        bool   search;
      };

      /// Globally unique id of face @p f of the cell with global active
      /// index @p cell.
      static contact::FaceId
      face_id(const dealii::types::global_cell_index cell, const unsigned int f)
      {
        return cell * 2 * dim + f;
      }

      /// Of an opened face: the cells that share a vertex with its cell
      /// (global active indices), and the faces on its other side.
      struct OpenedNeighbors
      {
        std::set<dealii::types::global_cell_index> cells;
        std::set<contact::FaceId>                  partners;
      };
      /// By face id, for the locally owned opened faces.
      std::map<contact::FaceId, OpenedNeighbors> opened_neighbors;

      /// See search_displacement(); whether a search was done since
      /// reinit().
      VectorType displacement_at_search;
      bool       searched_since_reinit = false;

      /**
       * Every face of the contact surfaces on all ranks: its FaceId and
       * its name independent of the partition (the cell's CellId as
       * binary, the face number). Collective.
       */
      std::vector<std::pair<contact::FaceId, std::vector<double>>>
      named_faces() const;

      /// Opened faces at the last reinit(), all ranks.
      std::uint64_t n_opened = 0;

      /// Add the opened DE faces of the locally owned cells with
      /// @p add_face(cell, face, id, search, impactor). Collective.
      template <typename AddFace>
      void
      add_opened_faces(const AddFace &add_face);

      /// The search's exclusion with opened faces: two opened faces meet
      /// unless their cells share a vertex (the two sides of one face do
      /// meet); an opened face meets every contact surface; contact
      /// surfaces meet other ids.
      bool
      excluded(const contact::ContactFace<dim> &local,
               const contact::ContactFace<dim> &other) const;

      /// Stick state of one sample point against one partner face.
      struct Anchor
      {
        dealii::Point<dim - 1> reference_point;
        bool                   touched = false;
      };

      /// Gap (mm; negative: penetration) of each sample point in contact
      /// at the previous call, per (face, the face again or the impactor's
      /// invalid id, point): the normal damping's rate.
      std::map<std::tuple<contact::FaceId, contact::FaceId, unsigned int>,
               double>
        previous_gaps;

      /// The model's part that contact sees.
      const ContactContext<dim>              context;
      const contact::ContactParameters<dim> &parameters;
      std::vector<SurfaceFace>               faces;
      /// Position in `faces` of each face given to the search.
      std::vector<unsigned int>                    searched;
      std::vector<contact::ContactFace<dim>>       current;
      std::unique_ptr<contact::ContactSearch<dim>> search;
      dealii::QGauss<dim - 1>                      sample_quadrature;
      std::map<std::tuple<contact::FaceId, contact::FaceId, unsigned int>,
               Anchor>
                             anchors;
      ContactStatistics<dim> stats;

      dealii::Point<dim>     impactor_center;
      dealii::Tensor<1, dim> impactor_velocity, impactor_acceleration;
      dealii::Tensor<1, dim> impactor_force_old;
      dealii::Point<dim>     impactor_center_old;
      double                 impactor_work_done = 0.;

      /// The face's current vertices from @p u.
      contact::ContactFace<dim>
      deformed_face(const SurfaceFace &face, const VectorType &u) const;

      /// Add the force @p force (N) at the face's sample point @p q to the
      /// cell's DoFs.
      void
      add_point_force(const SurfaceFace            &face,
                      const unsigned int            q,
                      const dealii::Tensor<1, dim> &force,
                      dealii::Vector<double>       &cell_force) const;

      /// The shape table of @p face (from the cache or computed).
      std::shared_ptr<const ShapeTable>
      shape_table(const SurfaceFace &face, const bool reversed);
      std::map<std::tuple<unsigned int, unsigned int, bool>,
               std::shared_ptr<const ShapeTable>>
        shape_tables;

      /// Sample points (reference coordinates) of a face and their area
      /// weights (mm^2, in 2-D times the width) on its current geometry.
      std::vector<double>
      sample_weights(const contact::ContactFace<dim> &face) const;
    };
  } // namespace contact
} // namespace plyfrac

#endif
