#include <plyfrac/base/input_error.h>
#include <plyfrac/discretization/face_topology.h>
#include <plyfrac/discretization/interface_values.h>
#include <plyfrac/discretization/matrix_scatter.h>
#include <plyfrac/interface/de_face_coupling.h>
#include <plyfrac/interface/face_history_transfer.h>
#include <plyfrac/interface/face_point_kernel.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

namespace plyfrac
{
  namespace interface
  {
    using namespace dealii;



    template <int dim>
    DEFaceCoupling<dim>::DEFaceCoupling(
      const discretization::FESpace<dim>             &space,
      const AffineConstraints<double>                &hanging,
      const discretization::DiscreteRegionParameters &discrete,
      const InterlaminarParameters                   &interlaminar,
      const unsigned int                              degree,
      const bool                                      opened_faces_by_search,
      const double                                    thickness_scale,
      const discretization::CellCouplingData<dim>    &coupling,
      InterfaceRegistry<dim>                         &registry)
        : space(space)
        , hanging_constraints(hanging)
        , discrete(discrete)
        , interlaminar_parameters(interlaminar)
        , degree(degree)
        , opened_faces_by_search(opened_faces_by_search)
        , thickness_scale(thickness_scale)
        , coupling(coupling)
        , registry(registry)
    {}



