#include <plyfrac/base/ghost_exchange.h>
#include <plyfrac/discretization/face_topology.h>
#include <plyfrac/interface/interface_registry.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <iostream>

namespace plyfrac
{
  namespace interface
  {
    using namespace dealii;



    template <int dim>
    void
    FaceRecord<dim>::restore_held_branches()
    {
      held.resize(committed.size());
      changes.assign(committed.size(), 0);
      for (unsigned int q = 0; q < committed.size(); ++q)
        held[q] = (committed[q].status == InterfaceStatus::softening
                     ? committed[q].branch
                     : SofteningBranch::automatic);
    }



    template <int dim>
    void
    FaceRecord<dim>::fill(const FEFaceValuesBase<dim> &side,
                          const double                 thickness_scale)
    {
      trial = committed;
      restore_held_branches();
      area.resize(side.n_quadrature_points);
      location.resize(side.n_quadrature_points);
      normal.resize(side.n_quadrature_points);
      for (unsigned int q = 0; q < side.n_quadrature_points; ++q)
        {
          area[q]     = side.JxW(q) * thickness_scale;
          location[q] = side.quadrature_point(q);
          normal[q]   = side.normal_vector(q);
        }
    }



    template <int dim>
    void
    InterfaceRegistry<dim>::setup(const MPI_Comm             comm,
                                  const bool                 discrete_region,
                                  const std::string         &interlaminar_law,
                                  const bool                 open_cracked_faces,
                                  const InterfaceParameters &parameters)
    {
      this->comm = comm;
      records.clear();
      interlaminar.reset();
      if (discrete_region && interlaminar_law != "intact")
        interlaminar = create_interface_law(interlaminar_law, parameters);
      crack.reset();
      if (discrete_region && open_cracked_faces)
        crack = create_interface_law("brittle", parameters);
    }



    template <int dim>
    void
    InterfaceRegistry<dim>::commit()
    {
      for (auto &[key, record] : records)
        {
          for (auto &state : record.trial)
            law(record).initiate_pending(state);
          record.committed = record.trial;
          record.restore_held_branches();
          record.update_open();
        }
    }



    template <int dim>
    void
    FaceRecord<dim>::update_open()
    {
      open = !tied && (crack || std::all_of(committed.begin(),
                                            committed.end(),
                                            [](const InterfaceState &s) {
                                              return s.failed();
                                            }));
    }



    template <int dim>
    void
    InterfaceRegistry<dim>::reset()
    {
      for (auto &[key, record] : records)
        {
          record.trial = record.committed;
          record.restore_held_branches();
        }
    }



    template <int dim>
    unsigned int
    InterfaceRegistry<dim>::update_held_branches(const double tolerance,
                                                 const bool   log)
    {
      // A point whose branch changes more often than this within a step
      // stays on the unloading branch for the rest of the step: its damage
      // then lags by one step (it grows at the next step's first check),
      // instead of the active set cycling, which happens when the step
      // would need a snap-back (one group of points loading unloads
      // another, and back).
      constexpr unsigned char max_changes = 2, frozen = 255;
      unsigned int            changed = 0;
      for (auto &[key, record] : records)
        for (unsigned int q = 0; q < record.committed.size(); ++q)
          {
            if (record.changes[q] == frozen)
              continue;
            SofteningBranch law_choice =
              law(record).branch_of(record.trial[q].jump,
                                    record.committed[q],
                                    record.held[q],
                                    tolerance);
            if (law_choice == record.held[q])
              continue;
            if (++record.changes[q] > max_changes)
              {
                record.changes[q] = frozen;
                law_choice        = SofteningBranch::unloading;
                if (log)
                  std::cerr << "  interface point at " << record.location[q]
                            << " held on unloading for this step" << std::endl;
                if (law_choice == record.held[q])
                  continue;
              }
            record.held[q] = law_choice;
            ++changed;
          }
      return Utilities::MPI::sum(changed, comm);
    }



    template <int dim>
    unsigned int
    InterfaceRegistry<dim>::contact_changes() const
    {
      // In contact with a pressure above a thousandth of the normal
      // strength: faces that touch at a gap of round-off (a failed
      // interface sheared at zero opening) toggle without any kink in the
      // work.
      const auto closed = [](const InterfaceState &state,
                             const double          pressure) {
        return state.status == InterfaceStatus::failed &&
               (state.contact == ContactStatus::stick ||
                state.contact == ContactStatus::slip) &&
               -state.traction[0] > pressure;
      };
      unsigned int changes = 0;
      for (const auto &[key, record] : records)
        {
          const double pressure =
            1e-3 * law(record).get_parameters().normal_strength;
          for (unsigned int q = 0; q < record.trial.size(); ++q)
            if (q < record.committed.size() &&
                record.committed[q].status == InterfaceStatus::failed &&
                closed(record.trial[q], pressure) !=
                  closed(record.committed[q], pressure))
              ++changes;
        }
      return Utilities::MPI::sum(changes, comm);
    }



    template <int dim>
    InterfaceStatistics
    InterfaceRegistry<dim>::statistics() const
    {
      double local[5] = {0., 0., 0., 0., 0.}, global[5];
      for (const auto &[key, record] : records)
        for (unsigned int q = 0; q < record.committed.size(); ++q)
          {
            const auto &state = record.committed[q];
            local[0] += 1.;
            if (record.crack)
              local[4] += record.area[q];
            else if (state.status == InterfaceStatus::failed)
              local[1] += record.area[q];
            else if (state.status == InterfaceStatus::softening)
              local[2] += record.area[q];
            // Extrinsic laws book the energy of a fictitious penalty spring
            // at onset (onset_energy) that the intact coupling never
            // stored: the model's dissipation is the work from onset.
            const double fictitious =
              law(record).extrinsic() ? state.onset_energy : 0.;
            local[3] += (std::max(state.dissipated_energy - fictitious, 0.) +
                         state.friction_work) *
                        record.area[q];
          }
      Utilities::MPI::sum(local, comm, global);
      InterfaceStatistics s;
      s.n_points          = global[0];
      s.delaminated_area  = global[1];
      s.damaged_area      = global[2];
      s.dissipated_energy = global[3];
      s.opened_crack_area = global[4];
      return s;
    }



    template <int dim>
    std::vector<unsigned int>
    InterfaceRegistry<dim>::opened_face_masks(
      const parallel::distributed::Triangulation<dim> &triangulation,
      const DoFHandler<dim>                           &dof_handler) const
    {
      // The canonical side's bits, then on the ghosts.
      std::vector<unsigned int> canonical(triangulation.n_active_cells(), 0);
      for (const auto &[key, record] : records)
        if (record.open)
          canonical[key.first] |= 1u << key.second;
      exchange_to_ghosts(triangulation, canonical);
      // The other side of each: the neighbour's bit on the facing face.
      std::vector<unsigned int> masks = canonical;
      for (const auto &cell : dof_handler.active_cell_iterators())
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
                       (1u << discretization::face_number_on_neighbor(cell, f));
              if (open)
                masks[cell->active_cell_index()] |= 1u << f;
            }
      return masks;
    }



    template <int dim>
    std::uint64_t
    InterfaceRegistry<dim>::n_opened_faces() const
    {
      std::uint64_t n = 0;
      for (const auto &face : records)
        n += face.second.open ? 1 : 0;
      return Utilities::MPI::sum(n, comm);
    }



    template struct FaceRecord<2>;
    template struct FaceRecord<3>;
    template class InterfaceRegistry<2>;
    template class InterfaceRegistry<3>;
  } // namespace interface
} // namespace plyfrac
