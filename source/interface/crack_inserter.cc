#include <plyfrac/base/ghost_exchange.h>
#include <plyfrac/discretization/crack_faces.h>
#include <plyfrac/discretization/face_topology.h>
#include <plyfrac/interface/crack_inserter.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/hp/fe_values.h>

#include <algorithm>

namespace plyfrac
{
  namespace interface
  {
    using namespace dealii;



    template <int dim>
    CrackInserter<dim>::CrackInserter(
      const parallel::distributed::Triangulation<dim> &triangulation,
      const discretization::FESpace<dim>              &space,
      const discretization::MaterialHistory<dim>      &history,
      const std::vector<material::PointFrame>         &point_rotation,
      const discretization::CellCouplingData<dim>     &coupling,
      const std::vector<geometry::Ply>                &plies,
      const bool                                       tracking_enabled,
      const double                                     thickness_scale,
      InterfaceRegistry<dim>                          &registry)
        : comm(triangulation.get_communicator())
        , triangulation(triangulation)
        , space(space)
        , history(history)
        , point_rotation(point_rotation)
        , coupling(coupling)
        , plies(plies)
        , tracking_enabled(tracking_enabled)
        , thickness_scale(thickness_scale)
        , registry(registry)
    {}



    template <int dim>
    void
    CrackInserter<dim>::clear()
    {
      crack_face_masks.clear();
      crack_planes.clear();
      crack_vertex_cells.clear();
    }

    template <int dim>
    std::vector<double>
    CrackInserter<dim>::cell_state(const unsigned int c) const
    {
      std::vector<double> data(n_cell_doubles, 0.);
      if (c < crack_face_masks.size())
        {
          const discretization::CrackPlane<dim> &plane = crack_planes[c];
          data[0]                                      = crack_face_masks[c];
          data[1]                                      = plane.valid ? 1. : 0.;
          for (unsigned int d = 0; d < dim; ++d)
            {
              data[2 + d]       = plane.point[d];
              data[2 + dim + d] = plane.normal[d];
            }
        }
      return data;
    }



    template <int dim>
    void
    CrackInserter<dim>::restore_cell_states(
      const std::vector<std::vector<double>> &states)
    {
      const unsigned int n_cells = triangulation.n_active_cells();
      crack_face_masks.assign(n_cells, 0u);
      crack_planes.assign(n_cells, {});
      crack_vertex_cells.clear();
      for (unsigned int c = 0;
           c < std::min<std::size_t>(n_cells, states.size());
           ++c)
        if (states[c].size() == n_cell_doubles)
          {
            const std::vector<double> &data = states[c];
            crack_face_masks[c] = static_cast<unsigned int>(data[0]);
            discretization::CrackPlane<dim> &plane = crack_planes[c];
            plane.valid                            = data[1] > 0.5;
            for (unsigned int d = 0; d < dim; ++d)
              {
                plane.point[d]  = data[2 + d];
                plane.normal[d] = data[2 + dim + d];
              }
          }
      exchange_to_ghosts(triangulation, crack_face_masks);
      using Packed = std::array<double, 2 * dim + 1>;
      exchange_to_ghosts<Packed>(
        triangulation,
        [&](const unsigned int c) {
          Packed packed;
          packed[0] = crack_planes[c].valid ? 1. : 0.;
          for (unsigned int d = 0; d < dim; ++d)
            {
              packed[1 + d]       = crack_planes[c].point[d];
              packed[1 + dim + d] = crack_planes[c].normal[d];
            }
          return packed;
        },
        [&](const unsigned int c, const Packed &packed) {
          crack_planes[c].valid = packed[0] > 0.5;
          for (unsigned int d = 0; d < dim; ++d)
            {
              crack_planes[c].point[d]  = packed[1 + d];
              crack_planes[c].normal[d] = packed[1 + dim + d];
            }
        });
    }