    template <int dim>
    template <typename Visit>
    void
    DEFaceCoupling<dim>::for_each_face_between_de_cells(
      const Visit &visit) const
    {
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && space.discrete(cell))
          for (const unsigned int f_no : cell->face_indices())
            if (discretization::is_canonical_face(cell, f_no) &&
                space.discrete(cell->neighbor(f_no)))
              visit(cell, f_no, cell->neighbor(f_no));
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::rebuild_records(
      const FaceHistoryTransfer<dim> &transfer)
    {
      registry.clear();
      discretization::InterfaceValues<dim> face(space,
                                                update_JxW_values |
                                                  update_normal_vectors |
                                                  update_quadrature_points);
      for_each_face_between_de_cells(
        [&](const auto &cell, const unsigned int f_no, const auto &neighbor) {
          const bool same_ply = cell->material_id() == neighbor->material_id();
          if ((same_ply && !registry.crack_law()) ||
              (!same_ply && !registry.interlaminar_law()))
            return;
          face.reinit(cell, f_no);
          const auto        &s0 = face.side(0);
          const unsigned int neighbor_face =
            discretization::face_number_on_neighbor(cell, f_no);
          // The old points of this face lie in its plane, the opposite
          // faces of its cells at least a cell width away.
          const double tolerance =
            0.25 * std::min(width_across(cell, f_no),
                            width_across(neighbor, neighbor_face));
          const double    radius = 2. * cell->face(f_no)->diameter();
          FaceRecord<dim> record;
          record.crack           = same_ply;
          bool       found_any   = false;
          bool       found_crack = false;
          bool       found_open  = false;
          const bool precracked =
            !same_ply && interlaminar_parameters.in_initial_crack(
                           cell->face(f_no)->center());
          for (unsigned int q = 0; q < s0.n_quadrature_points; ++q)
            {
              const auto *old = transfer.nearest(cell->active_cell_index(),
                                                 neighbor->active_cell_index(),
                                                 s0.quadrature_point(q),
                                                 s0.normal_vector(q),
                                                 tolerance,
                                                 radius);
              found_any       = found_any || old;
              found_crack     = found_crack || (old && old->crack);
              found_open      = found_open || (old && old->open);
              record.committed.push_back(
                old          ? old->state
                : same_ply   ? registry.crack_law()->failed_state()
                : precracked ? registry.interlaminar_law()->failed_state()
                             : registry.interlaminar_law()->initial_state());
            }
          // Intra-ply faces keep a record only where a crack had
          // opened; interlaminar faces without old points get theirs
          // from create_interlaminar_records().
          if ((same_ply && !found_crack) || !found_any)
            return;
          record.fill(s0, thickness_scale);
          // Open as it was (the flag follows the states at the next commit).
          record.open                                 = found_open;
          registry[{cell->active_cell_index(), f_no}] = std::move(record);
        });
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::create_interlaminar_records()
    {
      if (!registry.interlaminar_law())
        return;
      discretization::InterfaceValues<dim> face(space,
                                                update_JxW_values |
                                                  update_normal_vectors |
                                                  update_quadrature_points);
      for_each_face_between_de_cells([&](const auto        &cell,
                                         const unsigned int f_no,
                                         const auto        &neighbor) {
        if (cell->material_id() == neighbor->material_id() ||
            registry.find({cell->active_cell_index(), f_no}) != registry.end())
          return;
        face.reinit(cell, f_no);
        const auto     &s0 = face.side(0);
        FaceRecord<dim> record;
        const bool      precracked =
          interlaminar_parameters.in_initial_crack(cell->face(f_no)->center());
        record.committed.assign(
          s0.n_quadrature_points,
          precracked ? registry.interlaminar_law()->failed_state()
                     : registry.interlaminar_law()->initial_state());
        record.fill(s0, thickness_scale);
        registry[{cell->active_cell_index(), f_no}] = std::move(record);
      });
    }



    template <int dim>
    std::vector<std::vector<typename FaceHistoryTransfer<dim>::FacePoint>>
    DEFaceCoupling<dim>::points_by_cell(const unsigned int n_cells) const
    {
      // Interface points go with the canonical cell of their face.
      std::vector<std::vector<typename FaceHistoryTransfer<dim>::FacePoint>>
        points(n_cells);
      for (const auto &face : registry)
        for (unsigned int q = 0; q < face.second.committed.size(); ++q)
          points[face.first.first].push_back({face.second.location[q],
                                              face.second.normal[q],
                                              face.second.crack,
                                              face.second.open,
                                              face.second.committed[q]});
      return points;
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::prepare_refinement(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      transfer.reset();
      if (!Utilities::MPI::logical_or(!registry.empty(),
                                      triangulation.get_communicator()))
        return;
      transfer = std::make_unique<FaceHistoryTransfer<dim>>();
      transfer->prepare(triangulation,
                        points_by_cell(triangulation.n_active_cells()));
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::prepare_checkpoint(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      // Always attached (also when empty): a restart cannot know.
      transfer = std::make_unique<FaceHistoryTransfer<dim>>();
      transfer->prepare_for_serialization(
        triangulation, points_by_cell(triangulation.n_active_cells()));
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::finish_restart(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      transfer = std::make_unique<FaceHistoryTransfer<dim>>();
      transfer->deserialize(triangulation);
      rebuild_records(*transfer);
      transfer.reset();
      setup_faces();
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::finish_refinement(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      if (transfer)
        {
          transfer->unpack(triangulation);
          rebuild_records(*transfer);
          transfer.reset();
        }
      setup_faces();
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::setup_faces()
    {
      create_interlaminar_records();
      kernel_faces.clear();
      intact_tangent.clear();
      intact_tangent_bytes = 0;
      face_dofs.clear();
      face_local_dofs.clear();
      face_components.clear();
      face_points.clear();
      face_jumps.clear();
      face_tractions.clear();
      face_gradients.clear();
      discretization::InterfaceValues<dim> face(space,
                                                update_values |
                                                  update_gradients |
                                                  update_JxW_values |
                                                  update_normal_vectors |
                                                  update_quadrature_points);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f_no : cell->face_indices())
            {
              if (!discretization::is_canonical_face(cell, f_no))
                continue;
              const auto neighbor = cell->neighbor(f_no);
              if (!space.discrete(cell) && !space.discrete(neighbor))
                continue;
              face.reinit(cell, f_no);
              const auto        &s0 = face.side(0);
              const unsigned int n  = face.n_joint_dofs();
              const unsigned int n0 = face.n_dofs_side0();
              const unsigned int neighbor_face =
                discretization::face_number_on_neighbor(cell, f_no);
              KernelFace k{cell,
                           neighbor,
                           f_no,
                           n,
                           n0,
                           s0.n_quadrature_points,
                           face_dofs.size(),
                           face_points.size(),
                           face_jumps.size(),
                           std::min(width_across(cell, f_no),
                                    width_across(neighbor, neighbor_face)),
                           false,
                           registry.interlaminar_law() &&
                             space.discrete(cell) && space.discrete(neighbor) &&
                             cell->material_id() != neighbor->material_id(),
                           nullptr};
              const auto found =
                registry.find({cell->active_cell_index(), f_no});
              if (found != registry.end())
                k.record = &found->second;
              for (const types::global_dof_index g : face.joint_dof_indices())
                {
                  k.constrained =
                    k.constrained || hanging_constraints.is_constrained(g);
                  face_dofs.push_back(g);
                  face_local_dofs.push_back(space.local_index(g));
                }
              for (unsigned int i = 0; i < n; ++i)
                face_components.push_back(
                  i < n0 ? cell->get_fe().system_to_component_index(i).first
                         : neighbor->get_fe()
                             .system_to_component_index(i - n0)
                             .first);
              const SymmetricTensor<4, dim> *C[2] = {
                &coupling.stiffness[cell->active_cell_index()],
                &coupling.stiffness[neighbor->active_cell_index()]};
              for (unsigned int q = 0; q < s0.n_quadrature_points; ++q)
                {
                  const Tensor<1, dim> normal = s0.normal_vector(q);
                  face_points.push_back(
                    {normal,
                     s0.JxW(q) * thickness_scale,
                     0.5 * (acoustic_tensor(*C[0], normal) +
                            acoustic_tensor(*C[1], normal))});
                  for (unsigned int i = 0; i < n; ++i)
                    {
                      face_jumps.push_back(
                        face.jump(i, q)[face_components[k.dof_offset + i]]);
                      face_tractions.push_back(
                        0.5 * ((*C[face.side_of(i)]) * face.strain(i, q)) *
                        normal);
                      if (finite_kinematics)
                        face_gradients.push_back(face.scalar_gradient(i, q));
                    }
                }
              kernel_faces.push_back(k);
            }
    }



    template <int dim>
    double
    DEFaceCoupling<dim>::kernel_bytes_per_face() const
    {
      if (kernel_faces.empty())
        return 0.;
      const double bytes =
        kernel_faces.size() * sizeof(KernelFace) +
        face_dofs.size() * (sizeof(types::global_dof_index) +
                            sizeof(unsigned int) + sizeof(unsigned char)) +
        face_points.size() * sizeof(KernelPoint) +
        face_jumps.size() * (sizeof(double) + sizeof(Tensor<1, dim>)) +
        face_gradients.size() * sizeof(Tensor<1, dim>);
      return bytes / kernel_faces.size();
    }



    template <int dim>
    std::array<SymmetricTensor<2, dim>, 2>
    DEFaceCoupling<dim>::side_stress_correction(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const typename DoFHandler<dim>::active_cell_iterator &neighbor) const
    {
      if (coupling.stress_correction.size() !=
          space.dof_handler.get_triangulation().n_active_cells())
        return {};
      return {{coupling.stress_correction[cell->active_cell_index()],
               coupling.stress_correction[neighbor->active_cell_index()]}};
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::add(const discretization::Evaluation &evaluation)
    {
      if (!evaluation.of_internal_forces())
        return;
      const VectorType                &u           = *evaluation.u;
      const VectorType                *du          = evaluation.du;
      VectorType                      *f           = evaluation.f;
      const AffineConstraints<double> *constraints = evaluation.constraints;
      TrilinosWrappers::SparseMatrix  *K           = evaluation.K;
      const bool update_states = evaluation.updates_states();
      const bool penalty_only_inelastic_faces =
        evaluation.penalty_only_inelastic_faces;
      // Finite kinematics, except the elastic operator (linear in u).
      const bool finite =
        finite_kinematics &&
        evaluation.mode != discretization::Evaluation::Mode::elastic_operator;
      AssertThrow(!finite || !reference_kernel,
                  ExcMessage("the reference face kernel is small-strain "
                             "only"));
      // The reference path reads the geometry from the face values.
      std::unique_ptr<discretization::InterfaceValues<dim>> face_values;
      if (reference_kernel)
        face_values = std::make_unique<discretization::InterfaceValues<dim>>(
          space,
          update_values | update_gradients | update_JxW_values |
            update_normal_vectors | update_quadrature_points);
      const double eta = discrete.penalty_factor(degree);
      // A matrix is needed for K and for the linearised action K du.
      const bool                  want_matrix = (K || du);
      Vector<double>              local_u, local_du, local_f, side_u;
      FullMatrix<double>          local_K;
      std::vector<Tensor<1, dim>> jumps;
      std::vector<Tensor<1, dim>> mean_traction;
      // d({sigma} n)/du_j of the consistency term: the elastic traction
      // less the sides' plastic correction
      // (CellCouplingData::tangent_correction).
      std::vector<Tensor<1, dim>> consistency_traction;
      const bool                  local_gather = !reference_kernel &&
                                space.has_model_layout(u) &&
                                (!du || space.has_model_layout(*du));
      const bool local_scatter =
        !reference_kernel && f && space.has_model_layout(*f);
      std::vector<types::global_dof_index> joint_dofs;
      // Each face once, from its canonical side (setup_faces()).
      for (KernelFace &k : kernel_faces)
        {
          const auto         &cell        = k.cell;
          const auto         &neighbor    = k.neighbor;
          const unsigned int  f_no        = k.face_no;
          const unsigned int  n           = k.n;
          const unsigned int  n0          = k.n0;
          const unsigned int *local_index = &face_local_dofs[k.dof_offset];
          joint_dofs.assign(face_dofs.begin() + k.dof_offset,
                            face_dofs.begin() + k.dof_offset + n);
          if (reference_kernel)
            face_values->reinit(cell, f_no);
          const auto gather = [&](const VectorType &v, Vector<double> &local) {
            local.reinit(n);
            if (local_gather)
              {
                for (unsigned int i = 0; i < n; ++i)
                  local(i) = v.local_element(local_index[i]);
                return;
              }
            side_u.reinit(n0);
            cell->get_dof_values(v, side_u);
            for (unsigned int i = 0; i < n0; ++i)
              local(i) = side_u(i);
            side_u.reinit(n - n0);
            neighbor->get_dof_values(v, side_u);
            for (unsigned int i = n0; i < n; ++i)
              local(i) = side_u(i - n0);
          };

          const SymmetricTensor<4, dim> *C[2] = {
            &coupling.stiffness[cell->active_cell_index()],
            &coupling.stiffness[neighbor->active_cell_index()]};
          const double h = k.h;
          // The residual of internal_force() (update_states) uses the
          // material stress in the consistency flux: the sides' mean
          // plastic correction is removed (its derivative enters the
          // tangent through CellCouplingData::tangent_correction).
          SymmetricTensor<2, dim> stress_correction;
          if (update_states &&
              coupling.stress_correction.size() ==
                space.dof_handler.get_triangulation().n_active_cells())
            stress_correction =
              0.5 * (coupling.stress_correction[cell->active_cell_index()] +
                     coupling.stress_correction[neighbor->active_cell_index()]);
          // The symmetry term of faces next to inelastic plies: see
          // Formulation::secant_face_symmetry.
          const bool inelastic_face =
            coupling.inelastic(cell) || coupling.inelastic(neighbor);
          // Explicit: the smaller secant ratio w of the two cells (1
          // while elastic).
          const bool secant_known =
            coupling.symmetry_weight.size() ==
            space.dof_handler.get_triangulation().n_active_cells();
          const FaceTermWeights weights = face_term_weights(
            inelastic_face,
            penalty_only_inelastic_faces,
            update_states || want_matrix,
            evaluation.formulation.secant_face_symmetry,
            secant_known
              ? std::min(
                  coupling.symmetry_weight[cell->active_cell_index()],
                  coupling.symmetry_weight[neighbor->active_cell_index()])
              : -1.);

          // Interlaminar faces with a law, and opened crack faces,
          // carry a history per point. The records of interlaminar
          // faces exist from setup_faces(); a crack face gets its own
          // when it opens (records are not erased until the next
          // refinement).
          if (!k.record && registry.crack_law())
            {
              const auto found =
                registry.find({cell->active_cell_index(), f_no});
              if (found != registry.end())
                k.record = &found->second;
            }
          const bool crack        = k.record && k.record->crack;
          const bool interlaminar = crack || k.interlaminar;
          AssertThrow(!interlaminar || k.record,
                      ExcMessage("an interlaminar face has no record"));
          FaceRecord<dim> *record = interlaminar ? k.record : nullptr;
          // An opened face meets its partner through the contact
          // search (Contact/Opened DE faces): no coupling here.
          if (k.record && k.record->open && opened_faces_by_search)
            continue;
          // A face next to an eroded cell (Inverted cells = erode) is gone
          // with it.
          if (coupling.is_eroded(cell->active_cell_index()) ||
              coupling.is_eroded(neighbor->active_cell_index()))
            continue;

          // An intact face between elastic cells under small strains: its
          // tangent is the one formed at the first assembly of the mesh.
          const std::size_t face_index    = &k - kernel_faces.data();
          const bool        constant_face = K && !f && !du && !finite &&
                                     !reference_kernel && !k.record &&
                                     !interlaminar && !inelastic_face;
          if (constant_face && intact_tangent.size() == kernel_faces.size() &&
              !intact_tangent[face_index].empty())
            {
              discretization::add_local_matrix(intact_tangent[face_index],
                                               joint_dofs,
                                               *constraints,
                                               *K);
              continue;
            }
          gather(u, local_u);
          if (du)
            gather(*du, local_du);
          if (f)
            local_f.reinit(n);
          if (want_matrix)
            local_K.reinit(n, n);
          jumps.resize(n);
          mean_traction.resize(n);
          consistency_traction.resize(n);
          const std::vector<SymmetricTensor<2, dim>> *tangent_correction[2] = {
            nullptr, nullptr};
          if (want_matrix &&
              coupling.tangent_correction.size() ==
                space.dof_handler.get_triangulation().n_active_cells())
            {
              const auto &c0 =
                coupling.tangent_correction[cell->active_cell_index()];
              const auto &c1 =
                coupling.tangent_correction[neighbor->active_cell_index()];
              if (c0.size() == n0)
                tangent_correction[0] = &c0;
              if (c1.size() == n - n0)
                tangent_correction[1] = &c1;
            }
          for (unsigned int q = 0; q < k.n_q; ++q)
            {
              const KernelPoint   &kp    = face_points[k.point_offset + q];
              const std::size_t    shape = k.shape_offset + q * n;
              const Tensor<1, dim> normal =
                reference_kernel ? face_values->side(0).normal_vector(q)
                                 : kp.normal;
              const double JxW =
                reference_kernel ? face_values->side(0).JxW(q) * thickness_scale
                                 : kp.JxW;
              const Tensor<2, dim> A =
                reference_kernel
                  ? Tensor<2, dim>(0.5 * (acoustic_tensor(*C[0], normal) +
                                          acoustic_tensor(*C[1], normal)))
                  : kp.A;
              Tensor<1, dim> jump_u, traction_u;
              for (unsigned int i = 0; i < n; ++i)
                {
                  if (reference_kernel)
                    {
                      jumps[i] = face_values->jump(i, q);
                      mean_traction[i] =
                        0.5 *
                        ((*C[i < n0 ? 0 : 1]) * face_values->strain(i, q)) *
                        normal;
                    }
                  else
                    {
                      jumps[i] = Tensor<1, dim>();
                      jumps[i][face_components[k.dof_offset + i]] =
                        face_jumps[shape + i];
                      mean_traction[i] = face_tractions[shape + i];
                    }
                  jump_u += local_u(i) * jumps[i];
                  traction_u += local_u(i) * mean_traction[i];
                  consistency_traction[i] = mean_traction[i];
                  const unsigned int side = (i < n0 ? 0 : 1);
                  if (tangent_correction[side])
                    consistency_traction[i] -=
                      0.5 *
                      ((*tangent_correction[side])[side == 0 ? i : i - n0] *
                       normal);
                }
              traction_u -= stress_correction * normal;
              Tensor<2, dim> mean_deformation;
              if (finite)
                finite_consistency_flux<dim>(local_u,
                                             n0,
                                             &face_components[k.dof_offset],
                                             &face_gradients[shape],
                                             C,
                                             side_stress_correction(cell,
                                                                    neighbor),
                                             tangent_correction,
                                             normal,
                                             traction_u,
                                             consistency_traction,
                                             mean_deformation);

              FacePoint<dim> point;
              point.n                    = n;
              point.jumps                = &jumps;
              point.mean_traction        = &mean_traction;
              point.consistency_traction = &consistency_traction;
              point.normal               = normal;
              point.jump_u               = jump_u;
              point.traction_u           = traction_u;
              point.A                    = A;
              point.penalty              = eta / h;
              point.JxW                  = JxW;
              point.symmetry_weight      = weights.symmetry;
              point.consistency_weight   = weights.consistency;
              if (finite)
                {
                  point.mean_deformation = &mean_deformation;
                  point.components       = &face_components[k.dof_offset];
                  point.gradients        = &face_gradients[shape];
                  point.objective = evaluation.formulation.objective_face_terms;
                }
              add_face_point(point,
                             registry,
                             interlaminar ? record : nullptr,
                             q,
                             update_states,
                             evaluation.formulation.hold_softening_branches,
                             (f && !du) ? &local_f : nullptr,
                             want_matrix ? &local_K : nullptr);
            }
          if (f && du)
            local_K.vmult(local_f, local_du);
          if (f && local_scatter && !k.constrained)
            for (unsigned int i = 0; i < n; ++i)
              f->local_element(local_index[i]) += local_f(i);
          else if (f)
            hanging_constraints.distribute_local_to_global(local_f,
                                                           joint_dofs,
                                                           *f);
          if (K)
            discretization::add_local_matrix(local_K,
                                             joint_dofs,
                                             *constraints,
                                             *K);
          const std::size_t bytes = std::size_t(n) * n * sizeof(double);
          if (constant_face &&
              intact_tangent_bytes + bytes <= intact_tangent_budget)
            {
              intact_tangent.resize(kernel_faces.size());
              intact_tangent[face_index] = local_K;
              intact_tangent_bytes += bytes;
            }
        }
    }



    template <int dim>
    void
    DEFaceCoupling<dim>::add_process_zone_opening(const VectorType &u,
                                                  VectorType       &c,
                                                  double           &area,
                                                  double           &range) const
    {
      discretization::InterfaceValues<dim> face(
        space,
        update_values | update_JxW_values | update_normal_vectors |
          (finite_kinematics ? update_gradients : update_default));
      Vector<double> local_c;
      // Finite kinematics: the sides' deformation gradients at the points.
      VectorType ghosted;
      if (finite_kinematics)
        {
          ghosted.reinit(space.locally_owned_dofs,
                         space.locally_relevant_dofs,
                         u.get_mpi_communicator());
          ghosted.copy_locally_owned_data_from(u);
          ghosted.update_ghost_values();
        }
      const FEValuesExtractors::Vector displacement(0);
      std::vector<Tensor<2, dim>>      grad_u[2];
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f_no : cell->face_indices())
            {
              // (Tied faces at the boundary:
              // TiedSurfaces::add_process_zone_opening().)
              if (cell->at_boundary(f_no))
                continue;
              const auto record =
                registry.find({cell->active_cell_index(), f_no});
              if (record == registry.end())
                continue;
              const FaceRecord<dim> &history = record->second;
              if (history.crack)
                continue;
              bool any = false;
              for (const auto &state : history.committed)
                any = any || state.status == InterfaceStatus::softening;
              if (!any)
                continue;
              face.reinit(cell, f_no);
              const auto        &s0 = face.side(0);
              const unsigned int n  = face.n_joint_dofs();
              local_c.reinit(n);
              if (finite_kinematics)
                for (unsigned int s = 0; s < 2; ++s)
                  {
                    grad_u[s].resize(s0.n_quadrature_points);
                    face.side(s)[displacement].get_function_gradients(
                      ghosted, grad_u[s]);
                  }
              for (unsigned int q = 0; q < s0.n_quadrature_points; ++q)
                {
                  const InterfaceState &state = history.committed[q];
                  if (state.status != InterfaceStatus::softening)
                    continue;
                  Tensor<2, dim> mean_deformation;
                  if (finite_kinematics)
                    mean_deformation =
                      Tensor<2, dim>(unit_symmetric_tensor<dim>()) +
                      0.5 * (grad_u[0][q] + grad_u[1][q]);
                  const Tensor<1, dim> m =
                    opening_direction(s0.normal_vector(q),
                                      state,
                                      *registry.interlaminar_law(),
                                      finite_kinematics ? &mean_deformation
                                                        : nullptr);
                  const double weight = history.area[q];
                  area += weight;
                  range += weight * (state.final_opening - state.onset_opening);
                  // Opening [[u]] = -jump (see DEFaceCoupling::add()).
                  for (unsigned int i = 0; i < n; ++i)
                    local_c(i) -= weight * (face.jump(i, q) * m);
                }
              hanging_constraints.distribute_local_to_global(
                local_c, face.joint_dof_indices(), c);
            }
    }



    template class DEFaceCoupling<2>;
    template class DEFaceCoupling<3>;
  } // namespace interface
} // namespace plyfrac
