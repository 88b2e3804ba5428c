#include <plyfrac/base/ghost_exchange.h>
#include <plyfrac/interface/face_history_transfer.h>

#include <deal.II/grid/grid_tools.h>

#include <limits>

namespace plyfrac
{
  namespace interface
  {
    using namespace dealii;

    template <int dim>
    void
    FaceHistoryTransfer<dim>::prepare(
      parallel::distributed::Triangulation<dim> &triangulation,
      const std::vector<std::vector<FacePoint>> &points)
    {
      pack(triangulation, points);
      transfer->prepare_for_coarsening_and_refinement(packed);
    }



    template <int dim>
    void
    FaceHistoryTransfer<dim>::prepare_for_serialization(
      parallel::distributed::Triangulation<dim> &triangulation,
      const std::vector<std::vector<FacePoint>> &points)
    {
      pack(triangulation, points);
      transfer->prepare_for_serialization(packed);
    }



    template <int dim>
    void
    FaceHistoryTransfer<dim>::pack(
      parallel::distributed::Triangulation<dim> &triangulation,
      const std::vector<std::vector<FacePoint>> &points)
    {
      packed.assign(triangulation.n_active_cells(), std::vector<double>());
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned() &&
            cell->active_cell_index() < points.size())
          {
            const auto &cell_points   = points[cell->active_cell_index()];
            std::vector<double> &data = packed[cell->active_cell_index()];
            data.resize(cell_points.size() * n_doubles);
            for (unsigned int k = 0; k < cell_points.size(); ++k)
              {
                double *p = &data[k * n_doubles];
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    p[d]       = cell_points[k].location[d];
                    p[dim + d] = cell_points[k].normal[d];
                  }
                p[2 * dim]     = cell_points[k].crack ? 1. : 0.;
                p[2 * dim + 1] = cell_points[k].open ? 1. : 0.;
                cell_points[k].state.pack(p + 2 * dim + 2);
              }
          }
      // Every child carries all points of its parent; a parent those of
      // all its children.
      const auto refine = [](const auto &, const std::vector<double> parent) {
        return std::vector<std::vector<double>>(
          GeometryInfo<dim>::max_children_per_cell, parent);
      };
      const auto coarsen =
        [](const auto &, const std::vector<std::vector<double>> &children) {
          std::vector<double> parent;
          for (const auto &c : children)
            parent.insert(parent.end(), c.begin(), c.end());
          return parent;
        };
      transfer = std::make_unique<
        parallel::distributed::CellDataTransfer<dim, dim, CellData>>(
        triangulation, true, refine, coarsen);
    }



    template <int dim>
    void
    FaceHistoryTransfer<dim>::unpack(
      const parallel::distributed::Triangulation<dim> &triangulation)
    {
      CellData data(triangulation.n_active_cells());
      transfer->unpack(data);
      receive(triangulation, data);
    }



    template <int dim>
    void
    FaceHistoryTransfer<dim>::deserialize(
      const parallel::distributed::Triangulation<dim> &triangulation)
    {
      CellData data(triangulation.n_active_cells());
      transfer = std::make_unique<
        parallel::distributed::CellDataTransfer<dim, dim, CellData>>(
        triangulation, true);
      transfer->deserialize(data);
      receive(triangulation, data);
    }



    template <int dim>
    void
    FaceHistoryTransfer<dim>::receive(
      const parallel::distributed::Triangulation<dim> &triangulation,
      CellData                                        &data)
    {
      transfer.reset();
      packed.clear();
      exchange_to_ghosts(triangulation, data);
      received.assign(triangulation.n_active_cells(), {});
      for (unsigned int c = 0; c < data.size(); ++c)
        for (unsigned int k = 0; k + n_doubles <= data[c].size();
             k += n_doubles)
          {
            const double *p = &data[c][k];
            FacePoint     point;
            for (unsigned int d = 0; d < dim; ++d)
              {
                point.location[d] = p[d];
                point.normal[d]   = p[dim + d];
              }
            point.crack = p[2 * dim] > 0.5;
            point.open  = p[2 * dim + 1] > 0.5;
            point.state.unpack(p + 2 * dim + 2);
            received[c].push_back(point);
          }
    }



    template <int dim>
    const typename FaceHistoryTransfer<dim>::FacePoint *
    FaceHistoryTransfer<dim>::nearest(const unsigned int    a,
                                      const unsigned int    b,
                                      const Point<dim>     &x,
                                      const Tensor<1, dim> &n,
                                      const double          tolerance,
                                      const double          radius) const
    {
      const FacePoint *best     = nullptr;
      double           distance = radius;
      for (const unsigned int c : {a, b})
        if (c < received.size())
          for (const FacePoint &p : received[c])
            {
              if (std::abs(p.normal * n) < 0.99 ||
                  std::abs((p.location - x) * n) > tolerance)
                continue;
              const double r = p.location.distance(x);
              if (r <= distance)
                {
                  distance = r;
                  best     = &p;
                }
            }
      return best;
    }



    template class FaceHistoryTransfer<2>;
    template class FaceHistoryTransfer<3>;
  } // namespace interface
} // namespace plyfrac
