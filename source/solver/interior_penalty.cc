#include <plyfrac/base/input_error.h>
#include <plyfrac/discretization/interface_values.h>
#include <plyfrac/interface/face_history_transfer.h>
#include <plyfrac/interface/face_point_kernel.h>
#include <plyfrac/solver/solid_model.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;



    template <int dim>
    void
    SolidModel<dim>::fill_face_record(FaceHistory                 &record,
                                      const FEFaceValuesBase<dim> &side) const
    {
      record.trial = record.committed;
      restore_held_branches(record);
      record.area.resize(side.n_quadrature_points);
      record.location.resize(side.n_quadrature_points);
      record.normal.resize(side.n_quadrature_points);
      for (unsigned int q = 0; q < side.n_quadrature_points; ++q)
        {
          record.area[q]     = side.JxW(q) * thickness_scale();
          record.location[q] = side.quadrature_point(q);
          record.normal[q]   = side.normal_vector(q);
        }
    }



    template <int dim>
    void
    SolidModel<dim>::rebuild_face_history(
      const interface::FaceHistoryTransfer<dim> &transfer)
    {
      face_history.clear();
      discretization::InterfaceValues<dim> face(*space,
                                                update_JxW_values |
                                                  update_normal_vectors |
                                                  update_quadrature_points);
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && space->discrete(cell))
          for (const unsigned int f_no : cell->face_indices())
            {
              if (!is_canonical_face(cell, f_no))
                continue;
              const auto neighbor = cell->neighbor(f_no);
              if (!space->discrete(neighbor))
                continue;
              const bool same_ply =
                cell->material_id() == neighbor->material_id();
              if ((same_ply && !crack_law) || (!same_ply && !interlaminar_law))
                continue;
              face.reinit(cell, f_no);
              const auto        &s0 = face.side(0);
              const unsigned int neighbor_face =
                face_number_on_neighbor(cell, f_no);
              // The old points of this face lie in its plane, the opposite
              // faces of its cells at least a cell width away.
              const double tolerance =
                0.25 *
                std::min(interface::width_across(cell, f_no),
                         interface::width_across(neighbor, neighbor_face));
              const double radius = 2. * cell->face(f_no)->diameter();
              FaceHistory  record;
              record.crack           = same_ply;
              bool       found_any   = false;
              bool       found_crack = false;
              const bool precracked =
                !same_ply && parameters.interlaminar.in_initial_crack(
                               cell->face(f_no)->center());
              for (unsigned int q = 0; q < s0.n_quadrature_points; ++q)
                {
                  const auto *old =
                    transfer.nearest(cell->active_cell_index(),
                                     neighbor->active_cell_index(),
                                     s0.quadrature_point(q),
                                     s0.normal_vector(q),
                                     tolerance,
                                     radius);
                  found_any   = found_any || old;
                  found_crack = found_crack || (old && old->crack);
                  record.committed.push_back(
                    old          ? old->state
                    : same_ply   ? crack_law->failed_state()
                    : precracked ? interlaminar_law->failed_state()
                                 : interlaminar_law->initial_state());
                }
              // Intra-ply faces keep a record only where a crack had
              // opened; interlaminar faces without old points get theirs
              // at the next force evaluation.
              if ((same_ply && !found_crack) || !found_any)
                continue;
              fill_face_record(record, s0);
              face_history[{cell->active_cell_index(), f_no}] =
                std::move(record);
            }
    }



    template <int dim>
    unsigned int
    SolidModel<dim>::face_number_on_neighbor(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const unsigned int                                    f)
    {
      return cell->neighbor_is_coarser(f)
               ? cell->neighbor_of_coarser_neighbor(f).first
               : cell->neighbor_of_neighbor(f);
    }



    template <int dim>
    bool
    SolidModel<dim>::is_canonical_face(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const unsigned int                                    f)
    {
      if (cell->at_boundary(f))
        return false;
      const auto neighbor = cell->neighbor(f);
      if (neighbor->has_children())
        return false;
      return cell->neighbor_is_coarser(f) || cell->id() < neighbor->id();
    }



    template <int dim>
    void
    SolidModel<dim>::add_face_point(const FacePoint    &p,
                                    FaceHistory        *record,
                                    const unsigned int  q,
                                    const bool          update_states,
                                    Vector<double>     *local_f,
                                    FullMatrix<double> *local_K) const
    {
      const auto &jumps = *p.jumps;
      if (record)
        {
          // The law's frame: opening [[u]] = u_1 - u_0 = -jump, traction on
          // side 0 positive in tension; the intact coupling carries
          // {sigma} n + (eta/h) A [[u]].
          Eigen::Vector3d n3 = Eigen::Vector3d::Zero(), j3, t3;
          j3.setZero();
          t3.setZero();
          const Tensor<1, dim> intact =
            p.traction_u - p.penalty * (p.A * p.jump_u);
          for (unsigned int d = 0; d < dim; ++d)
            {
              n3[d] = p.normal[d];
              j3[d] = -p.jump_u[d];
              t3[d] = intact[d];
            }
          const Eigen::Matrix3d     R = interface::interface_frame(n3, dim);
          interface::InterfaceState scratch;
          // Onset is deferred to the converged state
          // (commit_material_state()).
          interface::InterfaceState &state =
            update_states ? record->trial[q] : scratch;
          const interface::InterfaceResponse r =
            face_law(*record).update_with_onset_check(
              R * j3,
              R * t3,
              record->committed[q],
              state,
              true,
              branches_held ? record->held[q]
                            : interface::SofteningBranch::automatic);
          // Full damage reached by a Newton iterate sticks for the rest of
          // the step (the active-set check undoes it if the converged jump
          // is short of it): Newton otherwise crossed the kink at lambda_f
          // back and forth and crept with the line search.
          if (update_states && branches_held &&
              record->held[q] == interface::SofteningBranch::loading &&
              r.branch == interface::SofteningBranch::failure)
            record->held[q] = interface::SofteningBranch::failure;
          if (r.active)
            {
              const Eigen::Vector3d t  = R.transpose() * r.traction;
              const Eigen::Matrix3d Dg = R.transpose() * r.tangent * R;
              Tensor<1, dim>        traction;
              Tensor<2, dim>        D;
              for (unsigned int a = 0; a < dim; ++a)
                {
                  traction[a] = t[a];
                  for (unsigned int b = 0; b < dim; ++b)
                    D[a][b] = Dg(a, b);
                }
              // Virtual work t . [[phi]], [[phi]] = -jump.
              if (local_f)
                for (unsigned int i = 0; i < p.n; ++i)
                  (*local_f)(i) -= (traction * jumps[i]) * p.JxW;
              if (local_K)
                for (unsigned int i = 0; i < p.n; ++i)
                  for (unsigned int j = 0; j < p.n; ++j)
                    (*local_K)(i, j) += (jumps[i] * (D * jumps[j])) * p.JxW;
              return;
            }
        }

      const auto &mean_traction        = *p.mean_traction;
      const auto &consistency_traction = *p.consistency_traction;
      if (local_f)
        {
          const Tensor<1, dim> penalty = p.penalty * (p.A * p.jump_u);
          for (unsigned int i = 0; i < p.n; ++i)
            (*local_f)(i) +=
              (-p.consistency_weight * (p.traction_u * jumps[i]) -
               p.symmetry_weight * (mean_traction[i] * p.jump_u) +
               penalty * jumps[i]) *
              p.JxW;
        }
      if (local_K)
        for (unsigned int i = 0; i < p.n; ++i)
          for (unsigned int j = 0; j < p.n; ++j)
            (*local_K)(i, j) +=
              (-p.consistency_weight * (consistency_traction[j] * jumps[i]) -
               p.symmetry_weight * (mean_traction[i] * jumps[j]) +
               p.penalty * ((p.A * jumps[j]) * jumps[i])) *
              p.JxW;
    }



    template <int dim>
    void
    SolidModel<dim>::interior_penalty(
      const VectorType                &u,
      const VectorType                *du,
      VectorType                      *f,
      const AffineConstraints<double> *constraints,
      TrilinosWrappers::SparseMatrix  *K,
      const bool                       update_states) const
    {
      if (!has_discrete_region())
        return;
      discretization::InterfaceValues<dim> face(*space,
                                                update_values |
                                                  update_gradients |
                                                  update_JxW_values |
                                                  update_normal_vectors |
                                                  update_quadrature_points);
      const double eta = parameters.discrete.penalty_factor(parameters.degree);
      // A matrix is needed for K and for the linearised action K du.
      const bool                  want_matrix = (K || du);
      Vector<double>              local_u, local_du, local_f, side_u;
      FullMatrix<double>          local_K;
      std::vector<Tensor<1, dim>> jumps;
      std::vector<Tensor<1, dim>> mean_traction;
      // d({sigma} n)/du_j of the consistency term: the elastic traction
      // less the sides' plastic correction (cell_tangent_correction).
      std::vector<Tensor<1, dim>> consistency_traction;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f_no : cell->face_indices())
            {
              // Each face once, from its canonical side.
              if (!is_canonical_face(cell, f_no))
                continue;
              const auto neighbor = cell->neighbor(f_no);
              if (!space->discrete(cell) && !space->discrete(neighbor))
                continue;

              face.reinit(cell, f_no);
              const auto        &s0     = face.side(0);
              const unsigned int n      = face.n_joint_dofs();
              const unsigned int n0     = face.n_dofs_side0();
              const auto         gather = [&](const VectorType &v,
                                      Vector<double>   &local) {
                local.reinit(n);
                side_u.reinit(n0);
                cell->get_dof_values(v, side_u);
                for (unsigned int i = 0; i < n0; ++i)
                  local(i) = side_u(i);
                side_u.reinit(n - n0);
                neighbor->get_dof_values(v, side_u);
                for (unsigned int i = n0; i < n; ++i)
                  local(i) = side_u(i - n0);
              };
              gather(u, local_u);
              if (du)
                gather(*du, local_du);

              const SymmetricTensor<4, dim> *C[2] = {
                &cell_stiffness[cell->active_cell_index()],
                &cell_stiffness[neighbor->active_cell_index()]};
              const unsigned int neighbor_face =
                face_number_on_neighbor(cell, f_no);
              const double h =
                std::min(interface::width_across(cell, f_no),
                         interface::width_across(neighbor, neighbor_face));
              // The residual of internal_force() (update_states) uses the
              // material stress in the consistency flux: the sides' mean
              // plastic correction is removed (its derivative enters the
              // tangent through cell_tangent_correction).
              SymmetricTensor<2, dim> stress_correction;
              if (update_states && cell_stress_correction.size() ==
                                     triangulation.n_active_cells())
                stress_correction =
                  0.5 * (cell_stress_correction[cell->active_cell_index()] +
                         cell_stress_correction[neighbor->active_cell_index()]);
              // The symmetry term of faces next to inelastic plies: see
              // use_secant_face_symmetry().
              const bool inelastic_face =
                inelastic[parameters.geometry.laminate
                            .plies[cell->material_id()]
                            .material] ||
                inelastic[parameters.geometry.laminate
                            .plies[neighbor->material_id()]
                            .material];
              // Explicit: the smaller secant ratio w of the two cells (1
              // while elastic).
              const bool secant_known =
                cell_symmetry_weight.size() == triangulation.n_active_cells();
              const interface::FaceTermWeights weights =
                interface::face_term_weights(
                  inelastic_face,
                  penalty_only_inelastic_faces,
                  update_states || want_matrix,
                  secant_face_symmetry,
                  secant_known
                    ? std::min(
                        cell_symmetry_weight[cell->active_cell_index()],
                        cell_symmetry_weight[neighbor->active_cell_index()])
                    : -1.);

              // Interlaminar faces with a law, and opened crack faces,
              // carry a history per point.
              const auto opened =
                face_history.find({cell->active_cell_index(), f_no});
              const bool crack =
                opened != face_history.end() && opened->second.crack;
              const bool interlaminar =
                crack || (interlaminar_law && space->discrete(cell) &&
                          space->discrete(neighbor) &&
                          cell->material_id() != neighbor->material_id());
              FaceHistory *record = nullptr;
              // An opened face meets its partner through the contact
              // search (Contact/Opened DE faces): no coupling here.
              if (opened != face_history.end() && opened->second.open &&
                  parameters.contact.opened_faces)
                continue;
              if (interlaminar)
                {
                  record = &face_history[{cell->active_cell_index(), f_no}];
                  if (record->committed.empty())
                    {
                      const bool precracked =
                        crack || parameters.interlaminar.in_initial_crack(
                                   cell->face(f_no)->center());
                      record->committed.assign(
                        s0.n_quadrature_points,
                        precracked ? face_law(*record).failed_state()
                                   : face_law(*record).initial_state());
                      fill_face_record(*record, s0);
                    }
                }

              if (f)
                local_f.reinit(n);
              if (want_matrix)
                local_K.reinit(n, n);
              jumps.resize(n);
              mean_traction.resize(n);
              consistency_traction.resize(n);
              const std::vector<SymmetricTensor<2, dim>>
                *tangent_correction[2] = {nullptr, nullptr};
              if (want_matrix && cell_tangent_correction.size() ==
                                   triangulation.n_active_cells())
                {
                  const auto &c0 =
                    cell_tangent_correction[cell->active_cell_index()];
                  const auto &c1 =
                    cell_tangent_correction[neighbor->active_cell_index()];
                  if (c0.size() == n0)
                    tangent_correction[0] = &c0;
                  if (c1.size() == n - n0)
                    tangent_correction[1] = &c1;
                }
              for (unsigned int q = 0; q < s0.n_quadrature_points; ++q)
                {
                  const Tensor<1, dim> normal = s0.normal_vector(q);
                  const double         JxW    = s0.JxW(q) * thickness_scale();
                  const Tensor<2, dim> A =
                    0.5 * (interface::acoustic_tensor(*C[0], normal) +
                           interface::acoustic_tensor(*C[1], normal));
                  Tensor<1, dim> jump_u, traction_u;
                  for (unsigned int i = 0; i < n; ++i)
                    {
                      jumps[i] = face.jump(i, q);
                      mean_traction[i] =
                        0.5 * ((*C[face.side_of(i)]) * face.strain(i, q)) *
                        normal;
                      jump_u += local_u(i) * jumps[i];
                      traction_u += local_u(i) * mean_traction[i];
                      consistency_traction[i] = mean_traction[i];
                      const unsigned int side = face.side_of(i);
                      if (tangent_correction[side])
                        consistency_traction[i] -=
                          0.5 *
                          ((*tangent_correction[side])[side == 0 ? i : i - n0] *
                           normal);
                    }
                  traction_u -= stress_correction * normal;

                  FacePoint point;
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
                  add_face_point(point,
                                 interlaminar ? record : nullptr,
                                 q,
                                 update_states,
                                 (f && !du) ? &local_f : nullptr,
                                 want_matrix ? &local_K : nullptr);
                }
              if (f && du)
                local_K.vmult(local_f, local_du);
              if (f)
                hanging_constraints.distribute_local_to_global(
                  local_f, face.joint_dof_indices(), *f);
              if (K)
                constraints->distribute_local_to_global(
                  local_K, face.joint_dof_indices(), *K);
            }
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
      if (!has_discrete_region() || !interlaminar_law)
        return 0.;
      discretization::InterfaceValues<dim> face(
        *space, update_values | update_JxW_values | update_normal_vectors);
      Vector<double> local_c;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f_no : cell->face_indices())
            {
              // (Tied faces at the boundary: add_tie_opening().)
              if (cell->at_boundary(f_no))
                continue;
              const auto record =
                face_history.find({cell->active_cell_index(), f_no});
              if (record == face_history.end())
                continue;
              const FaceHistory &history = record->second;
              if (history.crack)
                continue;
              bool any = false;
              for (const auto &state : history.committed)
                any =
                  any || state.status == interface::InterfaceStatus::softening;
              if (!any)
                continue;
              face.reinit(cell, f_no);
              const auto        &s0 = face.side(0);
              const unsigned int n  = face.n_joint_dofs();
              local_c.reinit(n);
              for (unsigned int q = 0; q < s0.n_quadrature_points; ++q)
                {
                  const interface::InterfaceState &state = history.committed[q];
                  if (state.status != interface::InterfaceStatus::softening)
                    continue;
                  const Tensor<1, dim> m =
                    interface::opening_direction(s0.normal_vector(q),
                                                 state,
                                                 *interlaminar_law);
                  const double weight = history.area[q];
                  area += weight;
                  range += weight * (state.final_opening - state.onset_opening);
                  // Opening [[u]] = -jump (see interior_penalty()).
                  for (unsigned int i = 0; i < n; ++i)
                    local_c(i) -= weight * (face.jump(i, q) * m);
                }
              hanging_constraints.distribute_local_to_global(
                local_c, face.joint_dof_indices(), c);
            }
      add_tie_opening(c, area, range);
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
      for (const auto &face : face_history)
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
    std::array<double, 4>
    SolidModel<dim>::interface_statistics() const
    {
      double local[4] = {0., 0., 0., 0.}, global[4];
      for (const auto &face : face_history)
        for (unsigned int q = 0; q < face.second.committed.size(); ++q)
          {
            const auto &state = face.second.committed[q];
            local[0] += 1.;
            if (face.second.crack)
              local[3] += face.second.area[q];
            else if (state.status != interface::InterfaceStatus::bonded)
              local[1] += face.second.area[q];
            // Extrinsic laws book the energy of a fictitious penalty spring
            // at onset (onset_energy) that the intact coupling never
            // stored: the model's dissipation is the work from onset.
            const double fictitious =
              face_law(face.second).extrinsic() ? state.onset_energy : 0.;
            local[2] += (std::max(state.dissipated_energy - fictitious, 0.) +
                         state.friction_work) *
                        face.second.area[q];
          }
      Utilities::MPI::sum(local, comm, global);
      return {{global[0], global[1], global[2], global[3]}};
    }



    template void
    SolidModel<2>::interior_penalty(const VectorType &,
                                    const VectorType *,
                                    VectorType *,
                                    const AffineConstraints<double> *,
                                    TrilinosWrappers::SparseMatrix *,
                                    const bool) const;
    template void
    SolidModel<3>::interior_penalty(const VectorType &,
                                    const VectorType *,
                                    VectorType *,
                                    const AffineConstraints<double> *,
                                    TrilinosWrappers::SparseMatrix *,
                                    const bool) const;
    template std::vector<SolidModel<2>::InterfacePoint>
    SolidModel<2>::interface_points() const;
    template std::vector<SolidModel<3>::InterfacePoint>
    SolidModel<3>::interface_points() const;
    template std::array<double, 4>
    SolidModel<2>::interface_statistics() const;
    template std::array<double, 4>
    SolidModel<3>::interface_statistics() const;
    template void
    SolidModel<2>::rebuild_face_history(
      const interface::FaceHistoryTransfer<2> &);
    template void
    SolidModel<3>::rebuild_face_history(
      const interface::FaceHistoryTransfer<3> &);
    template unsigned int
    SolidModel<2>::face_number_on_neighbor(
      const DoFHandler<2>::active_cell_iterator &,
      const unsigned int);
    template unsigned int
    SolidModel<3>::face_number_on_neighbor(
      const DoFHandler<3>::active_cell_iterator &,
      const unsigned int);
    template bool
    SolidModel<2>::is_canonical_face(
      const DoFHandler<2>::active_cell_iterator &,
      const unsigned int);
    template bool
    SolidModel<3>::is_canonical_face(
      const DoFHandler<3>::active_cell_iterator &,
      const unsigned int);
    template double
    SolidModel<2>::process_zone_opening(VectorType &, double *) const;
    template double
    SolidModel<3>::process_zone_opening(VectorType &, double *) const;
  } // namespace solver
} // namespace plyfrac
