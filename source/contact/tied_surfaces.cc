#include <plyfrac/base/input_error.h>
#include <plyfrac/contact/contact_search.h>
#include <plyfrac/contact/tied_surfaces.h>
#include <plyfrac/discretization/face_topology.h>
#include <plyfrac/interface/face_point_kernel.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/sparsity_tools.h>

#include <algorithm>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <map>
#include <set>

namespace plyfrac
{
  namespace contact
  {
    using namespace dealii;

    namespace
    {
      /// A tied point's question to the rank that owns its partner face.
      template <int dim>
      struct TieRequest
      {
        FaceId       face;
        double       x[dim];
        unsigned int point;

        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &face &x &point;
        }
      };

      /// The partner cell's answer: its DoFs and shape functions at the
      /// closest point.
      template <int dim>
      struct TieReply
      {
        unsigned int                         point = 0;
        std::vector<types::global_dof_index> dofs;
        std::vector<Tensor<1, dim>>          values;
        std::vector<SymmetricTensor<2, dim>> strains;
        std::vector<unsigned char>           components;
        std::vector<Tensor<1, dim>>          gradients;
        SymmetricTensor<4, dim>              stiffness;
        double                               width    = 0.;
        unsigned int                         ply      = 0;
        bool                                 discrete = false;

        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &point &dofs &values &strains &components &gradients &stiffness
            &width &ply &discrete;
        }
      };

      /// Whether boundary ids a and b are a tied pair (either order).
      bool
      tied_pair(
        const std::vector<std::pair<types::boundary_id, types::boundary_id>>
                                &pairs,
        const types::boundary_id a,
        const types::boundary_id b)
      {
        for (const auto &pair : pairs)
          if ((pair.first == a && pair.second == b) ||
              (pair.first == b && pair.second == a))
            return true;
        return false;
      }

