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
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/hp/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      /// Global 3-D stiffness reduced to the model's dimension as a tensor.
      template <int dim>
      SymmetricTensor<4, dim>
      to_tensor(const material::Matrix6        &C,
                const material::PlaneAssumption assumption)
      {
        if (dim == 2)
          return material::tensor_from_voigt<dim>(
            material::reduce_to_plane(C, assumption));
        return material::tensor_from_voigt<dim>(C);
      }

      /// sqrt(2/3 e:e) of a Voigt strain with engineering shear.
      double
      equivalent_strain(const material::Vector6 &e)
      {
        double s = 0.;
        for (unsigned int k = 0; k < 3; ++k)
          s += e[k] * e[k] + 0.5 * e[k + 3] * e[k + 3];
        return std::sqrt(2. / 3. * s);
      }

      Eigen::Matrix3d
      to_eigen(const Tensor<2, 3> &R)
      {
        Eigen::Matrix3d m;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            m(i, j) = R[i][j];
        return m;
      }
    } // namespace

    /**
     * Cell by cell, the mean over the cell of (C - D) eps(phi_j) at its
     * plastic points (CellCouplingData::tangent_correction), summed in the
     * tangent loops that evaluate D anyway.
     */
    template <int dim>
    struct SolidModel<dim>::TangentCorrectionSum
    {
      std::vector<SymmetricTensor<2, dim>> sum;
      double                               volume  = 0.;
      bool                                 plastic = false;
      unsigned int                         cell    = 0;

      void
      start(const unsigned int n)
      {
        sum.assign(n, SymmetricTensor<2, dim>());
        volume  = 0.;
        plastic = false;
      }

      void
      add(const unsigned int                          active_cell,
          const double                                JxW,
          const std::vector<SymmetricTensor<2, dim>> &sym_grad,
          const SymmetricTensor<4, dim>              *C_minus_D)
      {
        cell = active_cell;
        volume += JxW;
        if (!C_minus_D)
          return;
        plastic = true;
        for (unsigned int j = 0; j < sum.size(); ++j)
          sum[j] += ((*C_minus_D) * sym_grad[j]) * JxW;
      }

      void
      finish(std::vector<std::vector<SymmetricTensor<2, dim>>> &store)
      {
        if (!plastic)
          return;
        for (auto &x : sum)
          x /= volume;
        store[cell] = sum;
      }
    };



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
      geometry::create_mesh(parameters.geometry, triangulation);
      triangulation.refine_global(parameters.global_refinements);
      if (!parameters.refined_plies.empty())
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
      crack_inserter.reset();
      if (registry.crack_law())
        crack_inserter = std::make_unique<interface::CrackInserter<dim>>(
          triangulation,
          *space,
          history,
          point_rotation,
          coupling,
          parameters.geometry.laminate.plies,
          parameters.discrete.track_cracks,
          registry);
      if (has_discrete_region())
        space->is_discrete =
          [this](const typename Triangulation<dim>::active_cell_iterator &c) {
            return parameters.discrete.contains(c->center(), c->material_id());
          };
      setup_dofs();

      models.clear();
      inelastic.clear();
      for (const auto &m : parameters.materials)
        {
          models.push_back(m.create_model());
          inelastic.push_back(models.back()->inelastic());
        }
      coupling.inelastic_ply.clear();
      for (const auto &ply : parameters.geometry.laminate.plies)
        coupling.inelastic_ply.push_back(inelastic[ply.material]);
      const bool any_history =
        std::find(inelastic.begin(), inelastic.end(), true) != inelastic.end();
      if (any_history)
        history.reinit(triangulation.n_active_cells(), space->quadrature[0]);

      setup_material_data();
      setup_cell_sizes();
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
      ties->setup();
      // The terms beyond the bulk plies, in their order of evaluation.
      force_terms.clear();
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
    std::vector<unsigned int>
    SolidModel<dim>::failure_modes(const unsigned int material) const
    {
      // The model's softening modes (material::MaterialModel::
      // failure_modes()): Rankine has one (principal stress), Hoffman the
      // five ply modes (material::FailureMode 1..5), a linear elastic
      // material none.
      std::vector<unsigned int> modes;
      for (const material::FailureMode mode : models[material]->failure_modes())
        modes.push_back(static_cast<unsigned int>(mode));
      return modes;
    }



    template <int dim>
    void
    SolidModel<dim>::setup_cell_sizes()
    {
      // Crack band (Bazant-Oh): the cell's size, measure^(1/dim), shared by
      // the degree's points along each direction.
      cell_size.assign(triangulation.n_active_cells(), 0.);
      std::vector<bool> too_large(parameters.materials.size() * 8, false);
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const double h =
              std::pow(cell->measure(), 1. / dim) / parameters.degree;
            cell_size[cell->active_cell_index()] = h;
            // The widest band the cell can give a crack: its extent along
            // the worst normal, the diameter (shared by the degree's
            // points), the quantity the band width of point_stress()
            // never exceeds.
            const double       widest   = cell->diameter() / parameters.degree;
            const unsigned int material = ply_of(cell).material;
            if (inelastic[material])
              for (const unsigned int mode : failure_modes(material))
                if (models[material]->cell_too_large(
                      widest, static_cast<material::FailureMode>(mode)))
                  too_large[material * 8 + mode] = true;
          }
      warnings.clear();
      for (unsigned int m = 0; m < parameters.materials.size(); ++m)
        for (const unsigned int mode : failure_modes(m))
          {
            const auto f = static_cast<material::FailureMode>(mode);
            if (Utilities::MPI::logical_or(
                  static_cast<bool>(too_large[m * 8 + mode]), comm))
              warnings.push_back(
                "Warning: cells of material '" + parameters.materials[m].name +
                "' are larger than " +
                std::to_string(models[m]->max_characteristic_length(f)) +
                " mm (cell diameter / degree), the widest crack band that " +
                material::failure_mode_name(f) +
                " softening can regularise (2 E G / f^2 of the mode; a smeared "
                "crack takes the smaller of its opening and sliding bounds): "
                "it snaps back at the material point; refine the mesh there");
          }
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
    void
    SolidModel<dim>::setup_material_data()
    {
      ply_stiffness.clear();
      for (const auto &m : parameters.materials)
        ply_stiffness.push_back(m.elastic.stiffness());

      n_q_points = space->quadrature[0].size();
      point_stiffness.resize(triangulation.n_active_cells() * n_q_points);
      point_frame.resize(triangulation.n_active_cells() * n_q_points);
      point_rotation.assign(has_material_history()
                              ? triangulation.n_active_cells() * n_q_points
                              : 0,
                            material::PointFrame());
      hp::FEValues<dim> hp_values(space->mapping,
                                  space->fe,
                                  space->quadrature,
                                  update_quadrature_points);
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            hp_values.reinit(cell);
            const auto          &values = hp_values.get_present_fe_values();
            const geometry::Ply &ply    = ply_of(cell);
            const unsigned int   base = cell->active_cell_index() * n_q_points;
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                const Tensor<2, 3> R =
                  geometry::material_frame(parameters.geometry,
                                           ply,
                                           values.quadrature_point(q));
                point_frame[base + q] = R;
                if (has_material_history())
                  point_rotation[base + q] = material::PointFrame(to_eigen(R));
                point_stiffness[base + q] =
                  to_tensor<dim>(material::rotate_stiffness_to_global(
                                   ply_stiffness[ply.material], to_eigen(R)),
                                 parameters.assumption);
              }
          }

      // Stiffness at the cell centres (owned and ghost cells), for the
      // interior-penalty face terms and the tied faces.
      const bool face_terms =
        has_discrete_region() || !parameters.contact.tied.empty();
      coupling.stiffness.assign(face_terms ? triangulation.n_active_cells() : 0,
                                SymmetricTensor<4, dim>());
      if (face_terms)
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned() || cell->is_ghost())
            {
              const geometry::Ply &ply = ply_of(cell);
              const Tensor<2, 3>   R =
                geometry::material_frame(parameters.geometry,
                                         ply,
                                         cell->center());
              coupling.stiffness[cell->active_cell_index()] =
                to_tensor<dim>(material::rotate_stiffness_to_global(
                                 ply_stiffness[ply.material], to_eigen(R)),
                               parameters.assumption);
            }
    }



    template <int dim>
    std::vector<std::pair<types::global_dof_index, unsigned int>>
    SolidModel<dim>::boundary_dofs(const types::boundary_id id) const
    {
      std::vector<std::pair<types::global_dof_index, unsigned int>> result;
      std::vector<types::global_dof_index>                          dofs;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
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
    SolidModel<dim>::setup_dirichlet_dofs()
    {
      dirichlet_dofs.clear();
      reaction_dofs.clear();
      const auto &loading = parameters.loading;
      auto        mark    = [&](const types::boundary_id id,
                      const ComponentMask     &mask,
                      const int                prescribed_index) {
        for (const auto &dof : boundary_dofs(id))
          if (mask[dof.second])
            dirichlet_dofs[dof.first] = prescribed_index;
        reaction_dofs[id]; // a reaction entry for every Dirichlet boundary
      };
      for (unsigned int p = 0; p < loading.prescribed.size(); ++p)
        {
          ComponentMask mask(dim, false);
          mask.set(loading.prescribed[p].component, true);
          mark(loading.prescribed[p].boundary, mask, p);
        }
      for (const auto &s : loading.symmetry)
        {
          ComponentMask mask(dim, false);
          mask.set(s.second, true);
          mark(s.first, mask, -1);
        }
      for (const auto id : loading.clamped)
        mark(id, ComponentMask(dim, true), -1);
      mark_pinned_points();

      // DoFs (owned, with component) on each boundary id with a Dirichlet
      // condition, for the reactions.
      for (auto &entry : reaction_dofs)
        for (const auto &dof : boundary_dofs(entry.first))
          if (space->locally_owned_dofs.is_element(dof.first) &&
              dirichlet_dofs.count(dof.first))
            entry.second.push_back(dof);
    }



    template <int dim>
    void
    SolidModel<dim>::mark_pinned_points()
    {
      std::vector<types::global_dof_index> dofs;
      const auto near_cell = [](const auto &cell, const Point<dim> &p) {
        auto box = cell->bounding_box();
        box.extend(1e-9 * cell->diameter());
        return box.point_inside(p);
      };
      for (const auto &pin : parameters.loading.pinned)
        {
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
                      dirichlet_dofs[dofs[i]] = -1;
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
        values.push_back(p.amplitude * p.history.value(t));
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
    material::MaterialResponse
    SolidModel<dim>::point_stress(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const unsigned int                                    material_index,
      const unsigned int                                    q,
      const SymmetricTensor<2, dim>                        &strain,
      material::MaterialState                              &new_state,
      SymmetricTensor<2, dim>                              &stress,
      SymmetricTensor<4, dim>                              *tangent) const
    {
      const unsigned int cell_index = cell->active_cell_index();
      const unsigned int k          = cell_index * n_q_points + q;
      if (!inelastic[material_index])
        {
          stress = point_stiffness[k] * strain;
          if (tangent)
            *tangent = point_stiffness[k];
          return material::MaterialResponse();
        }
      const material::MaterialState &old_state =
        history.committed_state(cell_index, q);
      const auto evaluate = [&](const material::MaterialState &base,
                                const double                   h,
                                const Eigen::Vector3d         *n) {
        return material::evaluate_material_point<dim>(
          *models[material_index],
          parameters.materials[material_index].crack_direction,
          point_rotation[k],
          parameters.assumption,
          strain,
          base,
          new_state,
          h,
          tangent != nullptr,
          n);
      };
      // The band width (and crack normal) of the last iterate, if softening
      // began there: kept for the following iterates of the step so that h
      // and n do not depend on the strain and D_ct stays the exact
      // derivative.
      const material::MaterialState &trial = history.trial_state(cell_index, q);
      const double                   frozen = trial.band_width;
      const bool frozen_normal = old_state.failure_mode == 0 && frozen > 0. &&
                                 trial.failure_mode != 0 &&
                                 models[material_index]->places_cracks();
      const Eigen::Vector3d frozen_n = trial.crack_normal;
      const double          h = old_state.band_width > 0. ? old_state.band_width
                                : frozen > 0.             ? frozen
                                              : cell_size[cell_index];
      // An intact point of a cell that a neighbour's crack crosses: the
      // crack runs on when the traction on its plane reaches the crack's
      // strength (or the criterion fails); the material reads the plane's
      // normal from the state (SmearedCrackMaterial::onset_index()).
      material::MaterialState running_base = old_state;
      Eigen::Vector3d         running_normal;
      bool                    running = false;
      if (!frozen_normal && old_state.failure_mode == 0 &&
          embeds_cracks(material_index))
        {
          const discretization::CrackPlane<dim> plane =
            embedded_crack_plane(cell, q, nullptr, false);
          if (plane.valid)
            {
              Eigen::Vector3d m = Eigen::Vector3d::Zero();
              for (unsigned int d = 0; d < dim; ++d)
                m[d] = plane.normal[d];
              running_normal            = point_rotation[k].R.transpose() * m;
              running_base.crack_normal = running_normal;
              running                   = true;
            }
        }
      // embedded_base := old_state with the kinematics of a crack of
      // new_state's normal embedded in the cell; false if that normal
      // leaves the model plane.
      material::MaterialState embedded_base;
      Eigen::Vector3d         plane_normal = Eigen::Vector3d::Zero();
      const auto              embed_crack  = [&]() {
        const Eigen::Vector3d n = point_rotation[k].R * new_state.crack_normal;
        Tensor<1, dim>        n_model;
        for (unsigned int d = 0; d < dim; ++d)
          n_model[d] = n[d];
        if (n_model.norm() < 0.5)
          return false;
        n_model /= n_model.norm();
        discretization::CrackPlane<dim> plane =
          embedded_crack_plane(cell, q, &n_model, true);
        if (plane.valid &&
            !discretization::plane_crosses_cell<dim>(cell, plane))
          plane.valid = false;
        // The positive side is the one the crack normal points to.
        if (plane.normal * n_model < 0.)
          plane.normal *= -1.;
        const unsigned int fe_index = cell->active_fe_index();
        const discretization::EmbeddedCrackKinematics<dim> kinematics =
          plane.valid ? discretization::embedded_crack_kinematics<dim>(
                          space->mapping[fe_index],
                          space->quadrature[fe_index],
                          cell,
                          plane)
                                    : discretization::EmbeddedCrackKinematics<dim>();
        if (kinematics.band_width == 0.)
          {
            // Crack tracking: a cell next to a crack that does not run
            // into it (or that a plane only grazes) stays elastic.
            const double index      = new_state.failure_index;
            new_state               = old_state;
            new_state.failure_index = index;
            stress                  = point_stiffness[k] * strain;
            if (tangent)
              *tangent = point_stiffness[k];
            return true;
          }
        Eigen::Vector3d b = Eigen::Vector3d::Zero(), x = b, m = b;
        for (unsigned int d = 0; d < dim; ++d)
          {
            b[d] = kinematics.strain_direction[q][d];
            x[d] = plane.point[d];
            m[d] = plane.normal[d];
          }
        // The crack is the plane's: a crack that runs on keeps its normal.
        plane_normal  = point_rotation[k].R.transpose() * m;
        embedded_base = running_base;
        embedded_base.crack_strain_direction =
          point_rotation[k].R.transpose() * b;
        embedded_base.crack_point = x;
        embedded_base.band_width  = kinematics.band_width;
        return true;
      };
      // An embedded crack of the last iterate keeps its kinematics too.
      const bool frozen_embedding =
        frozen_normal && trial.crack_strain_direction.squaredNorm() > 0.;
      if (frozen_embedding)
        {
          embedded_base                        = old_state;
          embedded_base.crack_strain_direction = trial.crack_strain_direction;
          embedded_base.crack_point            = trial.crack_point;
        }
      material::PointResponse<dim> r =
        evaluate(frozen_embedding ? embedded_base : running_base,
                 h,
                 frozen_normal ? &frozen_n
                 : running     ? &running_normal
                               : nullptr);
      if (old_state.failure_mode == 0 && new_state.failure_mode != 0 &&
          frozen > 0.)
        new_state.band_width = frozen;
      else if (old_state.failure_mode == 0 && new_state.failure_mode != 0 &&
               embeds_cracks(material_index) && embed_crack())
        {
          if (new_state.failure_mode == 0)
            return material::MaterialResponse();
          // Onset of an embedded crack (doc/theory/material.md, section 8).
          r = evaluate(embedded_base, embedded_base.band_width, &plane_normal);
          new_state.band_width = embedded_base.band_width;
        }
      else if (old_state.failure_mode == 0 && new_state.failure_mode != 0)
        {
          // Onset of softening: the band is as wide as the cell along the
          // crack normal (in 2-D its in-plane part; a normal out of the
          // plane keeps measure^(1/dim)).
          const Eigen::Vector3d n_ply = new_state.crack_normal;
          const Eigen::Vector3d n     = point_rotation[k].R * n_ply;
          Tensor<1, dim>        n_model;
          for (unsigned int d = 0; d < dim; ++d)
            n_model[d] = n[d];
          double width = h;
          if (n_model.norm() > 0.5)
            {
              n_model /= n_model.norm();
              // The seed's band is the cell's share of one point row
              // (extent / degree); a smeared crack opens in every point of
              // the cell it crosses, so its band is the whole extent.
              width =
                discretization::cell_extent<dim>(cell, n_model) /
                (models[material_index]->places_cracks() ? 1.
                                                         : parameters.degree);
            }
          if (std::abs(width - h) > 1e-12 * h)
            r = evaluate(old_state,
                         width,
                         models[material_index]->places_cracks() ? &n_ply
                                                                 : nullptr);
          new_state.band_width = width;
        }
      // An intact point keeps no crack data.
      if (new_state.failure_mode == 0)
        {
          new_state.crack_normal           = old_state.crack_normal;
          new_state.crack_strain_direction = old_state.crack_strain_direction;
          new_state.crack_point            = old_state.crack_point;
        }
      stress = r.stress;
      if (tangent)
        *tangent = r.tangent;
      return r.material;
    }



    template <int dim>
    bool
    SolidModel<dim>::embeds_cracks(const unsigned int material_index) const
    {
      return parameters.degree == 1 && models[material_index]->places_cracks();
    }



    template <int dim>
    bool
    SolidModel<dim>::state_crack_plane(
      const material::MaterialState   &state,
      const unsigned int               k,
      discretization::CrackPlane<dim> &plane) const
    {
      if (state.failure_mode == 0 ||
          state.crack_strain_direction.squaredNorm() == 0.)
        return false;
      const Eigen::Vector3d n = point_rotation[k].R * state.crack_normal;
      Tensor<1, dim>        normal;
      for (unsigned int d = 0; d < dim; ++d)
        {
          normal[d]      = n[d];
          plane.point[d] = state.crack_point[d];
        }
      if (normal.norm() < 0.5)
        return false;
      plane.normal = normal / normal.norm();
      plane.valid  = true;
      return true;
    }



    template <int dim>
    discretization::CrackPlane<dim>
    SolidModel<dim>::embedded_crack_plane(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const unsigned int                                    q,
      const Tensor<1, dim>                                 *normal,
      const bool                                            new_cracks) const
    {
      // Planes within 30 degrees of the crack's own normal continue it
      // (with their normal); one of another normal only blocks it.
      const auto parallel = [&](const discretization::CrackPlane<dim> &p) {
        return !normal || std::abs(p.normal * *normal) > std::cos(M_PI / 6.);
      };
      // Calls stop(plane) for the crack planes of the converged and trial
      // states of @p other (owned, of an inelastic ply with the fibres of
      // the cell's: cracks do not run into a ply of another angle) until
      // it returns true; whether it did.
      const double angle                = ply_of(cell).angle;
      const auto   for_each_crack_plane = [&](const auto &other,
                                            const auto &stop) {
        if (!other->is_locally_owned() || !inelastic[ply_of(other).material] ||
            ply_of(other).angle != angle)
          return false;
        const unsigned int              n = other->active_cell_index();
        discretization::CrackPlane<dim> p;
        for (unsigned int k = 0; k < n_q_points; ++k)
          for (const material::MaterialState *state :
               {&history.committed_state(n, k), &history.trial_state(n, k)})
            if (state_crack_plane(*state, n * n_q_points + k, p) && stop(p))
              return true;
        return false;
      };
      discretization::CrackPlane<dim> plane;
      const unsigned int              c = cell->active_cell_index();
      for (unsigned int p = 0; p < n_q_points; ++p)
        if (state_crack_plane(history.committed_state(c, p),
                              c * n_q_points + p,
                              plane) ||
            (p != q && state_crack_plane(history.trial_state(c, p),
                                         c * n_q_points + p,
                                         plane)))
          {
            // One crack per cell.
            if (!parallel(plane))
              plane.valid = false;
            return plane;
          }
      bool next_to_crack = false;
      for (const unsigned int f : cell->face_indices())
        if (!cell->at_boundary(f) && !cell->neighbor(f)->has_children() &&
            for_each_crack_plane(cell->neighbor(f), [&](const auto &p) {
              next_to_crack = true;
              plane         = p;
              return parallel(p) &&
                     discretization::plane_crosses_cell<dim>(cell, p);
            }))
          return plane;
      if (next_to_crack || !new_cracks)
        return discretization::CrackPlane<dim>();
      // A new crack: onto the plane of a parallel crack that
      // crosses the cell, and none within two cell extents of one (cracks
      // that would grow side by side and bridge).
      const double extent = discretization::cell_extent<dim>(cell, *normal);
      for (const auto &other : space->dof_handler.active_cell_iterators())
        if (other->is_locally_owned() && other != cell &&
            for_each_crack_plane(other, [&](const auto &p) {
              if (!parallel(p))
                return false;
              plane = p;
              return discretization::plane_crosses_cell<dim>(cell, p) ||
                     std::abs((cell->center() - p.point) * p.normal) <
                       2. * extent;
            }))
          return discretization::plane_crosses_cell<dim>(cell, plane)
                   ? plane
                   : discretization::CrackPlane<dim>();
      return discretization::own_crack_plane<dim>(cell, *normal);
    }



    template <int dim>
    template <typename StartCell, typename Point, typename FinishCell>
    void
    SolidModel<dim>::for_each_point(const VectorType &u,
                                    const VectorType *du,
                                    const StartCell  &start_cell,
                                    const Point      &point,
                                    const FinishCell &finish_cell) const
    {
      hp::FEValues<dim>                    hp_values(space->mapping,
                                  space->fe,
                                  space->quadrature,
                                  update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector     displacement(0);
      Vector<double>                       local_u, local_du;
      std::vector<types::global_dof_index> dofs;
      std::vector<SymmetricTensor<2, dim>> sym_grad;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            hp_values.reinit(cell);
            const auto        &values = hp_values.get_present_fe_values();
            const unsigned int n      = values.dofs_per_cell;
            dofs.resize(n);
            cell->get_dof_indices(dofs);
            local_u.reinit(n);
            cell->get_dof_values(u, local_u);
            if (du)
              {
                local_du.reinit(n);
                cell->get_dof_values(*du, local_du);
              }
            sym_grad.resize(n);
            start_cell(n);
            const unsigned int material = ply_of(cell).material;
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                PointData data{cell,
                               material,
                               q,
                               values.JxW(q) * thickness_scale(),
                               sym_grad,
                               {},
                               {}};
                for (unsigned int i = 0; i < n; ++i)
                  {
                    sym_grad[i] = values[displacement].symmetric_gradient(i, q);
                    data.strain += local_u(i) * sym_grad[i];
                    if (du)
                      data.dstrain += local_du(i) * sym_grad[i];
                  }
                point(data);
              }
            finish_cell(dofs);
          }
    }



    template <int dim>
    MaterialUpdateStatistics
    SolidModel<dim>::internal_force(const VectorType &u, VectorType &f)
    {
      MaterialUpdateStatistics statistics;
      f = 0.;
      Vector<double>          local_f;
      material::MaterialState scratch;
      // Cell means of C eps - sigma for the DE face fluxes.
      const bool track_correction =
        has_discrete_region() && has_material_history();
      if (track_correction)
        {
          coupling.stress_correction.assign(triangulation.n_active_cells(),
                                            SymmetricTensor<2, dim>());
        }
      if (track_correction && coupling.secant_face_symmetry)
        coupling.trial_symmetry_weight.assign(triangulation.n_active_cells(),
                                              1.);
      SymmetricTensor<2, dim> correction, elastic_stress;
      double                  cell_volume  = 0.;
      unsigned int            current_cell = 0;
      const auto              start        = [&](const unsigned int n) {
        local_f.reinit(n);
        correction     = SymmetricTensor<2, dim>();
        elastic_stress = SymmetricTensor<2, dim>();
        cell_volume    = 0.;
      };
      const auto point = [&](const PointData &p) {
        const unsigned int c = p.cell->active_cell_index();
        current_cell         = c;
        SymmetricTensor<2, dim>  stress;
        material::MaterialState &state =
          inelastic[p.material] ? history.trial_state(c, p.q) : scratch;
        const material::MaterialResponse r = point_stress(
          p.cell, p.material, p.q, p.strain, state, stress, nullptr);
        if (inelastic[p.material])
          {
            if (!r.converged)
              {
                if (statistics.n_failed == 0)
                  {
                    std::ostringstream where;
                    where << "the return map of the "
                          << models[p.material]->name()
                          << " material did not converge at quadrature point "
                          << p.q << " of the cell centred at ("
                          << p.cell->center() << ") mm: " << r.failure_reason;
                    statistics.failure = where.str();
                  }
                ++statistics.n_failed;
              }
            if (r.substeps > 1)
              ++statistics.n_substepped;
            if (state.kappa > history.committed_state(c, p.q).kappa)
              ++statistics.n_plastic;
            statistics.local_iterations += r.iterations;
            // Elastic points (kappa = 0) add exactly nothing.
            if (track_correction)
              {
                const SymmetricTensor<2, dim> trial =
                  point_stiffness[c * n_q_points + p.q] * p.strain;
                elastic_stress += trial * p.JxW;
                if (state.kappa > 0.)
                  correction += (trial - stress) * p.JxW;
              }
            cell_volume += p.JxW;
          }
        for (unsigned int i = 0; i < local_f.size(); ++i)
          local_f(i) += (stress * p.sym_grad[i]) * p.JxW;
      };
      const auto finish = [&](
                            const std::vector<types::global_dof_index> &dofs) {
        hanging_constraints.distribute_local_to_global(local_f, dofs, f);
        if (track_correction && cell_volume > 0.)
          {
            coupling.stress_correction[current_cell] = correction / cell_volume;
            // Secant ratio of the cell means, 1 while elastic.
            const double trial = elastic_stress.norm();
            if (coupling.secant_face_symmetry && trial > 0.)
              coupling.trial_symmetry_weight[current_cell] =
                1. - std::min(1., correction.norm() / trial);
          }
      };
      {
        const auto timing = profiler.scope(Profiler::Phase::bulk);
        for_each_point(u, nullptr, start, point, finish);
        if (track_correction)
          exchange_to_ghosts(triangulation, coupling.stress_correction);
      }
      add_force_terms(discretization::Evaluation::residual(u, f), true);
      f.compress(VectorOperation::add);

      if (has_material_history())
        {
          double local[4] = {double(statistics.n_failed),
                             double(statistics.n_substepped),
                             double(statistics.n_plastic),
                             statistics.local_iterations},
                 global[4];
          Utilities::MPI::sum(local, comm, global);
          if (global[0] > 0.)
            {
              // The description of the lowest rank with a failure.
              const unsigned int rank =
                Utilities::MPI::min(statistics.n_failed > 0
                                      ? Utilities::MPI::this_mpi_process(comm)
                                      : numbers::invalid_unsigned_int,
                                    comm);
              statistics.failure =
                Utilities::MPI::broadcast(comm, statistics.failure, rank);
            }
          statistics.n_failed         = global[0];
          statistics.n_substepped     = global[1];
          statistics.n_plastic        = global[2];
          statistics.local_iterations = global[3];
        }
      return statistics;
    }



    template <int dim>
    template <typename StressAt>
    void
    SolidModel<dim>::add_point_stress_forces(const VectorType &x,
                                             VectorType       &f,
                                             const StressAt   &stress_at) const
    {
      Vector<double> local_f;
      for_each_point(
        x,
        nullptr,
        [&](const unsigned int n) { local_f.reinit(n); },
        [&](const PointData &p) {
          const SymmetricTensor<2, dim> stress = stress_at(p);
          for (unsigned int i = 0; i < local_f.size(); ++i)
            local_f(i) += (stress * p.sym_grad[i]) * p.JxW;
        },
        [&](const std::vector<types::global_dof_index> &dofs) {
          hanging_constraints.distribute_local_to_global(local_f, dofs, f);
        });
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
      f = 0.;
      add_point_stress_forces(u, f, [&](const PointData &p) {
        return point_stiffness[p.cell->active_cell_index() * n_q_points + p.q] *
               p.strain;
      });
      const auto evaluation = discretization::Evaluation::elastic_operator(
        u, f, penalty_only_inelastic_faces);
      add_force_terms(evaluation, false);
      f.compress(VectorOperation::add);
    }



    template <int dim>
    void
    SolidModel<dim>::bulk_viscosity_force(const VectorType &v,
                                          VectorType       &f,
                                          const double      linear,
                                          const double      quadratic) const
    {
      f = 0.;
      add_point_stress_forces(v, f, [&](const PointData &p) {
        const double rate = trace(p.strain);
        if (!(rate < 0.))
          return SymmetricTensor<2, dim>();
        const unsigned int c   = p.cell->active_cell_index();
        const double       rho = parameters.materials[p.material].density;
        const SymmetricTensor<4, dim> &C =
          point_stiffness[c * n_q_points + p.q];
        double stiffest = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          stiffest = std::max(stiffest, C[i][i][i][i]);
        const double speed = std::sqrt(stiffest / rho);
        const double l     = cell_size[c];
        const double q =
          rho * l * (quadratic * l * rate * rate - linear * speed * rate);
        return SymmetricTensor<2, dim>(-q * unit_symmetric_tensor<dim>());
      });
      f.compress(VectorOperation::add);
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
      if (coupling.secant_face_symmetry &&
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
      if (has_material_history())
        history.commit();
    }



    template <int dim>
    void
    SolidModel<dim>::hold_softening_branches(const bool hold)
    {
      registry.hold_branches(hold);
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
      if (has_material_history())
        history.reset_trial();
    }



    template <int dim>
    double
    SolidModel<dim>::dissipated_energy() const
    {
      const double interfaces = interface_statistics().dissipated_energy;
      if (!has_material_history())
        return interfaces;
      hp::FEValues<dim> hp_values(space->mapping,
                                  space->fe,
                                  space->quadrature,
                                  update_JxW_values);
      double            sum = 0.;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && coupling.inelastic(cell))
          {
            hp_values.reinit(cell);
            const auto &values = hp_values.get_present_fe_values();
            for (unsigned int q = 0; q < n_q_points; ++q)
              sum += history.committed_state(cell->active_cell_index(), q)
                       .dissipated_energy *
                     values.JxW(q) * thickness_scale();
          }
      return Utilities::MPI::sum(sum, comm) + interfaces;
    }



    template <int dim>
    void
    SolidModel<dim>::refine_and_transfer(
      const std::vector<VectorType *> &vectors)
    {
      std::vector<VectorType *>       out(vectors);
      std::vector<VectorType>         ghosted(vectors.size());
      std::vector<const VectorType *> in;
      for (unsigned int i = 0; i < vectors.size(); ++i)
        {
          initialize_vector(ghosted[i]);
          ghosted[i] = *vectors[i];
          ghosted[i].update_ghost_values();
          in.push_back(&ghosted[i]);
        }
      parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
        space->dof_handler);
      triangulation.prepare_coarsening_and_refinement();
      transfer.prepare_for_coarsening_and_refinement(in);
      if (has_material_history())
        history.prepare_for_refinement(triangulation);
      // Interface points go with the canonical cell of their face.
      interface::FaceHistoryTransfer<dim> face_transfer;
      const bool                          move_faces =
        Utilities::MPI::logical_or(!registry.empty(), comm);
      if (move_faces)
        {
          std::vector<std::vector<
            typename interface::FaceHistoryTransfer<dim>::FacePoint>>
            points(triangulation.n_active_cells());
          for (const auto &face : registry)
            for (unsigned int q = 0; q < face.second.committed.size(); ++q)
              points[face.first.first].push_back({face.second.location[q],
                                                  face.second.normal[q],
                                                  face.second.crack,
                                                  face.second.committed[q]});
          face_transfer.prepare(triangulation, points);
        }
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
      if (has_material_history())
        history.unpack_after_refinement(triangulation);
      if (crack_inserter)
        crack_inserter->clear();
      if (move_faces)
        {
          face_transfer.unpack(triangulation);
          registry.clear();
        }
      setup_material_data();
      setup_cell_sizes();
      setup_mass();
      setup_dirichlet_dofs();
      setup_dof_lists();
      setup_loads();
      // After setup_material_data(): the face records need the new cells'
      // geometry only, but keep the order of setup().
      if (move_faces && de_faces)
        de_faces->rebuild_records(face_transfer);
    }



    template <int dim>
    bool
    SolidModel<dim>::softening_started(
      const typename Triangulation<dim>::active_cell_iterator &cell) const
    {
      for (unsigned int q = 0; q < n_q_points; ++q)
        if (history.committed_state(cell->active_cell_index(), q)
              .failure_mode != 0)
          return true;
      return false;
    }



    template <int dim>
    void
    SolidModel<dim>::tangent_action(const VectorType &u,
                                    const VectorType &du,
                                    VectorType       &f) const
    {
      f = 0.;
      Vector<double>          local_f;
      material::MaterialState scratch;
      const bool              track = begin_tangent_correction();
      TangentCorrectionSum    correction;
      for_each_point(
        u,
        &du,
        [&](const unsigned int n) {
          local_f.reinit(n);
          correction.start(n);
        },
        [&](const PointData &p) {
          SymmetricTensor<2, dim> stress;
          SymmetricTensor<4, dim> D;
          point_stress(p.cell, p.material, p.q, p.strain, scratch, stress, &D);
          const SymmetricTensor<2, dim> dstress = D * p.dstrain;
          for (unsigned int i = 0; i < local_f.size(); ++i)
            local_f(i) += (p.sym_grad[i] * dstress) * p.JxW;
          if (track)
            add_tangent_correction(p, scratch, D, correction);
        },
        [&](const std::vector<types::global_dof_index> &dofs) {
          hanging_constraints.distribute_local_to_global(local_f, dofs, f);
          if (track)
            correction.finish(coupling.tangent_correction);
        });
      if (track)
        exchange_tangent_correction();
      const auto evaluation =
        discretization::Evaluation::tangent_action(u, du, f);
      add_force_terms(evaluation, false);
      f.compress(VectorOperation::add);
    }



    template <int dim>
    std::vector<typename SolidModel<dim>::FracturePoint>
    SolidModel<dim>::fracture_points() const
    {
      std::vector<FracturePoint> points;
      if (!has_material_history())
        return points;
      hp::FEValues<dim> hp_values(space->mapping,
                                  space->fe,
                                  space->quadrature,
                                  update_quadrature_points | update_JxW_values);
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && coupling.inelastic(cell))
          {
            bool values_ready = false;
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                const auto &state =
                  history.committed_state(cell->active_cell_index(), q);
                if (state.failure_mode == 0 || !(state.band_width > 0.))
                  continue;
                if (!values_ready)
                  {
                    hp_values.reinit(cell);
                    values_ready = true;
                  }
                const auto &fv = hp_values.get_present_fe_values();
                points.push_back(
                  {fv.quadrature_point(q),
                   cell->material_id(),
                   fv.JxW(q) * thickness_scale() / state.band_width,
                   state.failure_mode,
                   state.fracture_indicator,
                   state.cracked});
              }
          }
      return points;
    }



    template <int dim>
    double
    SolidModel<dim>::process_zone_strain(VectorType &c,
                                         double     *strain_scale) const
    {
      c             = 0.;
      double volume = 0., scale = 0.;
      if (strain_scale)
        *strain_scale = 0.;
      if (!has_material_history())
        return 0.;
      hp::FEValues<dim>                    hp_values(space->mapping,
                                  space->fe,
                                  space->quadrature,
                                  update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector     displacement(0);
      std::vector<types::global_dof_index> dofs;
      Vector<double>                       local_c;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && coupling.inelastic(cell))
          {
            bool any = false;
            for (unsigned int q = 0; q < n_q_points && !any; ++q)
              {
                const auto &state =
                  history.committed_state(cell->active_cell_index(), q);
                any = state.failure_mode != 0 &&
                      state.fracture_indicator < 1. &&
                      state.plastic_strain.norm() > 0.;
              }
            if (!any)
              continue;
            hp_values.reinit(cell);
            const auto        &fv = hp_values.get_present_fe_values();
            const unsigned int n  = fv.dofs_per_cell;
            local_c.reinit(n);
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                const auto &state =
                  history.committed_state(cell->active_cell_index(), q);
                if (state.failure_mode == 0 ||
                    !(state.fracture_indicator < 1.) ||
                    !(state.plastic_strain.norm() > 0.))
                  continue;
                // m . eps_ply = m . T^T eps_global = (T m) . eps_global.
                const material::Vector6 m =
                  state.plastic_strain / state.plastic_strain.norm();
                const material::Vector6 g =
                  point_rotation[cell->active_cell_index() * n_q_points + q].T *
                  m;
                const double weight = fv.JxW(q);
                volume += weight;
                scale += weight * std::abs(m.dot(state.plastic_strain));
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const SymmetricTensor<2, dim> e =
                      fv[displacement].symmetric_gradient(i, q);
                    double projection = g(0) * e[0][0] + g(1) * e[1][1];
                    if (dim == 2)
                      projection += g(3) * 2. * e[0][1];
                    else
                      projection +=
                        g(2) * e[dim - 1][dim - 1] + g(3) * 2. * e[0][1] +
                        g(4) * 2. * e[1][dim - 1] + g(5) * 2. * e[dim - 1][0];
                    local_c(i) += weight * projection;
                  }
              }
            dofs.resize(n);
            cell->get_dof_indices(dofs);
            hanging_constraints.distribute_local_to_global(local_c, dofs, c);
          }
      c.compress(VectorOperation::add);
      volume = Utilities::MPI::sum(volume, comm);
      scale  = Utilities::MPI::sum(scale, comm);
      if (volume > 0.)
        {
          c /= volume;
          if (strain_scale)
            *strain_scale = scale / volume;
        }
      return volume;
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
    unsigned int
    SolidModel<dim>::flag_cells_at_failure(const double       threshold,
                                           const unsigned int levels)
    {
      unsigned int flagged = 0;
      if (has_material_history())
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned() &&
              cell->level() < int(parameters.global_refinements + levels) &&
              coupling.inelastic(cell))
            for (unsigned int q = 0; q < n_q_points; ++q)
              if (history.committed_state(cell->active_cell_index(), q)
                      .failure_index >= threshold &&
                  !softening_started(cell))
                {
                  cell->set_refine_flag();
                  ++flagged;
                  break;
                }
      return Utilities::MPI::sum(flagged, comm);
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::fe_cells_at_failure() const
    {
      unsigned int count = 0;
      if (has_material_history() && has_discrete_region() &&
          parameters.discrete.region != discretization::RegionType::all)
        for (const auto &cell : space->dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() && !space->discrete(cell) &&
              coupling.inelastic(cell))
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                // On or past the failure surface: the index at 1 (to the
                // return map's tolerance) or plastic flow / softening begun.
                const auto &state =
                  history.committed_state(cell->active_cell_index(), q);
                if (state.failure_index >= 1. - 1e-6 || state.kappa > 0.)
                  {
                    ++count;
                    break;
                  }
              }
      return Utilities::MPI::sum(count, comm);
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
      K = 0.;

      FullMatrix<double>                   local_K;
      std::vector<SymmetricTensor<2, dim>> D_grad;
      material::MaterialState              scratch;
      const bool                           track = begin_tangent_correction();
      TangentCorrectionSum                 correction;
      for_each_point(
        u,
        nullptr,
        [&](const unsigned int n) {
          local_K.reinit(n, n);
          D_grad.resize(n);
          correction.start(n);
        },
        [&](const PointData &p) {
          SymmetricTensor<2, dim> stress;
          SymmetricTensor<4, dim> D;
          point_stress(p.cell, p.material, p.q, p.strain, scratch, stress, &D);
          // K_ij = eps(phi_i) : D : eps(phi_j), row i the test function.
          const unsigned int n = D_grad.size();
          for (unsigned int j = 0; j < n; ++j)
            D_grad[j] = D * p.sym_grad[j];
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              local_K(i, j) += (p.sym_grad[i] * D_grad[j]) * p.JxW;
          if (track)
            add_tangent_correction(p, scratch, D, correction);
        },
        [&](const std::vector<types::global_dof_index> &dofs) {
          constraints.distribute_local_to_global(local_K, dofs, K);
          if (track)
            correction.finish(coupling.tangent_correction);
        });
      if (track)
        exchange_tangent_correction();
      const auto evaluation =
        discretization::Evaluation::tangent(u, constraints, K);
      add_force_terms(evaluation, false);
      K.compress(VectorOperation::add);
    }



    template <int dim>
    bool
    SolidModel<dim>::begin_tangent_correction() const
    {
      if (!has_discrete_region() || !has_material_history())
        return false;
      coupling.tangent_correction.assign(triangulation.n_active_cells(), {});
      return true;
    }



    template <int dim>
    void
    SolidModel<dim>::add_tangent_correction(
      const PointData               &p,
      const material::MaterialState &state,
      const SymmetricTensor<4, dim> &D,
      TangentCorrectionSum          &correction) const
    {
      // The same points as the residual's correction: plastic ones.
      const bool         plastic = inelastic[p.material] && state.kappa > 0.;
      const unsigned int c       = p.cell->active_cell_index();
      const SymmetricTensor<4, dim> C_minus_D =
        plastic
          ? SymmetricTensor<4, dim>(point_stiffness[c * n_q_points + p.q] - D)
          : SymmetricTensor<4, dim>();
      correction.add(c, p.JxW, p.sym_grad, plastic ? &C_minus_D : nullptr);
    }



    template <int dim>
    void
    SolidModel<dim>::exchange_tangent_correction() const
    {
      exchange_to_ghosts(triangulation, coupling.tangent_correction);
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
    SolidModel<dim>::external_force(const double t, VectorType &f) const
    {
      external_loads.force(t, f);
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
    CellFields
    SolidModel<dim>::cell_fields(const VectorType &u) const
    {
      CellFields         fields;
      const unsigned int n_cells = triangulation.n_active_cells();
      fields.stress.assign(n_cells, {{0, 0, 0, 0, 0, 0}});
      fields.ply_stress.assign(n_cells, {{0, 0, 0, 0, 0, 0}});
      fields.fibre.assign(n_cells, {{0, 0, 0}});
      fields.kappa.assign(n_cells, 0.);
      fields.plastic_strain.assign(n_cells, 0.);
      fields.failure_index.assign(n_cells, 0.);
      fields.fracture_indicator.assign(n_cells, 0.);
      fields.crack_normal.assign(n_cells, {{0, 0, 0}});
      hp::FEValues<dim>                hp_values(space->mapping,
                                  space->fe,
                                  space->quadrature,
                                  update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector displacement(0);
      std::vector<Tensor<2, dim>>      gradients(n_q_points);
      double                           max_rotation = 0.;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            hp_values.reinit(cell);
            const auto &values = hp_values.get_present_fe_values();
            values[displacement].get_function_gradients(u, gradients);
            const geometry::Ply &ply   = ply_of(cell);
            const unsigned int   base  = cell->active_cell_index() * n_q_points;
            const unsigned int   index = cell->active_cell_index();
            double               volume    = 0.;
            material::Vector6    sigma_avg = material::Vector6::Zero();
            material::Vector6    ply_avg   = material::Vector6::Zero();
            Tensor<2, dim>       grad_avg;
            const bool           with_history = inelastic[ply.material];
            double               kappa = 0., plastic = 0.;
            double               largest_indicator = -1.;
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                const Eigen::Matrix3d R = to_eigen(point_frame[base + q]);
                if (with_history)
                  {
                    // The converged state: stresses of the return map.
                    const material::MaterialState &state =
                      history.committed_state(index, q);
                    const material::Vector6 sigma =
                      point_rotation[base + q].T * state.stress;
                    sigma_avg += values.JxW(q) * sigma;
                    ply_avg += values.JxW(q) * state.stress;
                    grad_avg += values.JxW(q) * gradients[q];
                    volume += values.JxW(q);
                    kappa += values.JxW(q) * state.kappa;
                    plastic +=
                      values.JxW(q) * equivalent_strain(state.plastic_strain);
                    fields.failure_index[index] =
                      std::max(fields.failure_index[index],
                               state.failure_index);
                    if (state.failure_mode != 0 &&
                        state.fracture_indicator > largest_indicator)
                      {
                        largest_indicator = state.fracture_indicator;
                        fields.fracture_indicator[index] =
                          state.fracture_indicator;
                        const Eigen::Vector3d n = R * state.crack_normal;
                        for (unsigned int d = 0; d < 3; ++d)
                          fields.crack_normal[index][d] = n[d];
                      }
                    continue;
                  }
                const material::Matrix6 C =
                  material::rotate_stiffness_to_global(
                    ply_stiffness[ply.material], R);
                const SymmetricTensor<2, dim> e = symmetrize(gradients[q]);
                material::Vector6             eps;
                if (dim == 2)
                  eps = material::expand_in_plane_strain(
                    C,
                    parameters.assumption,
                    Eigen::Vector3d(e[0][0], e[1][1], 2. * e[0][1]));
                else
                  eps = material::voigt_strain<dim>(e);
                const material::Vector6 sigma = C * eps;
                const material::Vector6 sigma_ply =
                  material::stress_to_global(R.transpose()) * sigma;
                sigma_avg += values.JxW(q) * sigma;
                ply_avg += values.JxW(q) * sigma_ply;
                grad_avg += values.JxW(q) * gradients[q];
                volume += values.JxW(q);
              }
            for (unsigned int k = 0; k < 6; ++k)
              {
                fields.stress[index][k]     = sigma_avg(k) / volume;
                fields.ply_stress[index][k] = ply_avg(k) / volume;
              }
            fields.kappa[index]          = kappa / volume;
            fields.plastic_strain[index] = plastic / volume;
            const Tensor<2, 3> &R        = point_frame[base];
            for (unsigned int d = 0; d < 3; ++d)
              fields.fibre[index][d] = R[d][0];
            grad_avg /= volume;
            double w2 = 0.;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i + 1; j < dim; ++j)
                w2 += std::pow(0.5 * (grad_avg[i][j] - grad_avg[j][i]), 2);
            max_rotation = std::max(max_rotation, std::sqrt(w2) * 180. / M_PI);
          }
      fields.max_rotation = Utilities::MPI::max(max_rotation, comm);
      return fields;
    }



    template <int dim>
    double
    SolidModel<dim>::max_eigenvalue_estimate(const unsigned int n) const
    {
      return solver::max_eigenvalue_estimate(*this, n);
    }



    template <int dim>
    double
    SolidModel<dim>::process_zone_opening(VectorType &c,
                                          double     *softening_range) const
    {
      c           = 0.;
      double area = 0., range = 0.;
      if (softening_range)
        *softening_range = 0.;
      if (!has_discrete_region() || !registry.interlaminar_law())
        return 0.;
      if (de_faces)
        de_faces->add_process_zone_opening(c, area, range);
      if (ties)
        ties->add_process_zone_opening(c, area, range);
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
    interface::InterfaceStatistics
    SolidModel<dim>::interface_statistics() const {
      return registry.statistics();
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
      for (const discretization::ForceTerm *term : force_terms)
        if (timed)
          {
            const auto timing = profiler.scope(term->phase());
            term->add(evaluation);
          }
        else
          term->add(evaluation);
    }



    template class SolidModel<2>;
    template class SolidModel<3>;
  } // namespace solver
} // namespace plyfrac
