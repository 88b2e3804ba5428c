#ifndef plyfrac_base_ghost_exchange_h
#define plyfrac_base_ghost_exchange_h

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_tools.h>

#include <vector>

namespace plyfrac
{
  /**
   * Send a value of each locally owned cell to its ghost copies on the other
   * ranks: @p get(c) gives the value (type T) of the owned cell with active
   * index c, @p set(c, value) stores it at the ghost with that index. One
   * rank: nothing to do. Collective. The one ghost exchange of per-cell
   * data of plyfrac.
   */
  template <typename T, int dim, typename Get, typename Set>
  void
  exchange_to_ghosts(
    const dealii::parallel::distributed::Triangulation<dim> &triangulation,
    const Get                                               &get,
    const Set                                               &set)
  {
    if (dealii::Utilities::MPI::n_mpi_processes(
          triangulation.get_communicator()) == 1)
      return;
    dealii::GridTools::exchange_cell_data_to_ghosts<
      T,
      dealii::parallel::distributed::Triangulation<dim>>(
      triangulation,
      [&](const auto &cell) { return get(cell->active_cell_index()); },
      [&](const auto &cell, const T &value) {
        set(cell->active_cell_index(), value);
      });
  }

  /**
   * The same for a vector @p per_cell indexed by active cell index.
   */
  template <typename T, int dim>
  void
  exchange_to_ghosts(
    const dealii::parallel::distributed::Triangulation<dim> &triangulation,
    std::vector<T>                                          &per_cell)
  {
    exchange_to_ghosts<T>(
      triangulation,
      [&](const unsigned int c) { return per_cell[c]; },
      [&](const unsigned int c, const T &value) { per_cell[c] = value; });
  }
} // namespace plyfrac

#endif