      /// The unit point of @p x in @p cell, on its face @p f.
      template <int dim, typename Iterator>
      Point<dim>
      unit_point_on_face(const Mapping<dim> &mapping,
                         const Iterator     &cell,
                         const unsigned int  f,
                         const Point<dim>   &x)
      {
        Point<dim> p;
        try
          {
            p = mapping.transform_real_to_unit_cell(cell, x);
          }
        catch (const typename Mapping<dim>::ExcTransformationFailed &)
          {
            p = StaticMappingQ1<dim>::mapping.transform_real_to_unit_cell(cell,
                                                                          x);
          }
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = std::clamp(p[d], 0., 1.);
        p[f / 2] = (f % 2 == 0 ? 0. : 1.);
        return p;
      }
    } // namespace



    template <int dim>
    TiedSurfaces<dim>::TiedSurfaces(
      const MPI_Comm                                  comm,
      const discretization::FESpace<dim>             &space,
      const AffineConstraints<double>                &hanging,
      const ContactParameters<dim>                   &parameters,
      const discretization::DiscreteRegionParameters &discrete,
      const interface::InterlaminarParameters        &interlaminar,
      const unsigned int                              degree,
      const double                                    thickness_scale,
      const discretization::CellCouplingData<dim>    &coupling,
      interface::InterfaceRegistry<dim>              &registry,
      const std::map<types::global_dof_index, int>   &dirichlet_dofs)
        : comm(comm)
        , space(space)
        , hanging_constraints(hanging)
        , parameters(parameters)
        , discrete(discrete)
        , interlaminar_parameters(interlaminar)
        , degree(degree)
        , thickness_scale(thickness_scale)
        , coupling(coupling)
        , registry(registry)
        , dirichlet_dofs(dirichlet_dofs)
    {}



    template <int dim>
    void
    TiedSurfaces<dim>::setup()
    {
      tied_faces.clear();
      remote_constraints.clear();
      partitioner.reset();
      n_tied                 = 0;
      n_tied_remote          = 0;
      const auto &tied_pairs = parameters.tied;
      if (tied_pairs.empty())
        return;

      // The finer surface of each pair (smaller mean face measure, all
      // ranks) carries the tied points.
      std::map<types::boundary_id, std::array<double, 2>> measure;
      for (const auto &pair : tied_pairs)
        {
          measure[pair.first]  = {{0., 0.}};
          measure[pair.second] = {{0., 0.}};
        }
      double largest = 0.;
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f) &&
                measure.count(cell->face(f)->boundary_id()) != 0)
              {
                auto &m = measure[cell->face(f)->boundary_id()];
                m[0] += cell->face(f)->measure();
                m[1] += 1.;
                largest = std::max(largest, cell->face(f)->diameter());
              }
      for (auto &[id, m] : measure)
        {
          m[0] = Utilities::MPI::sum(m[0], comm);
          m[1] = Utilities::MPI::sum(m[1], comm);
          if (m[1] == 0.)
            throw InputError("Contact",
                             "Tied surfaces",
                             "boundary id " + std::to_string(id) +
                               " has no boundary faces");
        }
      largest = Utilities::MPI::max(largest, comm);
      std::set<types::boundary_id> side0_ids;
      for (const auto &pair : tied_pairs)
        {
          const auto &a = measure[pair.first], &b = measure[pair.second];
          side0_ids.insert(a[0] / a[1] <= b[0] / b[1] ? pair.first
                                                      : pair.second);
        }

      // The tied faces on the reference configuration.
      std::vector<ContactFace<dim>> faces;
      std::map<types::global_cell_index,
               typename DoFHandler<dim>::active_cell_iterator>
        owned_cells;
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f) &&
                measure.count(cell->face(f)->boundary_id()) != 0)
              {
                std::vector<Point<dim>> vertices;
                for (unsigned int v = 0;
                     v < GeometryInfo<dim>::vertices_per_face;
                     ++v)
                  vertices.push_back(cell->vertex(
                    GeometryInfo<dim>::face_to_cell_vertices(f, v)));
                ContactFace<dim> face(cell->global_active_cell_index() * 2 *
                                          dim +
                                        f,
                                      cell->face(f)->boundary_id(),
                                      vertices);
                face.orient(cell->face(f)->center() - cell->center());
                faces.push_back(face);
                owned_cells[cell->global_active_cell_index()] = cell;
              }
      typename ContactSearch<dim>::AdditionalData data;
      data.both_sides              = true;
      const double       tolerance = parameters.tie_tolerance;
      ContactSearch<dim> search(comm,
                                std::max(2. * tolerance, 1e-3 * largest),
                                data);
      search.set_exclusion(
        [&tied_pairs](const ContactFace<dim> &a, const ContactFace<dim> &b) {
          return !tied_pair(tied_pairs, a.body, b.body);
        });
      search.search(faces);

      // Side 0: every Gauss point of the finer surface asks the owner of
      // the closest partner face for its cell's shape functions there.
      const FEValuesExtractors::Vector                     displacement(0);
      std::map<unsigned int, std::vector<TieRequest<dim>>> requests;
      std::vector<std::pair<unsigned int, unsigned int>>   point_address;
      std::uint64_t                                        missing  = 0;
      std::uint64_t                                        n_remote = 0;
      const auto &pairs = search.pairs();
      for (std::size_t begin = 0; begin < pairs.size();)
        {
          std::size_t end = begin;
          while (end < pairs.size() &&
                 pairs[end].local_face == pairs[begin].local_face)
            ++end;
          const ContactFace<dim> &own = faces[pairs[begin].local_face];
          if (side0_ids.count(own.body) == 0)
            {
              begin = end;
              continue;
            }
          TiedFace tied;
          tied.cell                   = owned_cells.at(own.id / (2 * dim));
          tied.face_no                = own.id % (2 * dim);
          const unsigned int fe_index = tied.cell->active_fe_index();
          FEFaceValues<dim>  side(space.mapping[fe_index],
                                 space.fe[fe_index],
                                 space.face_quadrature[fe_index],
                                 update_values | update_gradients |
                                   update_quadrature_points |
                                   update_JxW_values | update_normal_vectors);
          side.reinit(tied.cell, tied.face_no);
          const unsigned int n0 = space.fe[fe_index].n_dofs_per_cell();
          std::vector<types::global_dof_index> dofs(n0);
          tied.cell->get_dof_indices(dofs);
          for (unsigned int q = 0; q < side.n_quadrature_points; ++q)
            {
              const Point<dim> x = side.quadrature_point(q);
              Projection<dim>  best;
              std::size_t      partner = end;
              for (std::size_t k = begin; k < end; ++k)
                {
                  const auto projection =
                    project_point(x, search.partner(pairs[k]));
                  if (projection.distance < best.distance)
                    {
                      best    = projection;
                      partner = k;
                    }
                }
              if (!(best.distance <= tolerance))
                {
                  ++missing;
                  continue;
                }
              TiePoint point;
              point.dofs    = dofs;
              point.n_side0 = n0;
              for (unsigned int i = 0; i < n0; ++i)
                {
                  point.values.push_back(side[displacement].value(i, q));
                  point.strains.push_back(
                    side[displacement].symmetric_gradient(i, q));
                  const unsigned int c =
                    space.fe[fe_index].system_to_component_index(i).first;
                  point.components.push_back(c);
                  point.gradients.push_back(
                    side[displacement].gradient(i, q)[c]);
                }
              point.h      = interface::width_across(tied.cell, tied.face_no);
              point.normal = side.normal_vector(q);
              point.JxW    = side.JxW(q) * thickness_scale;
              TieRequest<dim> request;
              request.face = pairs[partner].partner_id;
              for (unsigned int d = 0; d < dim; ++d)
                request.x[d] = x[d];
              request.point = point_address.size();
              requests[pairs[partner].partner_rank].push_back(request);
              if (pairs[partner].partner_rank !=
                  Utilities::MPI::this_mpi_process(comm))
                ++n_remote;
              point_address.emplace_back(tied_faces.size(), tied.points.size());
              tied.points.push_back(point);
            }
          tied_faces.push_back(tied);
          begin = end;
        }
      // Points of side 0 faces without any partner face in the search.
      std::set<FaceId> with_pairs;
      for (const auto &pair : pairs)
        with_pairs.insert(pair.local_id);
      for (const auto &face : faces)
        if (side0_ids.count(face.body) != 0 && with_pairs.count(face.id) == 0)
          {
            const auto &cell = owned_cells.at(face.id / (2 * dim));
            missing += space.face_quadrature[cell->active_fe_index()].size();
          }
      missing = Utilities::MPI::sum(missing, comm);
      if (missing > 0)
        throw InputError("Contact",
                         "Tie tolerance",
                         std::to_string(missing) +
                           " Gauss point(s) of the tied surfaces lie farther "
                           "than " +
                           std::to_string(tolerance) +
                           " mm from their partner surface");

      // Side 1: the partner cells answer with their DoFs, shape functions
      // at the closest point, stiffness, and the constraints of their DoFs.
      using Reply =
        std::pair<std::vector<TieReply<dim>>, std::vector<RemoteConstraint>>;
      const auto incoming = Utilities::MPI::some_to_some(comm, requests);
      std::map<unsigned int, Reply> replies;
      for (const auto &[rank, list] : incoming)
        {
          Reply                            &reply = replies[rank];
          std::set<types::global_dof_index> sent;
          for (const TieRequest<dim> &request : list)
            {
              const auto &cell     = owned_cells.at(request.face / (2 * dim));
              const unsigned int f = request.face % (2 * dim);
              Point<dim>         x;
              for (unsigned int d = 0; d < dim; ++d)
                x[d] = request.x[d];
              const auto      &mapping = space.mapping[cell->active_fe_index()];
              const Point<dim> p = unit_point_on_face(mapping, cell, f, x);
              FEValues<dim>    values(mapping,
                                   cell->get_fe(),
                                   Quadrature<dim>(p),
                                   update_values | update_gradients);
              values.reinit(cell);
              TieReply<dim> answer;
              answer.point = request.point;
              answer.dofs.resize(cell->get_fe().n_dofs_per_cell());
              cell->get_dof_indices(answer.dofs);
              for (unsigned int i = 0; i < answer.dofs.size(); ++i)
                {
                  answer.values.push_back(values[displacement].value(i, 0));
                  answer.strains.push_back(
                    values[displacement].symmetric_gradient(i, 0));
                  const unsigned int c =
                    cell->get_fe().system_to_component_index(i).first;
                  answer.components.push_back(c);
                  answer.gradients.push_back(
                    values[displacement].gradient(i, 0)[c]);
                }
              answer.stiffness = coupling.stiffness[cell->active_cell_index()];
              answer.width     = interface::width_across(cell, f);
              answer.ply       = cell->material_id();
              answer.discrete  = space.discrete(cell);
              // The constraints of its DoFs and of their masters.
              std::vector<types::global_dof_index> todo = answer.dofs;
              for (const auto dof : answer.dofs)
                if (const auto *entries =
                      hanging_constraints.get_constraint_entries(dof))
                  for (const auto &entry : *entries)
                    todo.push_back(entry.first);
              for (const auto dof : todo)
                if (sent.insert(dof).second)
                  {
                    RemoteConstraint line;
                    line.dof       = dof;
                    line.dirichlet = dirichlet_dofs.count(dof) != 0;
                    if (const auto *entries =
                          hanging_constraints.get_constraint_entries(dof))
                      line.entries = *entries;
                    reply.second.push_back(line);
                  }
              reply.first.push_back(std::move(answer));
            }
        }
      const auto answers = Utilities::MPI::some_to_some(comm, replies);

      // The partner halves of the points, the tie ghosts and constraints.
      IndexSet ghosts = space.locally_relevant_dofs;
      for (const auto &[rank, reply] : answers)
        {
          for (const TieReply<dim> &answer : reply.first)
            {
              const auto &address = point_address[answer.point];
              TiedFace   &tied    = tied_faces[address.first];
              TiePoint   &point   = tied.points[address.second];
              point.dofs.insert(point.dofs.end(),
                                answer.dofs.begin(),
                                answer.dofs.end());
              point.values.insert(point.values.end(),
                                  answer.values.begin(),
                                  answer.values.end());
              point.strains.insert(point.strains.end(),
                                   answer.strains.begin(),
                                   answer.strains.end());
              point.components.insert(point.components.end(),
                                      answer.components.begin(),
                                      answer.components.end());
              point.gradients.insert(point.gradients.end(),
                                     answer.gradients.begin(),
                                     answer.gradients.end());
              point.partner_stiffness = answer.stiffness;
              point.partner_ply       = answer.ply;
              point.h                 = std::min(point.h, answer.width);
              tied.bonded             = registry.interlaminar_law() &&
                            space.discrete(tied.cell) && answer.discrete &&
                            answer.ply != tied.cell->material_id();
            }
          for (const RemoteConstraint &line : reply.second)
            {
              remote_constraints.push_back(line);
              ghosts.add_index(line.dof);
              for (const auto &entry : line.entries)
                ghosts.add_index(entry.first);
            }
        }
      ghosts.compress();
      partitioner =
        std::make_shared<Utilities::MPI::Partitioner>(space.locally_owned_dofs,
                                                      ghosts,
                                                      comm);
      tie_u.reinit(partitioner);
      tie_du.reinit(partitioner);
      tie_f.reinit(partitioner);

      tie_hanging.clear();
      tie_hanging.reinit(ghosts);
      for (const auto &line : hanging_constraints.get_lines())
        {
          tie_hanging.add_line(line.index);
          tie_hanging.add_entries(line.index, line.entries);
        }
      for (const RemoteConstraint &line : remote_constraints)
        if (!line.entries.empty() && !tie_hanging.is_constrained(line.dof))
          {
            tie_hanging.add_line(line.dof);
            tie_hanging.add_entries(line.dof, line.entries);
          }
      tie_hanging.close();

      // The bonded faces' interface records, like those of shared faces.
      std::uint64_t n_points = 0;
      for (const TiedFace &tied : tied_faces)
        {
          n_points += tied.points.size();
          if (!tied.bonded)
            continue;
          const unsigned int fe_index = tied.cell->active_fe_index();
          FEFaceValues<dim>  side(space.mapping[fe_index],
                                 space.fe[fe_index],
                                 space.face_quadrature[fe_index],
                                 update_quadrature_points | update_JxW_values |
                                   update_normal_vectors);
          side.reinit(tied.cell, tied.face_no);
          interface::FaceRecord<dim> record;
          record.tied           = true;
          const bool precracked = interlaminar_parameters.in_initial_crack(
            tied.cell->face(tied.face_no)->center());
          record.committed.assign(
            side.n_quadrature_points,
            precracked ? registry.interlaminar_law()->failed_state()
                       : registry.interlaminar_law()->initial_state());
          record.fill(side, thickness_scale);
          registry[{tied.cell->active_cell_index(), tied.face_no}] =
            std::move(record);
        }
      n_tied        = Utilities::MPI::sum(n_points, comm);
      n_tied_remote = Utilities::MPI::sum(n_remote, comm);
    }



    template <int dim>
    AffineConstraints<double>
    TiedSurfaces<dim>::extended_constraints(
      const AffineConstraints<double> &constraints) const
    {
      IndexSet lines = partitioner->locally_owned_range();
      lines.add_indices(partitioner->ghost_indices());
      AffineConstraints<double> extended(lines);
      for (const auto &line : constraints.get_lines())
        {
          extended.add_line(line.index);
          extended.add_entries(line.index, line.entries);
          extended.set_inhomogeneity(line.index, line.inhomogeneity);
        }
      // The partner DoFs' lines (homogeneous, as the Newton constraints).
      for (const RemoteConstraint &line : remote_constraints)
        if (!extended.is_constrained(line.dof) &&
            (line.dirichlet || !line.entries.empty()))
          {
            extended.add_line(line.dof);
            if (!line.dirichlet)
              extended.add_entries(line.dof, line.entries);
          }
      extended.close();
      return extended;
    }



    template <int dim>
    void
    TiedSurfaces<dim>::add_sparsity(
      const AffineConstraints<double> &constraints,
      DynamicSparsityPattern          &dsp) const
    {
      if (!partitioner)
        return;
      const AffineConstraints<double> extended =
        extended_constraints(constraints);
      for (const TiedFace &tied : tied_faces)
        for (const TiePoint &point : tied.points)
          {
            std::vector<types::global_dof_index> dofs = point.dofs;
            extended.add_entries_local_to_global(dofs, dsp, false);
          }
    }



    template <int dim>
    void
    TiedSurfaces<dim>::add(const discretization::Evaluation &evaluation)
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
      if (!partitioner)
        return;
      tie_u.copy_locally_owned_data_from(u);
      tie_u.update_ghost_values();
      if (du)
        {
          tie_du.copy_locally_owned_data_from(*du);
          tie_du.update_ghost_values();
        }
      if (f)
        tie_f = 0.;
      AffineConstraints<double> extended;
      if (K)
        extended = extended_constraints(*constraints);
      const bool                  want_matrix = (K || du);
      const double                eta         = discrete.penalty_factor(degree);
      Vector<double>              local_u, local_du, local_f;
      FullMatrix<double>          local_K;
      std::vector<Tensor<1, dim>> jumps, mean_traction, consistency_traction;
      // Finite kinematics, except the elastic operator (linear in u).
      const bool finite =
        finite_kinematics &&
        evaluation.mode != discretization::Evaluation::Mode::elastic_operator;
      for (const TiedFace &tied : tied_faces)
        {
          const unsigned int cell_index = tied.cell->active_cell_index();
          interface::FaceRecord<dim> *record =
            tied.bonded ? &registry.at({cell_index, tied.face_no}) : nullptr;
          for (unsigned int q = 0; q < tied.points.size(); ++q)
            {
              const TiePoint                &tie  = tied.points[q];
              const unsigned int             n    = tie.dofs.size();
              const Tensor<1, dim>          &unit = tie.normal;
              const SymmetricTensor<4, dim> &C0 =
                coupling.stiffness[cell_index];
              const SymmetricTensor<4, dim> &C1 = tie.partner_stiffness;
              local_u.reinit(n);
              local_du.reinit(n);
              jumps.resize(n);
              mean_traction.resize(n);
              Tensor<1, dim> jump_u, traction_u;
              for (unsigned int i = 0; i < n; ++i)
                {
                  const bool side0 = i < tie.n_side0;
                  local_u(i)       = tie_u(tie.dofs[i]);
                  if (du)
                    local_du(i) = tie_du(tie.dofs[i]);
                  jumps[i] = side0 ? tie.values[i] : -tie.values[i];
                  mean_traction[i] =
                    0.5 * ((side0 ? C0 : C1) * tie.strains[i]) * unit;
                  jump_u += local_u(i) * jumps[i];
                  traction_u += local_u(i) * mean_traction[i];
                }
              // Finite kinematics: the flux {P} N of the two cells' elastic
              // S = C E (the tie's flux is elastic, as in small strain).
              Tensor<2, dim> mean_deformation;
              if (finite)
                {
                  const SymmetricTensor<4, dim>              *C[2] = {&C0, &C1};
                  const std::vector<SymmetricTensor<2, dim>> *no_correction[2] =
                    {nullptr, nullptr};
                  consistency_traction.resize(n);
                  interface::finite_consistency_flux<dim>(local_u,
                                                          tie.n_side0,
                                                          tie.components.data(),
                                                          tie.gradients.data(),
                                                          C,
                                                          {},
                                                          no_correction,
                                                          unit,
                                                          traction_u,
                                                          consistency_traction,
                                                          mean_deformation);
                }
              interface::FacePoint<dim> point;
              point.n             = n;
              point.jumps         = &jumps;
              point.mean_traction = &mean_traction;
              point.consistency_traction =
                finite ? &consistency_traction : &mean_traction;
              point.normal     = unit;
              point.jump_u     = jump_u;
              point.traction_u = traction_u;
              point.A          = 0.5 * (interface::acoustic_tensor(C0, unit) +
                               interface::acoustic_tensor(C1, unit));
              point.penalty    = eta / tie.h;
              point.JxW        = tie.JxW;
              // Next to inelastic plies: as on DE faces (the tie's flux
              // is the elastic one of both cells).
              const bool inelastic_face =
                coupling.inelastic(tied.cell) ||
                coupling.inelastic_ply[tie.partner_ply];
              const bool secant_known =
                coupling.symmetry_weight.size() ==
                space.dof_handler.get_triangulation().n_active_cells();
              const interface::FaceTermWeights weights =
                interface::face_term_weights(
                  inelastic_face,
                  penalty_only_inelastic_faces,
                  update_states || want_matrix,
                  evaluation.formulation.secant_face_symmetry,
                  secant_known ? coupling.symmetry_weight[cell_index] : -1.);
              point.symmetry_weight    = weights.symmetry;
              point.consistency_weight = weights.consistency;
              if (finite)
                {
                  point.mean_deformation = &mean_deformation;
                  point.components       = tie.components.data();
                  point.gradients        = tie.gradients.data();
                  point.objective = evaluation.formulation.objective_face_terms;
                }
              if (f)
                local_f.reinit(n);
              if (want_matrix)
                local_K.reinit(n, n);
              interface::add_face_point(
                point,
                registry,
                record,
                q,
                update_states,
                evaluation.formulation.hold_softening_branches,
                (f && !du) ? &local_f : nullptr,
                want_matrix ? &local_K : nullptr);
              if (f && du)
                local_K.vmult(local_f, local_du);
              if (f)
                tie_hanging.distribute_local_to_global(local_f,
                                                       tie.dofs,
                                                       tie_f);
              if (K)
                extended.distribute_local_to_global(local_K, tie.dofs, *K);
            }
        }
      if (f)
        {
          tie_f.compress(VectorOperation::add);
          for (unsigned int i = 0; i < tie_f.locally_owned_size(); ++i)
            f->local_element(i) += tie_f.local_element(i);
        }
    }



    template <int dim>
    void
    TiedSurfaces<dim>::add_process_zone_opening(const VectorType &u,
                                                VectorType       &c,
                                                double           &area,
                                                double           &range) const
    {
      if (!partitioner)
        return;
      if (finite_kinematics)
        {
          tie_u.copy_locally_owned_data_from(u);
          tie_u.update_ghost_values();
        }
      tie_f = 0.;
      Vector<double> local_c;
      for (const TiedFace &tied : tied_faces)
        {
          if (!tied.bonded)
            continue;
          const interface::FaceRecord<dim> &record =
            registry.at({tied.cell->active_cell_index(), tied.face_no});
          for (unsigned int q = 0; q < tied.points.size(); ++q)
            {
              const interface::InterfaceState &state = record.committed[q];
              if (state.status != interface::InterfaceStatus::softening)
                continue;
              const TiePoint &tie = tied.points[q];
              // Finite kinematics: the mean deformation of the two cells.
              Tensor<2, dim> mean_deformation = unit_symmetric_tensor<dim>();
              for (unsigned int i = 0; finite_kinematics && i < tie.dofs.size();
                   ++i)
                mean_deformation[tie.components[i]] +=
                  0.5 * tie_u(tie.dofs[i]) * tie.gradients[i];
              const Tensor<1, dim> m =
                interface::opening_direction(record.normal[q],
                                             state,
                                             *registry.interlaminar_law(),
                                             finite_kinematics
                                               ? &mean_deformation
                                               : nullptr);
              const double weight = record.area[q];
              area += weight;
              range += weight * (state.final_opening - state.onset_opening);
              // Opening [[u]] = u_1 - u_0.
              local_c.reinit(tie.dofs.size());
              for (unsigned int i = 0; i < tie.dofs.size(); ++i)
                local_c(i) =
                  (i < tie.n_side0 ? -weight : weight) * (tie.values[i] * m);
              tie_hanging.distribute_local_to_global(local_c, tie.dofs, tie_f);
            }
        }
      tie_f.compress(VectorOperation::add);
      for (unsigned int i = 0; i < tie_f.locally_owned_size(); ++i)
        c.local_element(i) += tie_f.local_element(i);
    }



    template class TiedSurfaces<2>;
    template class TiedSurfaces<3>;
  } // namespace contact
} // namespace plyfrac
