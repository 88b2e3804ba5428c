#include <plyfrac/base/ghost_exchange.h>
#include <plyfrac/base/input_error.h>
#include <plyfrac/base/profiler.h>
#include <plyfrac/geometry/mesh_builder.h>
#include <plyfrac/interface/face_history_transfer.h>
#include <plyfrac/material/frame_rotation.h>
#include <plyfrac/material/plane_reduction.h>
#include <plyfrac/solver/solid_model.h>
#include <plyfrac/solver/stable_time_step.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/cell_data_transfer.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/hp/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    template <int dim>
    SolidModel<dim>::SolidModel(const ModelParameters<dim> &parameters,
                                MPI_Comm                    comm)
        : comm(comm)
        , parameters(parameters)
        , triangulation(comm)
    {}



    template <int dim>
    double
    SolidModel<dim>::thickness_scale() const
    {
      return dim == 2 ? parameters.geometry.width : 1.;
    }



    template <int dim>
    void
    SolidModel<dim>::setup()
    {
      setup_model("", nullptr);
    }



    template <int dim>
    void
    SolidModel<dim>::setup_from_checkpoint(const std::string       &file,
                                           std::vector<VectorType> &vectors)
    {
      setup_model(file, &vectors);
    }



    template <int dim>
    std::vector<VectorType>
    SolidModel<dim>::ghosted_copies(
      const std::vector<const VectorType *> &vectors) const
    {
      std::vector<VectorType> ghosted(vectors.size());
      for (unsigned int i = 0; i < vectors.size(); ++i)
        {
          initialize_vector(ghosted[i]);
          // A vector never set up (size 0) is taken as zero.
          if (vectors[i]->size() == ghosted[i].size())
            ghosted[i] = *vectors[i];
          ghosted[i].update_ghost_values();
        }
      return ghosted;
    }



    template <int dim>
    void
    SolidModel<dim>::save_checkpoint(
      const std::string                     &file,
      const std::vector<const VectorType *> &vectors)
    {
      // The order of attachment is the order of setup_model()'s reading.
      const std::vector<VectorType>   ghosted = ghosted_copies(vectors);
      std::vector<const VectorType *> in;
      for (const VectorType &v : ghosted)
        in.push_back(&v);
      parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
        space->dof_handler);
      transfer.prepare_for_serialization(in);
      for (discretization::ForceTerm<dim> *term : force_terms)
        term->prepare_checkpoint(triangulation);
      // Per cell: the vector count, erosion, the crack inserter's state.
      CellStates states(triangulation.n_active_cells());
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int   c    = cell->active_cell_index();
            std::vector<double> &data = states[c];
            data.push_back(vectors.size());
            data.push_back(coupling.is_eroded(c) ? 1. : 0.);
            // The committed secant ratio of the DE faces' symmetry term
            // (-1: none kept).
            data.push_back(coupling.symmetry_weight.size() ==
                               triangulation.n_active_cells()
                             ? coupling.symmetry_weight[c]
                             : -1.);
            if (crack_inserter)
              {
                const std::vector<double> crack = crack_inserter->cell_state(c);
                data.insert(data.end(), crack.begin(), crack.end());
              }
          }
      parallel::distributed::CellDataTransfer<dim, dim, CellStates>
        cell_transfer(triangulation, true);
      cell_transfer.prepare_for_serialization(states);
      triangulation.save(file);
      // What the coarse mesh must be for load() (checked before it).
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        std::ofstream(file + ".coarse")
          << std::setprecision(17) << coarse_mesh_signature() << '\n';
    }



    template <int dim>
    std::string
    SolidModel<dim>::coarse_mesh_signature() const
    {
      double moment = 0.;
      for (const auto &cell : triangulation.cell_iterators_on_level(0))
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int d = 0; d < dim; ++d)
            moment += (d + 1.) * (v + 1.) * cell->vertex(v)[d];
      std::ostringstream s;
      s << std::setprecision(12) << dim << "-D, " << triangulation.n_cells(0)
        << " coarse cells, vertex moment " << moment << " mm";
      return s.str();
    }



    template <int dim>
    void
    SolidModel<dim>::restore_cell_states(std::vector<VectorType> &vectors)
    {
      CellStates states(triangulation.n_active_cells());
      parallel::distributed::CellDataTransfer<dim, dim, CellStates>
        cell_transfer(triangulation, true);
      cell_transfer.deserialize(states);
      std::vector<std::vector<double>> crack(states.size());
      bool                             eroded = false, weights = false;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int         c    = cell->active_cell_index();
            const std::vector<double> &data = states[c];
            AssertThrow(data.size() >= 3 && data[0] == vectors.size(),
                        ExcMessage("the checkpoint's cell data do not match "
                                   "this model"));
            if (data[1] != 0.)
              {
                if (coupling.eroded.size() != triangulation.n_active_cells())
                  coupling.eroded.assign(triangulation.n_active_cells(), 0.);
                coupling.eroded[c] = 1.;
                eroded             = true;
              }
            if (data[2] >= 0.)
              {
                if (coupling.symmetry_weight.size() !=
                    triangulation.n_active_cells())
                  coupling.symmetry_weight.assign(
                    triangulation.n_active_cells(), 1.);
                coupling.symmetry_weight[c] = data[2];
                weights                     = true;
              }
            crack[c].assign(data.begin() + 3, data.end());
          }
      if (Utilities::MPI::logical_or(weights, comm))
        {
          if (coupling.symmetry_weight.size() != triangulation.n_active_cells())
            coupling.symmetry_weight.assign(triangulation.n_active_cells(), 1.);
          exchange_to_ghosts(triangulation, coupling.symmetry_weight);
        }
      if (Utilities::MPI::logical_or(eroded, comm))
        {
          if (coupling.eroded.size() != triangulation.n_active_cells())
            coupling.eroded.assign(triangulation.n_active_cells(), 0.);
          exchange_to_ghosts(triangulation, coupling.eroded);
        }
      if (crack_inserter)
        crack_inserter->restore_cell_states(crack);
    }



    template <int dim>
    void
    SolidModel<dim>::setup_model(const std::string       &checkpoint,
                                 std::vector<VectorType> *vectors)
    {
      geometry::create_mesh(parameters.geometry, triangulation);
      if (!checkpoint.empty())
        {
          std::string   saved;
          std::ifstream in(checkpoint + ".coarse");
          std::getline(in, saved);
          if (saved != coarse_mesh_signature())
            throw RunError(
              "the checkpoint " + checkpoint + " holds another mesh (" + saved +
              ") than its input builds (" + coarse_mesh_signature() +
              "): it cannot be resumed with this input");
          triangulation.load(checkpoint);
        }
      else
        triangulation.refine_global(parameters.global_refinements);
      if (checkpoint.empty() && !parameters.refined_plies.empty())
        {
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned() &&
                std::find(parameters.refined_plies.begin(),
                          parameters.refined_plies.end(),
                          cell->material_id()) !=
                  parameters.refined_plies.end())
              cell->set_refine_flag();
          triangulation.execute_coarsening_and_refinement();
        }

      space =
        std::make_unique<discretization::FESpace<dim>>(triangulation,
                                                       parameters.degree,
                                                       geometry::is_curved(
                                                         parameters.geometry));
      fe_failure_warned = false;
      bulk              = std::make_unique<BulkPlies<dim>>(parameters,
                                              triangulation,
                                              *space,
                                              hanging_constraints,
                                              coupling,
                                              thickness_scale(),
                                              comm);
      registry.setup(comm,
                     has_discrete_region(),
                     parameters.interlaminar.law,
                     parameters.discrete.open_cracked_faces,
                     parameters.interlaminar.interface);
      de_faces.reset();
      if (has_discrete_region())
        de_faces = std::make_unique<interface::DEFaceCoupling<dim>>(
          *space,
          hanging_constraints,
          parameters.discrete,
          parameters.interlaminar,
          parameters.degree,
          parameters.contact.opened_faces,
          thickness_scale(),
          coupling,
          registry);
      if (de_faces)
        de_faces->use_finite_kinematics(parameters.finite_kinematics());
      crack_inserter.reset();
      if (registry.crack_law())
        crack_inserter = std::make_unique<interface::CrackInserter<dim>>(
          triangulation,
          *space,
          bulk->material_history(),
          bulk->point_frames(),
          coupling,
          parameters.geometry.laminate.plies,
          parameters.discrete.track_cracks,
          thickness_scale(),
          registry);
      if (has_discrete_region())
        space->is_discrete =
          [this](const typename Triangulation<dim>::active_cell_iterator &c) {
            return parameters.discrete.contains(c->center(), c->material_id());
          };
      check_boundary_ids();
      setup_dofs();

      bulk->setup_models();

      if (!checkpoint.empty())
        {
          // In the order of save_checkpoint().
          parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
            space->dof_handler);
          std::vector<VectorType *> out;
          for (VectorType &v : *vectors)
            {
              initialize_vector(v);
              out.push_back(&v);
            }
          transfer.deserialize(out);
          for (VectorType &v : *vectors)
            v.update_ghost_values();
          bulk->finish_restart(triangulation);
          if (de_faces)
            de_faces->finish_restart(triangulation);
          restore_cell_states(*vectors);
        }
      else
        {
          bulk->setup_mesh_data();
          if (de_faces)
            de_faces->setup_faces();
        }
      setup_mass();
      setup_dirichlet_dofs();
      setup_dof_lists();
      setup_loads();
      ties =
        std::make_unique<contact::TiedSurfaces<dim>>(comm,
                                                     *space,
                                                     hanging_constraints,
                                                     parameters.contact,
                                                     parameters.discrete,
                                                     parameters.interlaminar,
                                                     parameters.degree,
                                                     thickness_scale(),
                                                     coupling,
                                                     registry,
                                                     dirichlet_dofs);
      ties->use_finite_kinematics(parameters.finite_kinematics());
      ties->setup();
      // The force terms in their order of evaluation.
      force_terms.clear();
      force_terms.push_back(bulk.get());
      if (de_faces)
        force_terms.push_back(de_faces.get());
      if (ties->active())
        force_terms.push_back(ties.get());
    }



    template <int dim>
    void
    SolidModel<dim>::setup_dofs()
    {
      space->distribute_dofs();
      hanging_constraints.clear();
      hanging_constraints.reinit(space->locally_relevant_dofs);
      DoFTools::make_hanging_node_constraints(space->dof_handler,
                                              hanging_constraints);
      hanging_constraints.close();
    }



    template <int dim>
    contact::ContactContext<dim>
    SolidModel<dim>::contact_context() const
    {
      contact::ContactContext<dim> context;
      context.comm                = comm;
      context.space               = space.get();
      context.hanging_constraints = &hanging_constraints;
      context.parameters          = &parameters.contact;
      context.materials           = &parameters.materials;
      context.degree              = parameters.degree;
      context.width               = parameters.geometry.width;
      context.n_plies             = parameters.geometry.laminate.plies.size();
      context.profiler            = &profiler;
      context.n_opened_faces      = [this]() { return n_opened_faces(); };
      context.opened_face_masks   = [this]() { return opened_face_masks(); };
      return context;
    }



    template <int dim>
    void
    SolidModel<dim>::initialize_vector(VectorType &v) const
    {
      v.reinit(space->locally_owned_dofs, space->locally_relevant_dofs, comm);
    }



    template <int dim>
    std::vector<std::pair<types::global_dof_index, unsigned int>>
    SolidModel<dim>::boundary_dofs(const types::boundary_id id) const
    {
      std::vector<std::pair<types::global_dof_index, unsigned int>> result;
      std::vector<types::global_dof_index>                          dofs;
      // Ghost cells too: a DG cell's DoFs on the face belong to it alone,
      // and the tangent's rows and columns of a ghost cell's Dirichlet DoF
      // (DE faces at the partition) must be constrained on this rank as on
      // its owner.
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                cell->face(f)->boundary_id() == id)
              {
                const auto &fe = cell->get_fe();
                dofs.resize(fe.n_dofs_per_cell());
                cell->get_dof_indices(dofs);
                const auto        &points = fe.get_unit_support_points();
                const unsigned int axis   = f / 2;
                const double       side   = f % 2;
                for (unsigned int i = 0; i < dofs.size(); ++i)
                  if (std::abs(points[i][axis] - side) < 1e-12)
                    result.emplace_back(dofs[i],
                                        fe.system_to_component_index(i).first);
              }
      std::sort(result.begin(), result.end());
      result.erase(std::unique(result.begin(), result.end()), result.end());
      return result;
    }



    template <int dim>
    void
    SolidModel<dim>::setup_mass()
    {
      initialize_vector(mass);
      hp::FEValues<dim>                    hp_values(space->mapping,
                                  space->fe,
                                  space->lumping_quadrature,
                                  update_values | update_JxW_values);
      Vector<double>                       local_mass;
      std::vector<types::global_dof_index> dofs;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            hp_values.reinit(cell);
            const auto        &values = hp_values.get_present_fe_values();
            const unsigned int n      = values.dofs_per_cell;
            const double       rho =
              parameters.materials[ply_of(cell).material].density;
            local_mass.reinit(n);
            // Gauss-Lobatto points coincide with the nodes: the mass matrix
            // integrated with them is diagonal.
            for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
              for (unsigned int i = 0; i < n; ++i)
                {
                  const double phi = values.shape_value(i, q);
                  local_mass(i) +=
                    rho * phi * phi * values.JxW(q) * thickness_scale();
                }
            dofs.resize(n);
            cell->get_dof_indices(dofs);
            hanging_constraints.distribute_local_to_global(local_mass,
                                                           dofs,
                                                           mass);
          }
      mass.compress(VectorOperation::add);
      // Constrained (hanging) DoFs get a unit mass so M^{-1} stays finite;
      // their acceleration is overwritten by the constraints.
      for (const auto i : space->locally_owned_dofs)
        if (hanging_constraints.is_constrained(i))
          mass(i) = 1.;
    }



    template <int dim>
    void
    SolidModel<dim>::check_boundary_ids() const
    {
      std::set<types::boundary_id> present;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              present.insert(face->boundary_id());
      present = Utilities::MPI::compute_set_union(present, comm);
      std::string ids;
      for (const auto id : present)
        ids += (ids.empty() ? "" : ", ") + std::to_string(id);
      const auto require = [&](const int          id,
                               const std::string &section,
                               const std::string &entry) {
        if (present.count(static_cast<types::boundary_id>(id)) == 0)
          throw InputError(section,
                           entry,
                           "no face has boundary id " + std::to_string(id) +
                             " (the mesh's boundary ids: " + ids + ")");
      };
      const std::string bc      = "Boundary conditions";
      const auto       &loading = parameters.loading;
      for (const auto id : loading.clamped)
        require(id, bc, "Clamped");
      for (const auto &s : loading.symmetry)
        require(s.first, bc, "Symmetry");
      for (const auto &p : loading.prescribed)
        require(p.boundary, bc, "Prescribed displacement");
      const auto &contact = parameters.contact;
      for (const auto id : contact.surfaces)
        require(id, "Contact", "Surfaces");
      for (const auto &pair : contact.tied)
        {
          require(pair.first, "Contact", "Tied surfaces");
          require(pair.second, "Contact", "Tied surfaces");
        }
      if (contact.impactor_radius > 0.)
        for (const auto id : contact.impactor_surfaces)
          require(id, "Contact/Impactor", "Surfaces");
    }



    template <int dim>
    void
    SolidModel<dim>::setup_dirichlet_dofs()
    {
      dirichlet_dofs.clear();
      reaction_dofs.clear();
      dirichlet_conflicts = DirichletConflicts();
      const auto &loading = parameters.loading;
      auto        mark    = [&](const types::boundary_id id,
                      const ComponentMask     &mask,
                      const int                prescribed_index,
                      const std::string       &entry,
                      const std::string       &where) {
        const unsigned int condition = add_condition(entry, where);
        for (const auto &dof : boundary_dofs(id))
          if (mask[dof.second])
            fix_dof(dof.first, prescribed_index, condition);
        reaction_dofs[id]; // a reaction entry for every Dirichlet boundary
      };
      const char *axis[3] = {"x", "y", "z"};
      for (unsigned int p = 0; p < loading.prescribed.size(); ++p)
        {
          ComponentMask mask(dim, false);
          mask.set(loading.prescribed[p].component, true);
          mark(loading.prescribed[p].boundary,
               mask,
               p,
               "Prescribed displacement",
               std::to_string(loading.prescribed[p].boundary) + ":" +
                 axis[loading.prescribed[p].component]);
        }
      for (const auto &s : loading.symmetry)
        {
          ComponentMask mask(dim, false);
          mask.set(s.second, true);
          mark(s.first,
               mask,
               -1,
               "Symmetry",
               std::to_string(s.first) + ":" + axis[s.second]);
        }
      for (const auto id : loading.clamped)
        mark(id, ComponentMask(dim, true), -1, "Clamped", std::to_string(id));
      mark_pinned_points();
      report_dirichlet_conflicts();

      // DoFs (owned, with component) on each boundary id with a Dirichlet
      // condition, for the reactions.
      for (auto &entry : reaction_dofs)
        for (const auto &dof : boundary_dofs(entry.first))
          if (space->locally_owned_dofs.is_element(dof.first) &&
              dirichlet_dofs.count(dof.first))
            entry.second.push_back(dof);
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::add_condition(const std::string &entry,
                                   const std::string &where)
    {
      dirichlet_conflicts.conditions.emplace_back(
        entry, entry + (where.empty() ? "" : " " + where));
      return dirichlet_conflicts.conditions.size() - 1;
    }



    template <int dim>
    void
    SolidModel<dim>::fix_dof(const types::global_dof_index dof,
                             const int                     prescribed_index,
                             const unsigned int            condition)
    {
      // A prescribed displacement of amplitude 0 is a zero condition.
      const auto value = [&](const int index) {
        return index >= 0 &&
                   parameters.loading.prescribed[index].amplitude != 0.
                 ? index
                 : -1;
      };
      const auto known = dirichlet_dofs.find(dof);
      if (known != dirichlet_dofs.end() &&
          value(known->second) != value(prescribed_index))
        {
          if (dirichlet_conflicts.count == 0)
            {
              const auto &c = dirichlet_conflicts.conditions;
              dirichlet_conflicts.first =
                c[dirichlet_conflicts.condition_of[dof]].second;
              dirichlet_conflicts.second       = c[condition].second;
              dirichlet_conflicts.second_entry = c[condition].first;
            }
          // Each conflict once over the ranks: at its owner.
          if (space->locally_owned_dofs.is_element(dof))
            ++dirichlet_conflicts.count;
          return;
        }
      dirichlet_dofs[dof]                   = prescribed_index;
      dirichlet_conflicts.condition_of[dof] = condition;
    }



    template <int dim>
    void
    SolidModel<dim>::report_dirichlet_conflicts()
    {
      const unsigned int n =
        Utilities::MPI::sum(dirichlet_conflicts.count, comm);
      const std::string first  = dirichlet_conflicts.first;
      const std::string second = dirichlet_conflicts.second;
      const std::string entry  = dirichlet_conflicts.second_entry;
      dirichlet_conflicts      = DirichletConflicts();
      if (n == 0)
        return;
      // The description of the lowest rank that found one.
      const unsigned int rank =
        Utilities::MPI::min(first.empty()
                              ? numbers::invalid_unsigned_int
                              : Utilities::MPI::this_mpi_process(comm),
                            comm);
      const std::string a = Utilities::MPI::broadcast(comm, first, rank);
      const std::string b = Utilities::MPI::broadcast(comm, second, rank);
      throw InputError("Boundary conditions",
                       Utilities::MPI::broadcast(comm, entry, rank),
                       "'" + b + "' and '" + a +
                         "' hold the same displacement component at " +
                         std::to_string(n) +
                         " node(s) with different values (mm): a node "
                         "takes one condition; keep the boundaries apart "
                         "or drop one of the two");
    }



    template <int dim>
    void
    SolidModel<dim>::mark_pinned_points()
    {
      const unsigned int pinned = add_condition("Pinned points", "");
      std::vector<types::global_dof_index> dofs;
      const auto near_cell = [](const auto &cell, const Point<dim> &p) {
        auto box = cell->bounding_box();
        box.extend(1e-9 * cell->diameter());
        return box.point_inside(p);
      };
      pinned_locations.clear();
      pinned_dofs.clear();
      for (const auto &pin : parameters.loading.pinned)
        {
          // The reactions are summed per distinct point.
          const auto        same  = std::find_if(pinned_locations.begin(),
                                         pinned_locations.end(),
                                         [&](const Point<dim> &p) {
                                           return p.distance(pin.first) == 0.;
                                         });
          const std::size_t point = same - pinned_locations.begin();
          if (same == pinned_locations.end())
            {
              pinned_locations.push_back(pin.first);
              pinned_dofs.emplace_back();
            }
          unsigned int found = 0;
          for (const auto &cell : space->dof_handler.active_cell_iterators())
            if (cell->is_locally_owned() && near_cell(cell, pin.first))
              {
                const auto &fe = cell->get_fe();
                dofs.resize(fe.n_dofs_per_cell());
                cell->get_dof_indices(dofs);
                const double tolerance = 1e-9 * cell->diameter();
                for (unsigned int i = 0; i < dofs.size(); ++i)
                  if (fe.system_to_component_index(i).first == pin.second &&
                      space->mapping[0]
                          .transform_unit_to_real_cell(
                            cell, fe.get_unit_support_points()[i])
                          .distance(pin.first) < tolerance)
                    {
                      fix_dof(dofs[i], -1, pinned);
                      if (space->locally_owned_dofs.is_element(dofs[i]))
                        pinned_dofs[point].emplace_back(dofs[i], pin.second);
                      ++found;
                    }
              }
          if (Utilities::MPI::sum(found, comm) == 0)
            {
              std::ostringstream where;
              where << pin.first;
              throw InputError("Boundary conditions",
                               "Pinned points",
                               "no mesh node lies at (" + where.str() + ")");
            }
        }
    }



    template <int dim>
    std::vector<double>
    SolidModel<dim>::prescribed_values(const double t) const
    {
      std::vector<double> values;
      for (const auto &p : parameters.loading.prescribed)
        values.push_back(p.amplitude *
                         p.history.value_continued(t, history_turn));
      return values;
    }



    template <int dim>
    void
    SolidModel<dim>::setup_dof_lists()
    {
      const IndexSet &owned = space->locally_owned_dofs;
      owned_dirichlet.clear();
      for (const auto &d : dirichlet_dofs)
        if (owned.is_element(d.first))
          owned_dirichlet.emplace_back(owned.index_within_set(d.first),
                                       d.second);
      dirichlet_flag.assign(owned.n_elements(), false);
      for (const auto &d : owned_dirichlet)
        dirichlet_flag[d.first] = true;
      // Hanging (dependent) DoFs carry no energy of their own.
      energy_weight.assign(owned.n_elements(), 1.);
      for (const auto &line : hanging_constraints.get_lines())
        if (owned.is_element(line.index))
          energy_weight[owned.index_within_set(line.index)] = 0.;
    }



    template <int dim>
    void
    SolidModel<dim>::make_constraints(const double               t,
                                      AffineConstraints<double> &constraints,
                                      const bool homogeneous) const
    {
      const std::vector<double> values = prescribed_values(t);
      constraints.clear();
      constraints.reinit(space->locally_relevant_dofs);
      DoFTools::make_hanging_node_constraints(space->dof_handler, constraints);
      for (const auto &d : dirichlet_dofs)
        if (!constraints.is_constrained(d.first))
          {
            constraints.add_line(d.first);
            constraints.set_inhomogeneity(
              d.first, (d.second >= 0 && !homogeneous) ? values[d.second] : 0.);
          }
      constraints.close();
    }



    template <int dim>
    void
    SolidModel<dim>::apply_dirichlet_values(const double t, VectorType &u) const
    {
      const std::vector<double> values = prescribed_values(t);
      for (const auto &d : owned_dirichlet)
        u.local_element(d.first) = d.second >= 0 ? values[d.second] : 0.;
    }



    template <int dim>
    void
    SolidModel<dim>::zero_dirichlet(VectorType &v) const
    {
      for (const auto &d : owned_dirichlet)
        v.local_element(d.first) = 0.;
    }



    template <int dim>
    void
    SolidModel<dim>::elastic_force(const VectorType &u, VectorType &f) const
    {
      elastic_operator(u, f, false);
    }



    template <int dim>
    void
    SolidModel<dim>::elastic_operator(
      const VectorType &u,
      VectorType       &f,
      const bool        penalty_only_inelastic_faces) const
    {
      f                     = 0.;
      const auto evaluation = discretization::Evaluation::elastic_operator(
        u, f, penalty_only_inelastic_faces);
      add_force_terms(evaluation, false);
      f.compress(VectorOperation::add);
    }



    template <int dim>
    MaterialUpdateStatistics
    SolidModel<dim>::internal_force(const VectorType &u, VectorType &f)
    {
      f = 0.;
      add_force_terms(discretization::Evaluation::residual(u, f), true);
      f.compress(VectorOperation::add);
      return bulk->statistics();
    }



    template <int dim>
    void
    SolidModel<dim>::tangent_action(const VectorType &u,
                                    const VectorType &du,
                                    VectorType       &f) const
    {
      f = 0.;
      const auto evaluation =
        discretization::Evaluation::tangent_action(u, du, f);
      add_force_terms(evaluation, false);
      f.compress(VectorOperation::add);
    }



    template <int dim>
    void
    SolidModel<dim>::assemble_stiffness(
      const VectorType                &u,
      const AffineConstraints<double> &constraints,
      TrilinosWrappers::SparseMatrix  &K) const
    {
      const auto timing = profiler.scope(Profiler::Phase::assembly);
      if (K.m() == 0)
        {
          // Rows: the relevant DoFs, and those of tied partner cells.
          IndexSet rows = space->locally_relevant_dofs;
          if (ties && ties->ghost_partitioner())
            {
              rows = space->locally_owned_dofs;
              rows.add_indices(ties->ghost_partitioner()->ghost_indices());
            }
          DynamicSparsityPattern dsp(rows);
          if (has_discrete_region())
            DoFTools::make_flux_sparsity_pattern(space->dof_handler,
                                                 dsp,
                                                 constraints,
                                                 false);
          else
            DoFTools::make_sparsity_pattern(space->dof_handler,
                                            dsp,
                                            constraints,
                                            false);
          if (ties)
            ties->add_sparsity(constraints, dsp);
          SparsityTools::distribute_sparsity_pattern(dsp,
                                                     space->locally_owned_dofs,
                                                     comm,
                                                     rows);
          K.reinit(space->locally_owned_dofs,
                   space->locally_owned_dofs,
                   dsp,
                   comm);
        }
      const auto start = std::chrono::steady_clock::now();
      K                = 0.;
      discretization::Evaluation evaluation =
        discretization::Evaluation::tangent(u, constraints, K);
      evaluation.formulation = run_formulation;
      // Each term timed on its own (the summary's assembly per cell and
      // per DE face).
      for (discretization::ForceTerm<dim> *term : force_terms)
        {
          const auto term_start = std::chrono::steady_clock::now();
          term->add(evaluation);
          const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                          term_start)
              .count();
          switch (term->phase())
            {
              case Profiler::Phase::bulk:
                assembly_time.bulk_seconds += seconds;
                break;
              case Profiler::Phase::faces:
                assembly_time.face_seconds += seconds;
                break;
              default:
                assembly_time.tie_seconds += seconds;
            }
        }
      K.compress(VectorOperation::add);
      ++assembly_time.assemblies;
      assembly_time.total_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
      assembly_time.cells = triangulation.n_locally_owned_active_cells();
      assembly_time.faces = de_faces ? de_faces->n_kernel_faces() : 0;
    }



    template <int dim>
    double
    SolidModel<dim>::dissipated_energy() const
    {
      const double interfaces = interface_statistics().dissipated_energy;
      if (!has_material_history())
        return interfaces;
      return bulk->dissipated_energy() + interfaces;
    }



    template <int dim>
    bool
    SolidModel<dim>::softening_started(
      const typename Triangulation<dim>::active_cell_iterator &cell) const
    {
      return bulk->softening_started(cell);
    }



    template <int dim>
    std::vector<typename SolidModel<dim>::FracturePoint>
    SolidModel<dim>::fracture_points() const
    {
      return bulk->fracture_points();
    }



    template <int dim>
    double
    SolidModel<dim>::process_zone_strain(VectorType &c,
                                         double     *strain_scale) const
    {
      return bulk->process_zone_strain(c, strain_scale);
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::flag_cells_at_failure(const double       threshold,
                                           const unsigned int levels)
    {
      return bulk->flag_cells_at_failure(threshold, levels);
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::fe_cells_at_failure() const
    {
      return bulk->fe_cells_at_failure();
    }



    template <int dim>
    CellFields
    SolidModel<dim>::cell_fields(const VectorType &u) const
    {
      return bulk->cell_fields(u);
    }



    template <int dim>
    CellFields
    SolidModel<dim>::cell_fields(
      const VectorType                                                  &u,
      const std::vector<typename DoFHandler<dim>::active_cell_iterator> &cells)
      const
    {
      return bulk->cell_fields(u, cells);
    }



    template <int dim>
    std::vector<typename DoFHandler<dim>::active_cell_iterator>
    SolidModel<dim>::probe_cells() const
    {
      std::vector<typename DoFHandler<dim>::active_cell_iterator> cells(
        probe_locations.size());
      for (unsigned int p = 0; p < probe_locations.size(); ++p)
        if (probe_locations[p].found)
          cells[p] = probe_locations[p].cell;
      return cells;
    }



    template <int dim>
    void
    SolidModel<dim>::use_reference_kernels(const bool reference)
    {
      bulk->use_reference_kernel(reference);
      if (de_faces)
        de_faces->use_reference_kernel(reference);
    }



    template <int dim>
    double
    SolidModel<dim>::kernel_bytes_per_face() const
    {
      return de_faces ? de_faces->kernel_bytes_per_face() : 0.;
    }



    template <int dim>
    void
    SolidModel<dim>::commit_material_state()
    {
      {
        const auto timing = profiler.scope(Profiler::Phase::commit);
        commit_states();
      }
      // Symmetry weights of the converged state for the next step.
      if (run_formulation.secant_face_symmetry &&
          coupling.trial_symmetry_weight.size() ==
            triangulation.n_active_cells())
        {
          coupling.symmetry_weight = coupling.trial_symmetry_weight;
          exchange_to_ghosts(triangulation, coupling.symmetry_weight);
        }
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::insert_cracks()
    {
      if (!crack_inserter || !has_material_history())
        return 0;
      const auto timing = profiler.scope(Profiler::Phase::crack_insertion);
      return crack_inserter->insert();
    }



    template <int dim>
    void
    SolidModel<dim>::commit_states()
    {
      registry.commit();
      bulk->commit();
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::update_held_branches(const double tolerance,
                                          const bool   log)
    {
      return registry.update_held_branches(tolerance, log);
    }



    template <int dim>
    void
    SolidModel<dim>::reset_material_state()
    {
      registry.reset();
      bulk->reset();
    }



    template <int dim>
    void
    SolidModel<dim>::refine_and_transfer(
      const std::vector<VectorType *> &vectors)
    {
      std::vector<VectorType *>     out(vectors);
      const std::vector<VectorType> ghosted =
        ghosted_copies({vectors.begin(), vectors.end()});
      std::vector<const VectorType *> in;
      for (const VectorType &v : ghosted)
        in.push_back(&v);
      parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
        space->dof_handler);
      triangulation.prepare_coarsening_and_refinement();
      transfer.prepare_for_coarsening_and_refinement(in);
      for (discretization::ForceTerm<dim> *term : force_terms)
        term->prepare_refinement(triangulation);
      // Records without a DE face coupling to move them are dropped.
      const bool drop_records =
        !de_faces && Utilities::MPI::logical_or(!registry.empty(), comm);
      triangulation.execute_coarsening_and_refinement();

      setup_dofs();
      for (VectorType *v : vectors)
        initialize_vector(*v);
      transfer.interpolate(out);
      for (VectorType *v : vectors)
        {
          hanging_constraints.distribute(*v);
          v->update_ghost_values();
        }
      if (crack_inserter)
        crack_inserter->clear();
      if (drop_records)
        registry.clear();
      // Bulk plies first: the face records need the new cells' geometry
      // and stiffness.
      for (discretization::ForceTerm<dim> *term : force_terms)
        term->finish_refinement(triangulation);
      setup_mass();
      setup_dirichlet_dofs();
      setup_dof_lists();
      setup_loads();
    }



    template <int dim>
    std::vector<double>
    SolidModel<dim>::cracked_area_by_ply() const
    {
      std::vector<double> area(parameters.geometry.laminate.plies.size(), 0.);
      for (const auto &p : fracture_points())
        if (p.cracked)
          area[p.ply] += p.area;
      Utilities::MPI::sum(area, comm, area);
      return area;
    }



    template <int dim>
    std::string
    SolidModel<dim>::fe_failure_warning(const double t) const
    {
      if (fe_failure_warned)
        return "";
      const unsigned int n = fe_cells_at_failure();
      if (n == 0)
        return "";
      fe_failure_warned = true;
      std::ostringstream s;
      s << "Warning: " << n
        << " cell(s) of the FE region reached the failure criterion at t = "
        << t
        << " s; FE cells cannot crack or delaminate, so the DE region is too "
           "small: enlarge Discrete elements/Box min and Box max (or list "
           "more Plies)";
      return s.str();
    }



    template <int dim>
    bool
    SolidModel<dim>::refine_ahead_of_cracks(
      const unsigned int               step,
      const std::vector<VectorType *> &vectors)
    {
      const SolverParameters &prm = parameters.solver;
      if (!(prm.refinement_threshold > 0.) ||
          step % prm.refinement_interval != 0)
        return false;
      const auto timing = profiler.scope(Profiler::Phase::refinement);
      if (flag_cells_at_failure(prm.refinement_threshold,
                                prm.refinement_levels) == 0)
        return false;
      refine_and_transfer(vectors);
      return true;
    }



    template <int dim>
    void
    SolidModel<dim>::setup_loads()
    {
      external_loads.setup(parameters.loading,
                           *space,
                           hanging_constraints,
                           thickness_scale(),
                           comm);
      setup_probes();
    }



    template <int dim>
    void
    SolidModel<dim>::setup_probes()
    {
      // Probe locations.
      probe_locations.clear();
      for (const Point<dim> &p : parameters.probes)
        {
          ProbeLocation location;
          try
            {
              // One mapping (the collection's are alike): the hp variant
              // asks artificial cells for their element, which only owned
              // and ghost cells know (a Debug assertion on 2 ranks).
              const auto found =
                GridTools::find_active_cell_around_point(space->mapping[0],
                                                         space->dof_handler,
                                                         p);
              if (found.first.state() == IteratorState::valid &&
                  found.first->is_locally_owned())
                {
                  location.found      = true;
                  location.cell       = found.first;
                  location.unit_point = found.second;
                }
            }
          catch (...)
            {}
          // Exactly one rank evaluates each probe.
          const unsigned int my_rank = Utilities::MPI::this_mpi_process(comm);
          const unsigned int owner   = Utilities::MPI::min(
            location.found ? my_rank : numbers::invalid_unsigned_int, comm);
          if (owner == numbers::invalid_unsigned_int)
            throw InputError("Output",
                             "Probe points",
                             "a probe point lies outside the mesh");
          location.found = (owner == my_rank);
          probe_locations.push_back(location);
        }
    }



    template <int dim>
    void
    SolidModel<dim>::external_force(const double t, VectorType &f)
    {
      f = 0.;
      external_loads.add(discretization::Evaluation::external_force(t, f));
      remove_loads_of_eroded_cells(f);
    }



    template <int dim>
    void
    SolidModel<dim>::remove_loads_of_eroded_cells(VectorType &f) const
    {
      if (coupling.eroded.empty())
        return;
      // A DE cell's DoFs are its own: the loads on an eroded one go with
      // it (an FE cell shares its nodes with cells that still carry them).
      std::vector<types::global_dof_index> dofs;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() &&
            coupling.is_eroded(cell->active_cell_index()) &&
            cell->get_fe().n_dofs_per_vertex() == 0)
          {
            dofs.resize(cell->get_fe().n_dofs_per_cell());
            cell->get_dof_indices(dofs);
            for (const auto d : dofs)
              f(d) = 0.;
          }
    }



    template <int dim>
    Tensor<1, dim>
    SolidModel<dim>::applied_load(const double t) const
    {
      return external_loads.total(t);
    }



    template <int dim>
    std::map<types::boundary_id, Tensor<1, dim>>
    SolidModel<dim>::reactions(const VectorType &residual) const
    {
      std::map<types::boundary_id, Tensor<1, dim>> result;
      for (const auto &entry : reaction_dofs)
        {
          Tensor<1, dim> sum;
          for (const auto &dof : entry.second)
            sum[dof.second] += residual(dof.first);
          for (unsigned int d = 0; d < dim; ++d)
            sum[d] = Utilities::MPI::sum(sum[d], comm);
          result[entry.first] = sum;
        }
      return result;
    }



    template <int dim>
    std::vector<Tensor<1, dim>>
    SolidModel<dim>::pinned_reactions(const VectorType &residual) const
    {
      std::vector<Tensor<1, dim>> result(pinned_dofs.size());
      for (unsigned int p = 0; p < pinned_dofs.size(); ++p)
        {
          // A DoF is listed once per cell around the point: count it once.
          std::set<std::pair<types::global_dof_index, unsigned int>> unique(
            pinned_dofs[p].begin(), pinned_dofs[p].end());
          for (const auto &dof : unique)
            result[p][dof.second] += residual(dof.first);
          for (unsigned int d = 0; d < dim; ++d)
            result[p][d] = Utilities::MPI::sum(result[p][d], comm);
        }
      return result;
    }



    template <int dim>
    std::vector<Tensor<1, dim>>
    SolidModel<dim>::probe_values(const VectorType &u) const
    {
      std::vector<Tensor<1, dim>> result(probe_locations.size());
      for (unsigned int p = 0; p < probe_locations.size(); ++p)
        {
          Tensor<1, dim> value;
          if (probe_locations[p].found)
            {
              const auto           &cell = probe_locations[p].cell;
              const Quadrature<dim> point(probe_locations[p].unit_point);
              FEValues<dim>         fv(space->mapping[0],
                               cell->get_fe(),
                               point,
                               update_values);
              fv.reinit(cell);
              std::vector<Vector<double>> values(1, Vector<double>(dim));
              fv.get_function_values(u, values);
              for (unsigned int d = 0; d < dim; ++d)
                value[d] = values[0][d];
            }
          for (unsigned int d = 0; d < dim; ++d)
            result[p][d] = Utilities::MPI::sum(value[d], comm);
        }
      return result;
    }



    template <int dim>
    double
    SolidModel<dim>::max_eigenvalue_estimate(const unsigned int n) const
    {
      return solver::max_eigenvalue_estimate(*this, n);
    }



    template <int dim>
    double
    SolidModel<dim>::process_zone_opening(const VectorType &u,
                                          VectorType       &c,
                                          double *softening_range) const
    {
      c           = 0.;
      double area = 0., range = 0.;
      if (softening_range)
        *softening_range = 0.;
      if (!has_discrete_region() || !registry.interlaminar_law())
        return 0.;
      if (de_faces)
        de_faces->add_process_zone_opening(u, c, area, range);
      if (ties)
        ties->add_process_zone_opening(u, c, area, range);
      c.compress(VectorOperation::add);
      area  = Utilities::MPI::sum(area, comm);
      range = Utilities::MPI::sum(range, comm);
      if (area > 0.)
        {
          c /= area;
          if (softening_range)
            *softening_range = range / area;
        }
      return area;
    }



    template <int dim>
    std::vector<typename SolidModel<dim>::InterfacePoint>
    SolidModel<dim>::interface_points() const
    {
      std::vector<InterfacePoint> points;
      for (const auto &face : registry)
        for (unsigned int q = 0; q < face.second.committed.size(); ++q)
          points.push_back({face.second.location[q],
                            face.second.normal[q],
                            face.second.area[q],
                            face.first.first,
                            face.first.second,
                            face.second.crack,
                            face.second.committed[q]});
      return points;
    }



    template <int dim>
    std::vector<typename SolidModel<dim>::InterfaceArea>
    SolidModel<dim>::interface_areas_by_ply_pair() const
    {
      // Per pair (a, b) of plies: points, delaminated and damaged area.
      const unsigned int  n = parameters.geometry.laminate.plies.size();
      std::vector<double> sums(3 * n * n, 0.);
      std::vector<typename Triangulation<dim>::active_cell_iterator> cells(
        triangulation.n_active_cells());
      for (const auto &cell : triangulation.active_cell_iterators())
        cells[cell->active_cell_index()] = cell;
      for (const InterfacePoint &p : interface_points())
        // Opened crack faces are inside plies; tied faces lie on the
        // boundary.
        if (!p.crack && !cells[p.cell]->at_boundary(p.face))
          {
            const auto        &cell = cells[p.cell];
            const unsigned int a    = cell->material_id();
            const unsigned int b    = cell->neighbor(p.face)->material_id();
            const unsigned int pair = n * std::min(a, b) + std::max(a, b);
            sums[3 * pair] += 1.;
            if (p.state.status == interface::InterfaceStatus::failed)
              sums[3 * pair + 1] += p.area;
            else if (p.state.status == interface::InterfaceStatus::softening)
              sums[3 * pair + 2] += p.area;
          }
      Utilities::MPI::sum(sums, comm, sums);
      std::vector<InterfaceArea> areas;
      for (unsigned int pair = 0; pair < n * n; ++pair)
        if (sums[3 * pair] > 0.)
          areas.push_back(
            {pair / n, pair % n, sums[3 * pair + 1], sums[3 * pair + 2]});
      return areas;
    }



    template <int dim>
    interface::InterfaceStatistics
    SolidModel<dim>::interface_statistics() const {
      return registry.statistics();
    }



    template <int dim>
    void
    SolidModel<dim>::continue_histories_after(const double t_turn)
    {
      history_turn = t_turn;
      external_loads.continue_histories_after(t_turn);
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::interface_contact_changes() const
    {
      return registry.contact_changes();
    }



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
    std::vector<unsigned int>
    SolidModel<dim>::opened_face_masks() const
    {
      return registry.opened_face_masks(triangulation, space->dof_handler);
    }



    template <int dim>
    std::uint64_t
    SolidModel<dim>::n_opened_faces() const
    {
      return registry.n_opened_faces();
    }



    template <int dim>
    void
    SolidModel<dim>::add_force_terms(
      const discretization::Evaluation &evaluation,
      const bool                        timed) const
    {
      discretization::Evaluation stamped = evaluation;
      stamped.formulation                = run_formulation;
      for (discretization::ForceTerm<dim> *term : force_terms)
        if (timed)
          {
            const auto timing = profiler.scope(term->phase());
            term->add(stamped);
          }
        else
          term->add(stamped);
    }



    template class SolidModel<2>;
    template class SolidModel<3>;
  } // namespace solver
} // namespace plyfrac
