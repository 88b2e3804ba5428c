#ifndef plyfrac_interface_face_history_transfer_h
#define plyfrac_interface_face_history_transfer_h

#include <plyfrac/interface/interface_law.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/cell_data_transfer.h>
#include <deal.II/distributed/tria.h>

#include <memory>
#include <vector>

namespace plyfrac
{
  namespace interface
  {
    /**
     * Moves the histories of interface points (interlaminar faces with a
     * law, opened crack faces) through a refinement of a p4est mesh
     * (issue 4, item 1): each locally owned cell packs the points of the
     * faces it is the canonical side of; parallel::distributed::
     * CellDataTransfer gives every child its parent's points (and a parent
     * its children's, should cells ever be coarsened), also to another
     * rank after repartitioning; the received points are copied to the
     * ghost cells. The new faces then take, point by point, the state of
     * the nearest old point on the same face plane (nearest(): the same
     * rule as the material points' transfer), from either side, since a
     * face's canonical side may change with the refinement.
     */
    template <int dim>
    class FaceHistoryTransfer
    {
    public:
      /// One interface point: location (mm), unit normal of its canonical
      /// side, whether it belongs to an opened crack face, state.
      struct FacePoint
      {
        dealii::Point<dim>     location;
        dealii::Tensor<1, dim> normal;
        bool                   crack = false;
        /// The record's open flag (FaceRecord::open).
        bool                      open = false;
        interface::InterfaceState state;
      };

      /**
       * Register @p points (indexed by active cell index: the points of
       * the faces whose canonical side is that locally owned cell); call
       * after the refinement flags are set and before
       * execute_coarsening_and_refinement().
       */
      void
      prepare(dealii::parallel::distributed::Triangulation<dim> &triangulation,
              const std::vector<std::vector<FacePoint>>         &points);

      /// Receive the points after execute_coarsening_and_refinement() and
      /// copy those of owned cells to their ghosts.
      void
      unpack(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation);

      /// As prepare(), for Triangulation::save() (a checkpoint).
      void
      prepare_for_serialization(
        dealii::parallel::distributed::Triangulation<dim> &triangulation,
        const std::vector<std::vector<FacePoint>>         &points);

      /// As unpack(), from the cells of a triangulation just load()ed.
      void
      deserialize(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation);

      /**
       * The old point nearest to @p x among those received by the cells
       * @p a and @p b (active cell indices) that lie on the plane through
       * @p x with normal @p n (to @p tolerance mm) and have a parallel
       * normal, within @p radius mm of @p x; nullptr if there is none.
       */
      const FacePoint *
      nearest(const unsigned int            a,
              const unsigned int            b,
              const dealii::Point<dim>     &x,
              const dealii::Tensor<1, dim> &n,
              const double                  tolerance,
              const double                  radius) const;

    private:
      using CellData = std::vector<std::vector<double>>;

      void
      pack(dealii::parallel::distributed::Triangulation<dim> &triangulation,
           const std::vector<std::vector<FacePoint>>         &points);

      void
      receive(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation,
        CellData                                                &data);

      static constexpr unsigned int n_doubles =
        2 * dim + 2 + interface::InterfaceState::n_doubles;

      CellData                            packed;
      std::vector<std::vector<FacePoint>> received;
      std::unique_ptr<
        dealii::parallel::distributed::CellDataTransfer<dim, dim, CellData>>
        transfer;
    };
  } // namespace interface
} // namespace plyfrac

#endif