    template <int dim>
    unsigned int
    CrackInserter<dim>::insert()
    {
      const unsigned int n_cells = triangulation.n_active_cells();
      if (crack_face_masks.size() != n_cells)
        {
          crack_face_masks.assign(n_cells, 0u);
          crack_planes.assign(n_cells, {});
          crack_vertex_cells.clear();
        }
      const bool                  tracking = tracking_enabled;
      std::vector<Tensor<1, dim>> candidate_normal;
      std::vector<double>         candidate_indicator;
      if (tracking)
        {
          candidate_normal.assign(n_cells, Tensor<1, dim>());
          candidate_indicator.assign(n_cells, -1.);
        }

      // 1. Owned DE cells with a cracked point: the faces their crack
      // normal (at the point of largest fracture indicator) selects, or
      // with tracking the candidates for a crack plane.
      unsigned int changed = 0, n_candidates = 0;
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && space.discrete(cell) &&
            coupling.inelastic(cell))
          {
            const unsigned int c = cell->active_cell_index();
            // A cell on a tracked crack keeps its plane.
            if (tracking && crack_planes[c].valid)
              continue;
            int    largest   = -1;
            double indicator = -1.;
            for (unsigned int q = 0; q < space.quadrature[0].size(); ++q)
              {
                const auto &state = history.committed_state(c, q);
                if (state.cracked && state.fracture_indicator > indicator)
                  {
                    indicator = state.fracture_indicator;
                    largest   = q;
                  }
              }
            if (largest < 0)
              continue;
            Eigen::Vector3d n_ply =
              history.committed_state(c, largest).crack_normal;
            // Tracked cracks run through the ply's thickness: their normal
            // is the crack normal's part in the ply plane (axes 1-2).
            if (tracking)
              {
                n_ply[2] = 0.;
                if (n_ply.norm() < 0.5)
                  continue;
                n_ply.normalize();
              }
            const Eigen::Vector3d n =
              point_rotation[c * space.quadrature[0].size() + largest].R *
              n_ply;
            Tensor<1, dim> normal;
            for (unsigned int d = 0; d < dim; ++d)
              normal[d] = n[d];
            // A crack normal out of a 2-D model's plane selects no face.
            if (normal.norm() < 0.5)
              continue;
            normal /= normal.norm();
            if (tracking)
              {
                if (!crack_planes[c].valid)
                  {
                    candidate_normal[c]    = normal;
                    candidate_indicator[c] = indicator;
                    ++n_candidates;
                  }
                continue;
              }
            const unsigned int mask =
              crack_face_masks[c] |
              discretization::crack_face_mask<dim>(cell, normal);
            if (mask != crack_face_masks[c])
              {
                crack_face_masks[c] = mask;
                ++changed;
              }
          }
      if (tracking && Utilities::MPI::sum(n_candidates, comm) > 0)
        changed = track_cracks(candidate_normal, candidate_indicator);
      if (Utilities::MPI::sum(changed, comm) == 0)
        return 0;
      exchange_to_ghosts(triangulation, crack_face_masks);

