#ifndef plyfrac_discretization_material_history_h
#define plyfrac_discretization_material_history_h

#include <plyfrac/material/material_model.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/distributed/cell_data_transfer.h>
#include <deal.II/distributed/tria.h>

#include <memory>
#include <vector>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * Quadrature-point history of the ply material: the converged
     * (committed) state and the trial state of the current iterate for
     * every quadrature point of every locally owned cell, indexed by
     * active cell index. The states move with their cells when the mesh is
     * refined, coarsened or repartitioned: a new quadrature point takes the
     * state of the nearest quadrature point of its parent (refinement) or of
     * the child that contains it (coarsening), so softened and cracked
     * points stay exactly what they were (no smoothing of the history).
     */
    template <int dim>
    class MaterialHistory
    {
    public:
      /// Fresh (undamaged) states for @p n_cells cells of @p quadrature.
      void
      reinit(const unsigned int             n_cells,
             const dealii::Quadrature<dim> &quadrature);

      /// True once reinit() was called with at least one point.
      bool
      empty() const
      {
        return committed.empty();
      }

      unsigned int
      n_points_per_cell() const
      {
        return n_q;
      }

      const material::MaterialState &
      committed_state(const unsigned int cell, const unsigned int q) const
      {
        return committed[cell * n_q + q];
      }

      material::MaterialState &
      trial_state(const unsigned int cell, const unsigned int q)
      {
        return trial[cell * n_q + q];
      }

      const material::MaterialState &
      trial_state(const unsigned int cell, const unsigned int q) const
      {
        return trial[cell * n_q + q];
      }

      /// Accept the trial states as converged.
      void
      commit()
      {
        committed = trial;
      }

      /// Drop the trial states (back to the converged ones).
      void
      reset_trial()
      {
        trial = committed;
      }

      /**
       * Register the committed states for transfer; call after the
       * refinement flags are set and before
       * execute_coarsening_and_refinement() of @p triangulation.
       */
      void
      prepare_for_refinement(
        dealii::parallel::distributed::Triangulation<dim> &triangulation);

      /// Receive the states after execute_coarsening_and_refinement().
      void
      unpack_after_refinement(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation);

      /// Attach the committed states to the cells for
      /// Triangulation::save() (a checkpoint). Collective.
      void
      prepare_for_serialization(
        dealii::parallel::distributed::Triangulation<dim> &triangulation);

      /// The committed (and trial) states from the cells of a triangulation
      /// just load()ed, in the order the data were attached. Collective.
      void
      deserialize(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation);

    private:
      using CellData = std::vector<std::vector<double>>;

      std::vector<double>
      pack_cell(const unsigned int cell) const;

      void
      pack(dealii::parallel::distributed::Triangulation<dim> &triangulation);

      void
      unpack(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation,
        const bool from_checkpoint);

      unsigned int                         n_q = 0;
      std::vector<dealii::Point<dim>>      points;
      std::vector<material::MaterialState> committed, trial;

      /// nearest_in_parent[c][q]: parent point nearest to point q of child c.
      std::vector<std::vector<unsigned int>> nearest_in_parent;
      /// child_of_parent_point[q] = (child, point of that child) nearest to
      /// parent point q, inside the child that contains it.
      std::vector<std::pair<unsigned int, unsigned int>> nearest_in_child;

      CellData packed;
      std::unique_ptr<
        dealii::parallel::distributed::CellDataTransfer<dim, dim, CellData>>
        transfer;
    };
  } // namespace discretization
} // namespace plyfrac

#endif
