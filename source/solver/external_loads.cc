#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/external_loads.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/hp/fe_values.h>
#include <deal.II/lac/vector.h>

#include <algorithm>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    template <int dim>
    void
    ExternalLoads<dim>::setup(const LoadingParameters<dim>       &loading,
                              const discretization::FESpace<dim> &fe_space,
                              const AffineConstraints<double>    &hanging,
                              const double   thickness_scale,
                              const MPI_Comm communicator)
    {
      space       = &fe_space;
      constraints = &hanging;
      thickness   = thickness_scale;
      comm        = communicator;
      loads.clear();
      for (const auto &load : loading.point_loads)
        add_point_load(load);
      for (const auto &load : loading.patch_loads)
        add_patch_load(load);
      for (const auto &load : loading.traction_loads)
        add_traction_load(load);
      for (const auto &load : loading.body_forces)
        add_body_force(load);
    }



    template <int dim>
    void
    ExternalLoads<dim>::add_loads(const double t, VectorType &f) const
    {
      for (const Load &load : loads)
        f.add(load.history.value_continued(t, history_turn), load.vector);
    }



    template <int dim>
    void
    ExternalLoads<dim>::add(const discretization::Evaluation &evaluation)
    {
      if (evaluation.mode != discretization::Evaluation::Mode::external_force)
        return;
      add_loads(evaluation.time, *evaluation.f);
    }



    template <int dim>
    Tensor<1, dim>
    ExternalLoads<dim>::total(const double t) const
    {
      Tensor<1, dim> sum;
      for (const Load &load : loads)
        sum += load.history.value_continued(t, history_turn) * load.total;
      return sum;
    }



    template <int dim>
    typename ExternalLoads<dim>::Load &
    ExternalLoads<dim>::new_load(const TimeFunction &history)
    {
      loads.emplace_back();
      Load &load = loads.back();
      load.vector.reinit(space->locally_owned_dofs,
                         space->locally_relevant_dofs,
                         comm);
      load.history = history;
      return load;
    }



    template <int dim>
    void
    ExternalLoads<dim>::add_point_load(const PointLoad<dim> &point)
    {
      Load &load = new_load(point.history);
      load.total = point.force;
      // The nearest vertex: every rank proposes its nearest vertex of an
      // owned cell, the globally nearest one wins (ties to the lowest rank).
      double                                         best = 1e300;
      typename DoFHandler<dim>::active_cell_iterator best_cell;
      unsigned int                                   best_vertex = 0;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            {
              const double d = cell->vertex(v).distance(point.position);
              if (d < best - 1e-12)
                {
                  best        = d;
                  best_cell   = cell;
                  best_vertex = v;
                }
            }
      const double global_best = Utilities::MPI::min(best, comm);
      // Outside the body: farther from every vertex than a cell is wide.
      double widest = 0.;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          widest = std::max(widest, cell->diameter());
      widest = Utilities::MPI::max(widest, comm);
      if (global_best > widest)
        throw InputError(point.section,
                         "Position",
                         "lies " + std::to_string(global_best) +
                           " mm from the nearest mesh vertex, outside the "
                           "body");
      const unsigned int my_rank   = Utilities::MPI::this_mpi_process(comm);
      const unsigned int candidate = (best <= global_best * (1. + 1e-12) + 1e-14
                                        ? my_rank
                                        : numbers::invalid_unsigned_int);
      const unsigned int winner    = Utilities::MPI::min(candidate, comm);
      if (winner == my_rank)
        {
          // The node of that cell at the vertex (FE_Q and FE_DGQ).
          const auto                          &fe = best_cell->get_fe();
          std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
          best_cell->get_dof_indices(cell_dofs);
          const Point<dim> vertex =
            GeometryInfo<dim>::unit_cell_vertex(best_vertex);
          for (unsigned int i = 0; i < cell_dofs.size(); ++i)
            if (fe.get_unit_support_points()[i].distance(vertex) < 1e-12)
              load.vector(cell_dofs[i]) +=
                point.force[fe.system_to_component_index(i).first];
        }
      load.vector.compress(VectorOperation::add);
    }



    template <int dim>
    void
    ExternalLoads<dim>::add_patch_load(const PatchLoad<dim> &patch)
    {
      const auto in_patch = [&](const Point<dim> &c) {
        for (unsigned int d = 0; d < dim; ++d)
          if (std::abs(c[d] - patch.center[d]) >
              0.5 * patch.size[d] * (1. + 1e-12))
            return false;
        return true;
      };
      hp::FEFaceValues<dim> hp_face(space->mapping,
                                    space->fe,
                                    space->face_quadrature,
                                    update_values | update_JxW_values);
      const auto            patch_faces = [&](const auto &action) {
        for (const auto &cell : space->dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  static_cast<int>(cell->face(f)->boundary_id()) ==
                    patch.boundary &&
                  in_patch(cell->face(f)->center()))
                {
                  hp_face.reinit(cell, f);
                  action(cell, hp_face.get_present_fe_values());
                }
      };
      double area = 0.;
      patch_faces([&](const auto &, const FEFaceValuesBase<dim> &fv) {
        for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
          area += fv.JxW(q) * thickness;
      });
      area = Utilities::MPI::sum(area, comm);
      if (!(area > 0.))
        throw InputError(patch.section,
                         "Patch center",
                         "no face of boundary id " +
                           std::to_string(patch.boundary) +
                           " has its centre inside the patch box");

      Load &load = new_load(patch.history);
      load.total = patch.force;
      const FEValuesExtractors::Vector     displacement(0);
      const Tensor<1, dim>                 traction = patch.force / area;
      std::vector<types::global_dof_index> dofs;
      Vector<double>                       local;
      patch_faces([&](const auto &cell, const FEFaceValuesBase<dim> &fv) {
        const unsigned int n = fv.dofs_per_cell;
        local.reinit(n);
        for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
          for (unsigned int i = 0; i < n; ++i)
            local(i) +=
              traction * fv[displacement].value(i, q) * fv.JxW(q) * thickness;
        dofs.resize(n);
        cell->get_dof_indices(dofs);
        constraints->distribute_local_to_global(local, dofs, load.vector);
      });
      load.vector.compress(VectorOperation::add);
    }



    template <int dim>
    void
    ExternalLoads<dim>::add_traction_load(const TractionLoad<dim> &traction)
    {
      Load                                &load = new_load(traction.history);
      hp::FEFaceValues<dim>                hp_face(space->mapping,
                                    space->fe,
                                    space->face_quadrature,
                                    update_values | update_JxW_values |
                                      update_quadrature_points);
      const FEValuesExtractors::Vector     displacement(0);
      std::vector<types::global_dof_index> dofs;
      Vector<double>                       local, value(dim);
      double                               area = 0.;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                static_cast<int>(cell->face(f)->boundary_id()) ==
                  traction.boundary)
              {
                hp_face.reinit(cell, f);
                const auto        &fv = hp_face.get_present_fe_values();
                const unsigned int n  = fv.dofs_per_cell;
                local.reinit(n);
                for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
                  {
                    traction.traction->vector_value(fv.quadrature_point(q),
                                                    value);
                    Tensor<1, dim> t;
                    for (unsigned int d = 0; d < dim; ++d)
                      t[d] = value(d);
                    const double dA = fv.JxW(q) * thickness;
                    load.total += dA * t;
                    area += dA;
                    for (unsigned int i = 0; i < n; ++i)
                      local(i) += t * fv[displacement].value(i, q) * dA;
                  }
                dofs.resize(n);
                cell->get_dof_indices(dofs);
                constraints->distribute_local_to_global(local,
                                                        dofs,
                                                        load.vector);
              }
      load.vector.compress(VectorOperation::add);
      load.total = Utilities::MPI::sum(load.total, comm);
      if (!(Utilities::MPI::sum(area, comm) > 0.))
        throw InputError(traction.section,
                         "Boundary id",
                         "no boundary face has id " +
                           std::to_string(traction.boundary));
    }



    template <int dim>
    void
    ExternalLoads<dim>::add_body_force(const BodyForce<dim> &body)
    {
      Load                                &load = new_load(body.history);
      hp::FEValues<dim>                    hp_values(space->mapping,
                                  space->fe,
                                  space->quadrature,
                                  update_values | update_JxW_values);
      const FEValuesExtractors::Vector     displacement(0);
      std::vector<types::global_dof_index> dofs;
      Vector<double>                       local;
      double                               volume = 0.;
      for (const auto &cell : space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            hp_values.reinit(cell);
            const auto        &v = hp_values.get_present_fe_values();
            const unsigned int n = v.dofs_per_cell;
            local.reinit(n);
            for (unsigned int q = 0; q < v.n_quadrature_points; ++q)
              {
                volume += v.JxW(q) * thickness;
                for (unsigned int i = 0; i < n; ++i)
                  local(i) += body.density * v[displacement].value(i, q) *
                              v.JxW(q) * thickness;
              }
            dofs.resize(n);
            cell->get_dof_indices(dofs);
            constraints->distribute_local_to_global(local, dofs, load.vector);
          }
      load.vector.compress(VectorOperation::add);
      load.total = Utilities::MPI::sum(volume, comm) * body.density;
    }



    template class ExternalLoads<2>;
    template class ExternalLoads<3>;
  } // namespace solver
} // namespace plyfrac
