#include <plyfrac/discretization/material_history.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/distributed/cell_data_transfer.templates.h>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

    namespace
    {
      /// Index of the point of @p points nearest to @p p.
      template <int dim>
      unsigned int
      nearest(const std::vector<Point<dim>> &points, const Point<dim> &p)
      {
        unsigned int best = 0;
        for (unsigned int i = 1; i < points.size(); ++i)
          if (points[i].distance_square(p) < points[best].distance_square(p))
            best = i;
        return best;
      }
    } // namespace



    template <int dim>
    void
    MaterialHistory<dim>::reinit(const unsigned int     n_cells,
                                 const Quadrature<dim> &quadrature)
    {
      n_q    = quadrature.size();
      points = quadrature.get_points();
      committed.assign(n_cells * n_q, material::MaterialState());
      trial = committed;

      // Point maps of isotropic refinement (same for every cell).
      const unsigned int n_children = GeometryInfo<dim>::max_children_per_cell;
      nearest_in_parent.assign(n_children, std::vector<unsigned int>(n_q));
      for (unsigned int c = 0; c < n_children; ++c)
        for (unsigned int q = 0; q < n_q; ++q)
          nearest_in_parent[c][q] =
            nearest(points,
                    GeometryInfo<dim>::child_to_cell_coordinates(points[q], c));
      nearest_in_child.resize(n_q);
      for (unsigned int q = 0; q < n_q; ++q)
        for (unsigned int c = 0; c < n_children; ++c)
          {
            const Point<dim> p =
              GeometryInfo<dim>::cell_to_child_coordinates(points[q], c);
            if (GeometryInfo<dim>::is_inside_unit_cell(p, 1e-12))
              {
                nearest_in_child[q] = {c, nearest(points, p)};
                break;
              }
          }
    }



    template <int dim>
    std::vector<double>
    MaterialHistory<dim>::pack_cell(const unsigned int cell) const
    {
      std::vector<double> data(n_q * material::MaterialState::n_doubles);
      for (unsigned int q = 0; q < n_q; ++q)
        committed[cell * n_q + q].pack(
          &data[q * material::MaterialState::n_doubles]);
      return data;
    }



    template <int dim>
    void
    MaterialHistory<dim>::prepare_for_refinement(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      pack(triangulation);
      transfer->prepare_for_coarsening_and_refinement(packed);
    }



    template <int dim>
    void
    MaterialHistory<dim>::prepare_for_serialization(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      pack(triangulation);
      transfer->prepare_for_serialization(packed);
    }



    template <int dim>
    void
    MaterialHistory<dim>::unpack_after_refinement(
      const parallel::distributed::Triangulation<dim> &triangulation)
    {
      unpack(triangulation, false);
    }



    template <int dim>
    void
    MaterialHistory<dim>::deserialize(
      const parallel::distributed::Triangulation<dim> &triangulation)
    {
      unpack(triangulation, true);
    }



    template <int dim>
    void
    MaterialHistory<dim>::pack(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      const unsigned int N = material::MaterialState::n_doubles;
      packed.assign(triangulation.n_active_cells(), std::vector<double>());
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          packed[cell->active_cell_index()] =
            pack_cell(cell->active_cell_index());

      const auto refine = [this, N](const auto &,
                                    const std::vector<double> parent) {
        std::vector<std::vector<double>> children(
          GeometryInfo<dim>::max_children_per_cell,
          std::vector<double>(n_q * N));
        for (unsigned int c = 0; c < children.size(); ++c)
          for (unsigned int q = 0; q < n_q; ++q)
            std::copy_n(&parent[nearest_in_parent[c][q] * N],
                        N,
                        &children[c][q * N]);
        return children;
      };
      const auto coarsen =
        [this, N](const auto &,
                  const std::vector<std::vector<double>> &children) {
          std::vector<double> parent(n_q * N);
          for (unsigned int q = 0; q < n_q; ++q)
            std::copy_n(&children[nearest_in_child[q].first]
                                 [nearest_in_child[q].second * N],
                        N,
                        &parent[q * N]);
          return parent;
        };
      transfer = std::make_unique<
        parallel::distributed::CellDataTransfer<dim, dim, CellData>>(
        triangulation, true, refine, coarsen);
    }



    template <int dim>
    void
    MaterialHistory<dim>::unpack(
      const parallel::distributed::Triangulation<dim> &triangulation,
      const bool                                       from_checkpoint)
    {
      const unsigned int N = material::MaterialState::n_doubles;
      CellData           received(triangulation.n_active_cells());
      if (from_checkpoint)
        {
          // A cell of a loaded mesh keeps its own data.
          transfer = std::make_unique<
            parallel::distributed::CellDataTransfer<dim, dim, CellData>>(
            triangulation, true);
          transfer->deserialize(received);
        }
      else
        transfer->unpack(received);
      transfer.reset();
      packed.clear();
      committed.assign(triangulation.n_active_cells() * n_q,
                       material::MaterialState());
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const std::vector<double> &data =
              received[cell->active_cell_index()];
            AssertThrow(data.size() == n_q * N,
                        ExcMessage("material history lost in the transfer"));
            for (unsigned int q = 0; q < n_q; ++q)
              committed[cell->active_cell_index() * n_q + q].unpack(
                &data[q * N]);
          }
      trial = committed;
    }



    template class MaterialHistory<2>;
    template class MaterialHistory<3>;
  } // namespace discretization
} // namespace plyfrac

// The cell data of the histories and checkpoints (deal.II instantiates
// CellDataTransfer for its vector types only).
template class dealii::parallel::distributed::
  CellDataTransfer<2, 2, std::vector<std::vector<double>>>;
template class dealii::parallel::distributed::
  CellDataTransfer<3, 3, std::vector<std::vector<double>>>;