      // 2. The canonical side of each selected face to a DE cell of the
      // same ply opens it: its record, every point failed.
      unsigned int          opened = 0;
      hp::FEFaceValues<dim> face_values(space.mapping,
                                        space.fe,
                                        space.face_quadrature,
                                        update_JxW_values |
                                          update_normal_vectors |
                                          update_quadrature_points);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && space.discrete(cell))
          for (const unsigned int f : cell->face_indices())
            {
              if (!discretization::is_canonical_face(cell, f))
                continue;
              const auto neighbor = cell->neighbor(f);
              if (!space.discrete(neighbor) ||
                  neighbor->material_id() != cell->material_id())
                continue;
              const unsigned int neighbor_face =
                discretization::face_number_on_neighbor(cell, f);
              const bool selected =
                (crack_face_masks[cell->active_cell_index()] >> f) & 1u ||
                (crack_face_masks[neighbor->active_cell_index()] >>
                 neighbor_face) &
                  1u;
              if (!selected)
                continue;
              const auto key = std::make_pair(cell->active_cell_index(), f);
              if (registry.count(key) != 0)
                continue;
              face_values.reinit(cell, f);
              const auto     &side = face_values.get_present_fe_values();
              FaceRecord<dim> record;
              record.crack = true;
              record.committed.assign(side.n_quadrature_points,
                                      registry.crack_law()->failed_state());
              record.fill(side, thickness_scale);
              registry[key] = std::move(record);
              ++opened;
            }
      return Utilities::MPI::sum(opened, comm);
    }



    template <int dim>
    unsigned int
    CrackInserter<dim>::track_cracks(
      const std::vector<Tensor<1, dim>> &candidate_normal,
      std::vector<double>               &candidate_indicator)
    {
      if (crack_vertex_cells.empty())
        crack_vertex_cells = GridTools::vertex_to_cell_map(triangulation);
      using Packed        = std::array<double, 2 * dim + 2>;
      const auto exchange = [&]() {
        exchange_to_ghosts<Packed>(
          triangulation,
          [&](const unsigned int c) {
            const discretization::CrackPlane<dim> &plane = crack_planes[c];
            Packed                                 packed;
            packed[0] = plane.valid ? 1. : 0.;
            for (unsigned int d = 0; d < dim; ++d)
              {
                packed[1 + d]       = plane.point[d];
                packed[1 + dim + d] = plane.normal[d];
              }
            packed[1 + 2 * dim] = candidate_indicator[c];
            return packed;
          },
          [&](const unsigned int c, const Packed &packed) {
            discretization::CrackPlane<dim> &plane = crack_planes[c];
            plane.valid                            = packed[0] > 0.5;
            for (unsigned int d = 0; d < dim; ++d)
              {
                plane.point[d]  = packed[1 + d];
                plane.normal[d] = packed[1 + dim + d];
              }
            candidate_indicator[c] = packed[1 + 2 * dim];
          });
      };
      // The cracked-cell neighbours that count: sharing a vertex, DE, of a
      // ply with the same fibre angle (the same family of cracks).
      const auto for_each_neighbor = [&](const auto &cell, const auto &f) {
        std::set<typename Triangulation<dim>::active_cell_iterator> seen;
        for (const unsigned int v : cell->vertex_indices())
          for (const auto &neighbor : crack_vertex_cells[cell->vertex_index(v)])
            if (neighbor != cell && !neighbor->is_artificial() &&
                space.discrete(typename DoFHandler<dim>::active_cell_iterator(
                  &triangulation,
                  neighbor->level(),
                  neighbor->index(),
                  &space.dof_handler)) &&
                plies[neighbor->material_id()].angle ==
                  plies[cell->material_id()].angle &&
                seen.insert(neighbor).second)
              f(neighbor);
      };
      const auto is_candidate = [&](const unsigned int c) {
        return candidate_indicator[c] >= 0. && !crack_planes[c].valid;
      };
      const auto set_plane = [&](const auto                            &cell,
                                 const discretization::CrackPlane<dim> &plane) {
        const unsigned int c = cell->active_cell_index();
        crack_planes[c]      = plane;
        crack_face_masks[c] = discretization::plane_face_mask<dim>(cell, plane);
        candidate_indicator[c] = -1.;
      };

      // The owned candidates, once: each round visits only them.
      std::vector<typename Triangulation<dim>::active_cell_iterator> owned;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned() &&
            candidate_indicator[cell->active_cell_index()] >= 0.)
          owned.push_back(cell);

      exchange();
      unsigned int given = 0;
      while (true)
        {
          // a. Continue the planes that cross candidates (all decided from
          // the planes before this round, so ranks agree).
          std::vector<
            std::pair<typename Triangulation<dim>::active_cell_iterator,
                      discretization::CrackPlane<dim>>>
            decided;
          for (const auto &cell : owned)
            {
              const unsigned int c = cell->active_cell_index();
              if (!is_candidate(c))
                continue;
              double                          nearest = 1e300;
              discretization::CrackPlane<dim> plane;
              for_each_neighbor(cell, [&](const auto &neighbor) {
                const auto &other = crack_planes[neighbor->active_cell_index()];
                if (!other.valid ||
                    !discretization::plane_crosses_cell<dim>(cell, other))
                  return;
                const double distance =
                  other.normal * (cell->center() - other.point);
                if (std::abs(distance) < nearest)
                  {
                    nearest      = std::abs(distance);
                    plane.valid  = true;
                    plane.point  = cell->center() - distance * other.normal;
                    plane.normal = candidate_normal[c];
                    if (plane.normal * other.normal < 0.)
                      plane.normal = -plane.normal;
                  }
              });
              if (plane.valid)
                decided.emplace_back(cell, plane);
            }
          // b. Once nothing continues: start planes at local maxima of the
          // indicator among candidates that touch no crack.
          const bool starting =
            Utilities::MPI::sum(static_cast<unsigned int>(decided.size()),
                                comm) == 0;
          if (starting)
            for (const auto &cell : owned)
              {
                const unsigned int c = cell->active_cell_index();
                if (!is_candidate(c))
                  continue;
                bool starts = true;
                for_each_neighbor(cell, [&](const auto &neighbor) {
                  const unsigned int n = neighbor->active_cell_index();
                  if (crack_planes[n].valid ||
                      (is_candidate(n) &&
                       (candidate_indicator[n] > candidate_indicator[c] ||
                        (candidate_indicator[n] == candidate_indicator[c] &&
                         neighbor->id() < cell->id()))))
                    starts = false;
                });
                if (starts)
                  {
                    discretization::CrackPlane<dim> plane;
                    plane.valid  = true;
                    plane.point  = cell->center();
                    plane.normal = discretization::canonical_crack_normal<dim>(
                      candidate_normal[c]);
                    decided.emplace_back(cell, plane);
                  }
              }
          if (Utilities::MPI::sum(static_cast<unsigned int>(decided.size()),
                                  comm) == 0)
            break;
          for (const auto &d : decided)
            set_plane(d.first, d.second);
          given += decided.size();
          exchange();
        }
      return given;
    }



    template class CrackInserter<2>;
    template class CrackInserter<3>;
  } // namespace interface
} // namespace plyfrac
