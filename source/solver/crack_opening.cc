#include <plyfrac/discretization/crack_faces.h>
#include <plyfrac/solver/solid_model.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>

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
      if (crack_face_masks.size() != triangulation.n_active_cells())
        crack_face_masks.assign(triangulation.n_active_cells(), 0u);

      // 1. Owned DE cells with a cracked point: the faces their crack
      // normal (at the point of largest fracture indicator) selects.
      unsigned int changed = 0;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && space->discrete(cell) &&
            inelastic[parameters.geometry.laminate.plies[cell->material_id()]
                        .material])
          {
            const unsigned int c         = cell->active_cell_index();
            int                largest   = -1;
            double             indicator = -1.;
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
            const Eigen::Vector3d n =
              point_rotation[c * n_q_points + largest].R *
              history.committed_state(c, largest).crack_normal;
            Tensor<1, dim> normal;
            for (unsigned int d = 0; d < dim; ++d)
              normal[d] = n[d];
            // A crack normal out of a 2-D model's plane selects no face.
            if (normal.norm() < 0.5)
              continue;
            normal /= normal.norm();
            const unsigned int mask =
              crack_face_masks[c] |
              discretization::crack_face_mask<dim>(cell, normal);
            if (mask != crack_face_masks[c])
              {
                crack_face_masks[c] = mask;
                ++changed;
              }
          }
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



    template unsigned int
    SolidModel<2>::open_cracked_faces();
    template unsigned int
    SolidModel<3>::open_cracked_faces();
    template std::vector<std::pair<double, double>>
    SolidModel<2>::crack_alignment_by_ply(const double) const;
    template std::vector<std::pair<double, double>>
    SolidModel<3>::crack_alignment_by_ply(const double) const;
  } // namespace solver
} // namespace plyfrac
