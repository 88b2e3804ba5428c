#include <plyfrac/discretization/crack_faces.h>
#include <plyfrac/solver/solid_model.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    template <int dim>
    std::vector<std::pair<double, double>>
    SolidModel<dim>::crack_alignment_by_ply(const double tolerance) const
    {
      if (dim != 3)
        return {};
      const auto         &plies = parameters.geometry.laminate.plies;
      std::vector<double> area(plies.size(), 0.), aligned(plies.size(), 0.);
      std::vector<unsigned int> ply_of(triangulation.n_active_cells(), 0);
      for (const auto &cell : triangulation.active_cell_iterators())
        ply_of[cell->active_cell_index()] = cell->material_id();
      const double cos_tolerance = std::cos(tolerance * M_PI / 180.);
      for (const InterfacePoint &p : interface_points())
        if (p.crack)
          {
            const unsigned int ply = ply_of[p.cell];
            const double       a   = plies[ply].angle * M_PI / 180.;
            Tensor<1, dim>     transverse;
            transverse[0] = -std::sin(a);
            transverse[1] = std::cos(a);
            area[ply] += p.area;
            if (std::abs(p.normal * transverse) >= cos_tolerance)
              aligned[ply] += p.area;
          }
      Utilities::MPI::sum(area, comm, area);
      Utilities::MPI::sum(aligned, comm, aligned);
      std::vector<std::pair<double, double>> result;
      for (unsigned int k = 0; k < plies.size(); ++k)
        result.emplace_back(area[k], aligned[k]);
      return result;
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::open_cracked_faces()
    {
      const unsigned int n_cells = triangulation.n_active_cells();
      if (crack_face_masks.size() != n_cells)
        {
          crack_face_masks.assign(n_cells, 0u);
          crack_planes.assign(n_cells, {});
          crack_vertex_cells.clear();
        }
      const bool                  tracking = parameters.discrete.track_cracks;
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
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && space->discrete(cell) &&
            inelastic[parameters.geometry.laminate.plies[cell->material_id()]
                        .material])
          {
            const unsigned int c = cell->active_cell_index();
            // A cell on a tracked crack keeps its plane.
            if (tracking && crack_planes[c].valid)
              continue;
            int    largest   = -1;
            double indicator = -1.;
            for (unsigned int q = 0; q < n_q_points; ++q)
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
              point_rotation[c * n_q_points + largest].R * n_ply;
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
      if (Utilities::MPI::n_mpi_processes(comm) > 1)
        GridTools::exchange_cell_data_to_ghosts<
          unsigned int,
          parallel::distributed::Triangulation<dim>>(
          triangulation,
          [&](const auto &cell) {
            return crack_face_masks[cell->active_cell_index()];
          },
          [&](const auto &cell, const unsigned int &mask) {
            crack_face_masks[cell->active_cell_index()] = mask;
          });

      // 2. The canonical side of each selected face to a DE cell of the
      // same ply opens it (its points start failed in interior_penalty()).
      unsigned int opened = 0;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && space->discrete(cell))
          for (const unsigned int f : cell->face_indices())
            {
              if (!is_canonical_face(cell, f))
                continue;
              const auto neighbor = cell->neighbor(f);
              if (!space->discrete(neighbor) ||
                  neighbor->material_id() != cell->material_id())
                continue;
              const unsigned int neighbor_face =
                face_number_on_neighbor(cell, f);
              const bool selected =
                (crack_face_masks[cell->active_cell_index()] >> f) & 1u ||
                (crack_face_masks[neighbor->active_cell_index()] >>
                 neighbor_face) &
                  1u;
              if (!selected)
                continue;
              const auto key = std::make_pair(cell->active_cell_index(), f);
              if (face_history.count(key) != 0)
                continue;
              face_history[key].crack = true;
              ++opened;
            }
      return Utilities::MPI::sum(opened, comm);
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::track_cracks(
      const std::vector<Tensor<1, dim>> &candidate_normal,
      std::vector<double>               &candidate_indicator)
    {
      if (crack_vertex_cells.empty())
        crack_vertex_cells = GridTools::vertex_to_cell_map(triangulation);
      const bool parallel = Utilities::MPI::n_mpi_processes(comm) > 1;
      using Packed        = std::array<double, 2 * dim + 2>;
      const auto exchange = [&]() {
        if (!parallel)
          return;
        GridTools::exchange_cell_data_to_ghosts<
          Packed,
          parallel::distributed::Triangulation<dim>>(
          triangulation,
          [&](const auto &cell) {
            const unsigned int c = cell->active_cell_index();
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
          [&](const auto &cell, const Packed &packed) {
            const unsigned int               c     = cell->active_cell_index();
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
      const auto &plies = parameters.geometry.laminate.plies;
      // The cracked-cell neighbours that count: sharing a vertex, DE, of a
      // ply with the same fibre angle (the same family of cracks).
      const auto for_each_neighbor = [&](const auto &cell, const auto &f) {
        std::set<typename Triangulation<dim>::active_cell_iterator> seen;
        for (const unsigned int v : cell->vertex_indices())
          for (const auto &neighbor : crack_vertex_cells[cell->vertex_index(v)])
            if (neighbor != cell && !neighbor->is_artificial() &&
                space->discrete(typename DoFHandler<dim>::active_cell_iterator(
                  &triangulation,
                  neighbor->level(),
                  neighbor->index(),
                  &space->dof_handler)) &&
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



    template <int dim>
    std::vector<unsigned int>
    SolidModel<dim>::opened_face_masks() const
    {
      // The canonical side's bits, then on the ghosts.
      std::vector<unsigned int> canonical(triangulation.n_active_cells(), 0);
      for (const auto &[key, record] : face_history)
        if (record.open)
          canonical[key.first] |= 1u << key.second;
      if (Utilities::MPI::n_mpi_processes(comm) > 1)
        GridTools::exchange_cell_data_to_ghosts<
          unsigned int,
          parallel::distributed::Triangulation<dim>>(
          triangulation,
          [&](const auto &cell) {
            return canonical[cell->active_cell_index()];
          },
          [&](const auto &cell, const unsigned int &value) {
            canonical[cell->active_cell_index()] = value;
          });
      // The other side of each: the neighbour's bit on the facing face.
      std::vector<unsigned int> masks = canonical;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            {
              if (cell->at_boundary(f))
                continue;
              const auto neighbor = cell->neighbor(f);
              bool       open     = false;
              if (neighbor->has_children())
                for (unsigned int sf = 0; sf < cell->face(f)->n_children();
                     ++sf)
                  open =
                    open || (canonical[cell->neighbor_child_on_subface(f, sf)
                                         ->active_cell_index()] &
                             (1u << cell->neighbor_of_neighbor(f)));
              else
                open = canonical[neighbor->active_cell_index()] &
                       (1u << face_number_on_neighbor(cell, f));
              if (open)
                masks[cell->active_cell_index()] |= 1u << f;
            }
      return masks;
    }



    template <int dim>
    std::uint64_t
    SolidModel<dim>::n_opened_faces() const
    {
      std::uint64_t n = 0;
      for (const auto &face : face_history)
        n += face.second.open ? 1 : 0;
      return Utilities::MPI::sum(n, comm);
    }



    template unsigned int
    SolidModel<2>::open_cracked_faces();
    template unsigned int
    SolidModel<3>::open_cracked_faces();
    template unsigned int
    SolidModel<2>::track_cracks(const std::vector<Tensor<1, 2>> &,
                                std::vector<double> &);
    template unsigned int
    SolidModel<3>::track_cracks(const std::vector<Tensor<1, 3>> &,
                                std::vector<double> &);
    template std::vector<std::pair<double, double>>
    SolidModel<2>::crack_alignment_by_ply(const double) const;
    template std::vector<std::pair<double, double>>
    SolidModel<3>::crack_alignment_by_ply(const double) const;
    template std::vector<unsigned int>
    SolidModel<2>::opened_face_masks() const;
    template std::vector<unsigned int>
    SolidModel<3>::opened_face_masks() const;
    template std::uint64_t
    SolidModel<2>::n_opened_faces() const;
    template std::uint64_t
    SolidModel<3>::n_opened_faces() const;
  } // namespace solver
} // namespace plyfrac
