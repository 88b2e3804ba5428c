#include <plyfrac/solver/bulk_plies.h>

#include <deal.II/dofs/dof_handler.h>

#include <cmath>
#include <utility>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    template <int dim>
    material::MaterialResponse
    BulkPlies<dim>::point_stress(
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
      if (!inelastic_material[material_index])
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
      // A residual at a point that stays elastic: the model's stress-only
      // path (bit for bit the update below), unless a crack may run into
      // the cell.
      if (!tangent && !frozen_normal &&
          !(embeds_cracks(material_index) && crack_near_cell[cell_index]) &&
          material::elastic_point_stress<dim>(*models[material_index],
                                              point_rotation[k],
                                              parameters.assumption,
                                              strain,
                                              old_state,
                                              new_state,
                                              h,
                                              stress))
        return material::MaterialResponse();
      // An intact point of a cell that a neighbour's crack crosses: the
      // crack runs on when the traction on its plane reaches the crack's
      // strength (or the criterion fails); the material reads the plane's
      // normal from the state (SmearedCrackMaterial::onset_index()).
      // (A copy of old_state only where a crack runs: most points are
      // intact and far from one.)
      material::MaterialState running_base;
      Eigen::Vector3d         running_normal;
      bool                    running = false;
      if (!frozen_normal && old_state.failure_mode == 0 &&
          embeds_cracks(material_index) && crack_near_cell[cell_index])
        {
          const discretization::CrackPlane<dim> plane =
            embedded_crack_plane(cell, q, nullptr, false);
          if (plane.valid)
            {
              Eigen::Vector3d m = Eigen::Vector3d::Zero();
              for (unsigned int d = 0; d < dim; ++d)
                m[d] = plane.normal[d];
              running_normal            = point_rotation[k].R.transpose() * m;
              running_base              = old_state;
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
                          space.mapping[fe_index],
                          space.quadrature[fe_index],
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
        embedded_base = running ? running_base : old_state;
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
      material::PointResponse<dim> r = evaluate(frozen_embedding ? embedded_base
                                                : running        ? running_base
                                                                 : old_state,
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
      return std::move(r.material);
    }



    template <int dim>
    bool
    BulkPlies<dim>::embeds_cracks(const unsigned int material_index) const
    {
      return parameters.degree == 1 && models[material_index]->places_cracks();
    }



    template <int dim>
    bool
    BulkPlies<dim>::state_crack_plane(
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
    BulkPlies<dim>::embedded_crack_plane(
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
      const double angle                = parameters.ply_of(cell).angle;
      const auto   for_each_crack_plane = [&](const auto &other,
                                            const auto &stop) {
        if (!other->is_locally_owned() ||
            !inelastic_material[parameters.ply_of(other).material] ||
            parameters.ply_of(other).angle != angle)
          return false;
        const unsigned int n = other->active_cell_index();
        if (!crack_in_cell[n])
          return false;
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
      for (unsigned int p = 0; p < n_q_points && crack_in_cell[c]; ++p)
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
        if (crack_near_cell[c])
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
      // The cells with a crack, in the order of the active cells.
      for (const auto &[index, other] : crack_cells)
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
    void
    BulkPlies<dim>::mark_crack_cell(
      const typename DoFHandler<dim>::active_cell_iterator &cell) const
    {
      const unsigned int c = cell->active_cell_index();
      if (crack_in_cell[c])
        return;
      crack_in_cell[c]   = 1;
      crack_near_cell[c] = 1;
      crack_cells.emplace(c, cell);
      for (const unsigned int f : cell->face_indices())
        if (!cell->at_boundary(f))
          {
            const auto neighbor = cell->neighbor(f);
            if (!neighbor->has_children())
              crack_near_cell[neighbor->active_cell_index()] = 1;
            else
              for (unsigned int s = 0; s < cell->face(f)->n_children(); ++s)
                crack_near_cell[cell->neighbor_child_on_subface(f, s)
                                  ->active_cell_index()] = 1;
          }
    }



    template <int dim>
    void
    BulkPlies<dim>::setup_crack_index()
    {
      crack_in_cell.assign(triangulation.n_active_cells(), 0);
      crack_near_cell.assign(triangulation.n_active_cells(), 0);
      crack_cells.clear();
      if (!has_history())
        return;
      discretization::CrackPlane<dim> plane;
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int c = cell->active_cell_index();
            for (unsigned int q = 0; q < n_q_points; ++q)
              if (state_crack_plane(history.committed_state(c, q),
                                    c * n_q_points + q,
                                    plane) ||
                  state_crack_plane(history.trial_state(c, q),
                                    c * n_q_points + q,
                                    plane))
                {
                  mark_crack_cell(cell);
                  break;
                }
          }
    }



    template class BulkPlies<2>;
    template class BulkPlies<3>;
  } // namespace solver
} // namespace plyfrac
