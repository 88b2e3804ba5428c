#ifndef plyfrac_interface_crack_inserter_h
#define plyfrac_interface_crack_inserter_h

#include <plyfrac/discretization/cell_coupling_data.h>
#include <plyfrac/discretization/crack_faces.h>
#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/discretization/material_history.h>
#include <plyfrac/geometry/laminate.h>
#include <plyfrac/interface/interface_registry.h>
#include <plyfrac/material/point_material.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>

#include <set>
#include <vector>

namespace plyfrac
{
  namespace interface
  {
    /**
     * Crack insertion in the DE region (doc/theory/crack_insertion.md): after
     * a converged step, the DE faces of the cells whose ply points passed
     * their crack limit open for good (a record with the crack law in the
     * InterfaceRegistry); with crack tracking the cracks grow as planes from
     * cell to cell. A step of its own in the time loop, after the commit.
     */
    template <int dim>
    class CrackInserter
    {
    public:
      /**
       * The referenced objects belong to the model and outlive this one:
       * the committed ply states in @p history, the ply frames of their
       * points (@p point_rotation), the plies (fibre angles) and the
       * @p registry that receives the opened faces. @p thickness_scale: the
       * width (mm) in 2-D, else 1 (the points' areas).
       */
      CrackInserter(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation,
        const discretization::FESpace<dim>                      &space,
        const discretization::MaterialHistory<dim>              &history,
        const std::vector<material::PointFrame>                 &point_rotation,
        const discretization::CellCouplingData<dim>             &coupling,
        const std::vector<geometry::Ply>                        &plies,
        const bool              tracking_enabled,
        const double            thickness_scale,
        InterfaceRegistry<dim> &registry);

      /**
       * After a converged step: the DE cells of inelastic plies with a
       * point past its crack limit open faces, either those that their
       * crack normal (at their point of largest fracture indicator)
       * selects, or, with crack tracking, those of the crack plane they
       * start or continue (crack tracking); the masks go to the ghosts, and
       * the canonical side of each selected face creates its whole record
       * (every point failed, crack_law; locations, normals, areas). Returns the
       * number of faces opened now, all ranks.
       */
      unsigned int
      insert();

      /// Forget the masks and planes (the mesh changed; the opened faces
      /// keep their records).
      void
      clear();

      /// The number of doubles of cell_state().
      static constexpr unsigned int n_cell_doubles = 2 * dim + 2;

      /// The opened-face mask and the tracked crack plane of the owned cell
      /// with active index @p c, for a checkpoint.
      std::vector<double>
      cell_state(const unsigned int c) const;

      /// Restore what cell_state() gave, for every owned cell (@p states
      /// indexed by active cell index; empty: nothing), then send the masks
      /// and planes to the ghosts. Collective.
      void
      restore_cell_states(const std::vector<std::vector<double>> &states);

    private:
      MPI_Comm                                                 comm;
      const dealii::parallel::distributed::Triangulation<dim> &triangulation;
      const discretization::FESpace<dim>                      &space;
      const discretization::MaterialHistory<dim>              &history;
      const std::vector<material::PointFrame>                 &point_rotation;
      const discretization::CellCouplingData<dim>             &coupling;
      const std::vector<geometry::Ply>                        &plies;
      const bool                                               tracking_enabled;
      const double                                             thickness_scale;
      InterfaceRegistry<dim>                                  &registry;

      /**
       * Per active cell (owned and ghost): the faces its cracked points
       * opened (bit f for face f, discretization::crack_face_mask()); the
       * faces stay open.
       */
      std::vector<unsigned int> crack_face_masks;
      /// Per active cell (owned and ghost): its tracked crack plane, if any
      /// (Crack tracking).
      std::vector<discretization::CrackPlane<dim>> crack_planes;
      /// The active cells at each vertex, built when first needed and
      /// dropped with the masks when the mesh changes.
      std::vector<
        std::set<typename dealii::Triangulation<dim>::active_cell_iterator>>
        crack_vertex_cells;
      /**
       * Crack tracking for the owned cells with a crack normal in
       * @p candidate_normal (zero where none) and fracture indicator in
       * @p candidate_indicator (negative where none) that have no plane
       * yet. Rounds, all ranks together, until nothing changes: first every
       * candidate that the plane of a cracked vertex neighbour (same fibre
       * angle) crosses continues it (the nearest such plane; its own crack
       * normal, through the projection of its centre on that plane);
       * then, once no more continue, a candidate that touches no cracked
       * cell and has the largest indicator among its candidate neighbours
       * (ties to the lower CellId) starts a plane through its centre.
       * Planes and indicators go to the ghosts after each round. Returns
       * the number of owned cells given a plane.
       */
      unsigned int
      track_cracks(const std::vector<dealii::Tensor<1, dim>> &candidate_normal,
                   std::vector<double> &candidate_indicator);
    };
  } // namespace interface
} // namespace plyfrac

#endif
