#include <plyfrac/base/input_error.h>
#include <plyfrac/contact/surface_contact.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace plyfrac
{
  namespace contact
  {
    using namespace dealii;

    namespace
    {
      /// Bilinear (linear in 2-D) weights of the face vertices at xi, in the
      /// lexicographic order of contact::ContactFace.
      template <int dim>
      std::array<double, GeometryInfo<dim>::vertices_per_face>
      vertex_weights(const Point<dim - 1> &xi)
      {
        std::array<double, GeometryInfo<dim>::vertices_per_face> w;
        if constexpr (dim == 2)
          {
            w[0] = 1. - xi[0];
            w[1] = xi[0];
          }
        else
          {
            w[0] = (1. - xi[0]) * (1. - xi[1]);
            w[1] = xi[0] * (1. - xi[1]);
            w[2] = (1. - xi[0]) * xi[1];
            w[3] = xi[0] * xi[1];
          }
        return w;
      }



      /// Largest density of the materials (t/mm^3).
      double
      largest_density(
        const std::vector<material::MaterialParameters> &materials)
      {
        double rho = 0.;
        for (const auto &m : materials)
          rho = std::max(rho, m.density);
        return rho;
      }



      /// Largest Young's modulus of the materials (MPa).
      double
      largest_modulus(
        const std::vector<material::MaterialParameters> &materials)
      {
        double E = 0.;
        for (const auto &m : materials)
          E = std::max({E, m.elastic.E1, m.elastic.E2, m.elastic.E3});
        return E;
      }



      bool
      contains(const std::vector<types::boundary_id> &ids,
               const types::boundary_id               id)
      {
        return std::find(ids.begin(), ids.end(), id) != ids.end();
      }



    } // namespace



    template <int dim>
    SurfaceContact<dim>::SurfaceContact(const ContactContext<dim> &context)
        : context(context)
        , parameters(*context.parameters)
        , sample_quadrature(context.degree + 1)
        , impactor_center(parameters.impactor_center)
        , impactor_velocity(parameters.impactor_velocity)
        , impactor_center_old(parameters.impactor_center)
    {
      stats.impactor_center   = impactor_center;
      stats.impactor_velocity = impactor_velocity;
    }



    template <int dim>
    void
    SurfaceContact<dim>::reinit()
    {
      faces.clear();
      searched.clear();
      shape_tables.clear();
      anchors.clear();
      search.reset();
      searched_since_reinit = false;
      displacement_at_search.reinit(context.space->locally_owned_dofs,
                                    context.space->locally_relevant_dofs,
                                    context.comm);
      if (!active())
        return;
      const double modulus      = largest_modulus(*context.materials);
      const double density      = largest_density(*context.materials);
      double       largest_face = 0.;
      double       narrowest    = std::numeric_limits<double>::max();
      const auto   add_face     = [&](const auto              &cell,
                                const unsigned int       f,
                                const types::boundary_id id,
                                const bool               search_face,
                                const bool               impactor_face) {
        SurfaceFace face;
        face.search   = search_face;
        face.impactor = impactor_face;
        face.cell     = cell;
        face.face_no  = f;
        face.boundary = id;
        for (unsigned int v = 0; v < GeometryInfo<dim>::vertices_per_face; ++v)
          {
            const unsigned int cv =
              GeometryInfo<dim>::face_to_cell_vertices(f, v);
            face.unit_vertices.push_back(
              GeometryInfo<dim>::unit_cell_vertex(cv));
            face.vertices.push_back(cell->vertex(cv));
          }
        // Vertex order with the outward normal (as ContactFace::orient()).
        const contact::ContactFace<dim> plain(0, 0, face.vertices);
        if (plain.normal(plain.reference_center()) *
              (cell->face(f)->center() - cell->center()) <
            0.)
          {
            const unsigned int a = (dim == 2 ? 0 : 1), b = (dim == 2 ? 1 : 2);
            std::swap(face.unit_vertices[a], face.unit_vertices[b]);
            std::swap(face.vertices[a], face.vertices[b]);
            face.shapes = shape_table(face, true);
          }
        else
          face.shapes = shape_table(face, false);
        const double width = cell->measure() / cell->face(f)->measure();
        face.penalty       = parameters.penalty_factor * modulus / width;
        face.damping       = parameters.damping_ratio * 2. *
                       std::sqrt(face.penalty * density * width / 2.);
        largest_face = std::max(largest_face, cell->face(f)->diameter());
        if (face.search)
          {
            searched.push_back(faces.size());
            narrowest = std::min(narrowest, width);
          }
        faces.push_back(face);
      };
      for (const auto &cell :
           context.space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : GeometryInfo<dim>::face_indices())
            if (cell->face(f)->at_boundary())
              {
                const types::boundary_id id = cell->face(f)->boundary_id();
                const bool search_face      = contains(parameters.surfaces, id);
                const bool impactor_face =
                  parameters.impactor_radius > 0. &&
                  contains(parameters.impactor_surfaces, id);
                if (search_face || impactor_face)
                  add_face(cell, f, id, search_face, impactor_face);
              }
      add_opened_faces(add_face);
      // The faces of the search share one penalty, from the narrowest of
      // their cells (all ranks): the two passes of a pair then give equal
      // and opposite forces also where the meshes differ.
      narrowest = Utilities::MPI::min(narrowest, context.comm);
      for (const unsigned int k : searched)
        {
          // The damping keeps its ratio to the critical one of the face.
          faces[k].damping *= std::sqrt(parameters.penalty_factor * modulus /
                                        narrowest / faces[k].penalty);
          faces[k].penalty = parameters.penalty_factor * modulus / narrowest;
        }
      if (!searched.empty() || !parameters.surfaces.empty() ||
          parameters.opened_faces)
        {
          typename contact::ContactSearch<dim>::AdditionalData data;
          data.safety_fraction = parameters.safety_fraction;
          data.both_sides      = true;
          const double buffer =
            parameters.buffer > 0.
              ? parameters.buffer
              : Utilities::MPI::max(largest_face, context.comm);
          search = std::make_unique<contact::ContactSearch<dim>>(context.comm,
                                                                 buffer,
                                                                 data);
          if (parameters.opened_faces)
            search->set_exclusion([this](const contact::ContactFace<dim> &a,
                                         const contact::ContactFace<dim> &b) {
              return excluded(a, b);
            });
        }
      current.clear();
    }



    template <int dim>
    template <typename AddFace>
    void
    SurfaceContact<dim>::add_opened_faces(const AddFace &add_face)
    {
      opened_neighbors.clear();
      n_opened = 0;
      if (!parameters.opened_faces)
        return;
      n_opened                              = context.n_opened_faces();
      const std::vector<unsigned int> masks = context.opened_face_masks();
      const auto vertex_cells               = GridTools::vertex_to_cell_map(
        context.space->dof_handler.get_triangulation());
      for (const auto &cell :
           context.space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && masks[cell->active_cell_index()] != 0)
          for (const unsigned int f : GeometryInfo<dim>::face_indices())
            if (masks[cell->active_cell_index()] & (1u << f))
              {
                add_face(
                  cell, f, opened_face_id + cell->material_id(), true, false);
                OpenedNeighbors &info =
                  opened_neighbors[face_id(cell->global_active_cell_index(),
                                           f)];
                for (const unsigned int v : cell->vertex_indices())
                  for (const auto &other : vertex_cells[cell->vertex_index(v)])
                    info.cells.insert(other->global_active_cell_index());
                // The other side(s) of the face itself.
                const auto neighbor = cell->neighbor(f);
                if (neighbor->has_children())
                  for (unsigned int sf = 0; sf < cell->face(f)->n_children();
                       ++sf)
                    info.partners.insert(
                      face_id(cell->neighbor_child_on_subface(f, sf)
                                ->global_active_cell_index(),
                              cell->neighbor_of_neighbor(f)));
                else
                  info.partners.insert(
                    face_id(neighbor->global_active_cell_index(),
                            cell->neighbor_is_coarser(f)
                              ? cell->neighbor_of_coarser_neighbor(f).first
                              : cell->neighbor_of_neighbor(f)));
              }
    }



    template <int dim>
    bool
    SurfaceContact<dim>::excluded(const contact::ContactFace<dim> &local,
                                  const contact::ContactFace<dim> &other) const
    {
      const bool local_opened = is_opened(local.body),
                 other_opened = is_opened(other.body);
      if (local_opened && other_opened)
        {
          const OpenedNeighbors &info = opened_neighbors.at(local.id);
          if (info.partners.count(other.id) != 0)
            return false;
          return info.cells.count(other.id / (2 * dim)) != 0;
        }
      // An opened face meets every contact surface; those meet the other
      // surface ids.
      return !local_opened && !other_opened && local.body == other.body;
    }



    template <int dim>
    bool
    SurfaceContact<dim>::update_opened_faces()
    {
      if (!parameters.opened_faces || context.n_opened_faces() == n_opened)
        return false;
      reinit();
      return true;
    }



    template <int dim>
    contact::ContactFace<dim>
    SurfaceContact<dim>::deformed_face(const SurfaceFace &face,
                                       const VectorType  &u) const
    {
      const auto    &fe = face.cell->get_fe();
      Vector<double> values(fe.n_dofs_per_cell());
      face.cell->get_dof_values(u, values);
      const ShapeTable       &shapes = *face.shapes;
      std::vector<Point<dim>> x      = face.vertices;
      for (unsigned int v = 0; v < x.size(); ++v)
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          x[v][shapes.component[i]] += values[i] * shapes.at_vertices[v][i];
      const contact::FaceId id =
        face_id(face.cell->global_active_cell_index(), face.face_no);
      return contact::ContactFace<dim>(id, face.boundary, x);
    }



    template <int dim>
    std::shared_ptr<const typename SurfaceContact<dim>::ShapeTable>
    SurfaceContact<dim>::shape_table(const SurfaceFace &face,
                                     const bool         reversed)
    {
      const auto key =
        std::make_tuple(face.cell->active_fe_index(), face.face_no, reversed);
      auto &table = shape_tables[key];
      if (table)
        return table;
      const auto &fe        = face.cell->get_fe();
      const auto  shapes    = std::make_shared<ShapeTable>();
      const auto  values_at = [&](const Point<dim> &p) {
        std::vector<double> values(fe.n_dofs_per_cell());
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          values[i] = fe.shape_value_component(i, p, shapes->component[i]);
        return values;
      };
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        shapes->component.push_back(fe.system_to_component_index(i).first);
      for (const Point<dim> &v : face.unit_vertices)
        shapes->at_vertices.push_back(values_at(v));
      for (unsigned int q = 0; q < sample_quadrature.size(); ++q)
        {
          const auto weights = vertex_weights<dim>(sample_quadrature.point(q));
          Point<dim> p;
          for (unsigned int v = 0; v < face.unit_vertices.size(); ++v)
            p += weights[v] * face.unit_vertices[v];
          shapes->at_samples.push_back(values_at(p));
        }
      table = shapes;
      return table;
    }



    template <int dim>
    void
    SurfaceContact<dim>::add_point_force(const SurfaceFace    &face,
                                         const unsigned int    q,
                                         const Tensor<1, dim> &force,
                                         Vector<double>       &cell_force) const
    {
      const ShapeTable &shapes = *face.shapes;
      for (unsigned int i = 0; i < cell_force.size(); ++i)
        cell_force[i] += force[shapes.component[i]] * shapes.at_samples[q][i];
    }



    template <int dim>
    std::vector<double>
    SurfaceContact<dim>::sample_weights(
      const contact::ContactFace<dim> &face) const
    {
      std::vector<double> w(sample_quadrature.size());
      for (unsigned int q = 0; q < w.size(); ++q)
        {
          const Point<dim - 1> &xi = sample_quadrature.point(q);
          double                jacobian;
          if constexpr (dim == 2)
            jacobian =
              face.vertices[0].distance(face.vertices[1]) * context.width;
          else
            {
              const Tensor<1, dim> dx =
                (1. - xi[1]) * (face.vertices[1] - face.vertices[0]) +
                xi[1] * (face.vertices[3] - face.vertices[2]);
              const Tensor<1, dim> dy =
                (1. - xi[0]) * (face.vertices[2] - face.vertices[0]) +
                xi[0] * (face.vertices[3] - face.vertices[1]);
              jacobian = cross_product_3d(dx, dy).norm();
            }
          w[q] = sample_quadrature.weight(q) * jacobian;
        }
      return w;
    }



    template <int dim>
    void
    SurfaceContact<dim>::advance_impactor(const double dt)
    {
      if (!(parameters.impactor_radius > 0.))
        return;
      impactor_center_old = impactor_center;
      impactor_velocity += dt * impactor_acceleration;
      impactor_center += dt * impactor_velocity;
    }



    template <int dim>
    double
    SurfaceContact<dim>::impactor_kinetic_energy(const double dt) const
    {
      if (!(parameters.impactor_radius > 0.))
        return 0.;
      const Tensor<1, dim> v =
        impactor_velocity + 0.5 * dt * impactor_acceleration;
      return 0.5 * parameters.impactor_mass * v.norm_square();
    }



    template <int dim>
    void
    SurfaceContact<dim>::update_search(const VectorType &u)
    {
      const auto timing =
        context.profiler->scope(Profiler::Phase::contact_search);
      current.resize(searched.size());
      for (unsigned int k = 0; k < searched.size(); ++k)
        current[k] = deformed_face(faces[searched[k]], u);
      if (stats.n_searches == 0 || search->search_needed(current))
        {
          search->search(current);
          ++stats.n_searches;
          displacement_at_search = u;
          searched_since_reinit  = true;
          stats.n_late_pairs += search->statistics().n_late_pairs;
        }
      else
        search->update_partner_vertices(current);
    }



    template <int dim>
    std::vector<std::pair<contact::FaceId, std::vector<double>>>
    SurfaceContact<dim>::named_faces() const
    {
      // Flat: FaceId, then the CellId's 4 words and the face number.
      std::vector<double> local;
      for (const SurfaceFace &face : faces)
        {
          local.push_back(
            face_id(face.cell->global_active_cell_index(), face.face_no));
          const auto binary = face.cell->id().template to_binary<dim>();
          local.insert(local.end(), binary.begin(), binary.end());
          local.push_back(face.face_no);
        }
      std::vector<std::pair<contact::FaceId, std::vector<double>>> named;
      for (const std::vector<double> &part :
           Utilities::MPI::all_gather(context.comm, local))
        for (std::size_t k = 0; k + 6 <= part.size(); k += 6)
          named.emplace_back(static_cast<contact::FaceId>(part[k]),
                             std::vector<double>(part.begin() + k + 1,
                                                 part.begin() + k + 6));
      return named;
    }



    template <int dim>
    void
    SurfaceContact<dim>::save_state(StateRecord &state) const
    {
      const auto named = named_faces();
      const std::map<contact::FaceId, std::vector<double>> name(named.begin(),
                                                                named.end());
      // Per anchor: both faces' names, the point, its reference point on
      // the partner and whether it touched; per gap: the point's face
      // name, the point and the gap (mm).
      std::vector<double> local_anchors, local_gaps;
      for (const auto &anchor : anchors)
        {
          const auto &a = name.at(std::get<0>(anchor.first));
          const auto &b = name.at(std::get<1>(anchor.first));
          local_anchors.insert(local_anchors.end(), a.begin(), a.end());
          local_anchors.insert(local_anchors.end(), b.begin(), b.end());
          local_anchors.push_back(std::get<2>(anchor.first));
          for (unsigned int d = 0; d < dim - 1; ++d)
            local_anchors.push_back(anchor.second.reference_point[d]);
          local_anchors.push_back(anchor.second.touched ? 1. : 0.);
        }
      for (const auto &gap : previous_gaps)
        {
          const auto &a = name.at(std::get<0>(gap.first));
          local_gaps.insert(local_gaps.end(), a.begin(), a.end());
          local_gaps.push_back(std::get<2>(gap.first));
          local_gaps.push_back(gap.second);
        }
      const auto flat = [this](const std::vector<double> &local) {
        std::vector<double> all;
        for (const auto &part : Utilities::MPI::gather(context.comm, local))
          all.insert(all.end(), part.begin(), part.end());
        return all;
      };
      state.set("contact_anchors", flat(local_anchors));
      state.set("contact_gaps", flat(local_gaps));
      state.set("contact_counts",
                {double(stats.n_searches),
                 double(stats.n_late_pairs),
                 stats.friction_dissipation,
                 searched_since_reinit ? 1. : 0.,
                 impactor_work_done});
      std::vector<double> impactor;
      for (unsigned int d = 0; d < dim; ++d)
        for (const double x : {impactor_center[d],
                               impactor_velocity[d],
                               impactor_acceleration[d],
                               impactor_force_old[d],
                               impactor_center_old[d]})
          impactor.push_back(x);
      state.set("contact_impactor", impactor);
    }



    template <int dim>
    void
    SurfaceContact<dim>::restore_state(const StateRecord &state)
    {
      const std::vector<double> counts   = state.get_vector("contact_counts");
      stats.n_searches                   = counts.at(0);
      stats.n_late_pairs                 = counts.at(1);
      stats.friction_dissipation         = counts.at(2);
      impactor_work_done                 = counts.at(4);
      const std::vector<double> impactor = state.get_vector("contact_impactor");
      for (unsigned int d = 0; d < dim; ++d)
        {
          impactor_center[d]       = impactor.at(5 * d);
          impactor_velocity[d]     = impactor.at(5 * d + 1);
          impactor_acceleration[d] = impactor.at(5 * d + 2);
          impactor_force_old[d]    = impactor.at(5 * d + 3);
          impactor_center_old[d]   = impactor.at(5 * d + 4);
        }
      // The FaceIds of this partition, by name; this rank keeps the points
      // of its own faces.
      std::map<std::vector<double>, contact::FaceId> id;
      for (const auto &face : named_faces())
        id[face.second] = face.first;
      std::set<contact::FaceId> own;
      for (const SurfaceFace &face : faces)
        own.insert(
          face_id(face.cell->global_active_cell_index(), face.face_no));
      const auto face_at = [&](const std::vector<double> &data,
                               const std::size_t          k) {
        const auto it =
          id.find(std::vector<double>(data.begin() + k, data.begin() + k + 5));
        AssertThrow(it != id.end(),
                    ExcMessage("a contact face of the checkpoint is not a "
                               "contact face of the restored model"));
        return it->second;
      };
      anchors.clear();
      const std::vector<double> a      = state.get_vector("contact_anchors");
      const std::size_t         stride = 5 + 5 + 1 + (dim - 1) + 1;
      for (std::size_t k = 0; k + stride <= a.size(); k += stride)
        {
          const contact::FaceId local = face_at(a, k);
          if (own.count(local) == 0)
            continue;
          Anchor anchor;
          for (unsigned int d = 0; d < dim - 1; ++d)
            anchor.reference_point[d] = a[k + 11 + d];
          anchor.touched = a[k + 11 + dim - 1] > 0.5;
          anchors[std::make_tuple(
            local, face_at(a, k + 5), static_cast<unsigned int>(a[k + 10]))] =
            anchor;
        }
      previous_gaps.clear();
      const std::vector<double> g = state.get_vector("contact_gaps");
      for (std::size_t k = 0; k + 7 <= g.size(); k += 7)
        {
          const contact::FaceId local = face_at(g, k);
          if (own.count(local) != 0)
            previous_gaps[std::make_tuple(
              local, local, static_cast<unsigned int>(g[k + 5]))] = g[k + 6];
        }
      // The last search again, where it was, not counted.
      if (search && counts.at(3) > 0.5)
        {
          displacement_at_search.update_ghost_values();
          current.resize(searched.size());
          for (unsigned int k = 0; k < searched.size(); ++k)
            current[k] =
              deformed_face(faces[searched[k]], displacement_at_search);
          search->search(current);
          searched_since_reinit = true;
        }
    }



    template <int dim>
    void
    SurfaceContact<dim>::add(const discretization::Evaluation &evaluation)
    {
      if (evaluation.mode == discretization::Evaluation::Mode::residual)
        add_forces(*evaluation.u, evaluation.dt, *evaluation.f);
    }



    template <int dim>
    void
    SurfaceContact<dim>::add_forces(const VectorType &u,
                                    const double      dt,
                                    VectorType       &f)
    {
      if (search)
        update_search(u);
      const auto timing =
        context.profiler->scope(Profiler::Phase::contact_forces);
      const double            mu          = parameters.friction;
      double                  dissipation = 0., stored = 0.;
      decltype(previous_gaps) gaps;
      // The contact pressure at a point of @p face with gap g < 0 (key:
      // the point against its partner): the penalty plus the normal
      // damping on the gap's rate since the last call (a point that just
      // touched comes from g = 0), never negative. Its work is part of the
      // contact forces' work (contact_energy_mJ). Without damping no gap
      // is kept.
      const auto pressure =
        [&](
          const SurfaceFace &face,
          const std::tuple<contact::FaceId, contact::FaceId, unsigned int> &key,
          const double                                                      g) {
          const double p_elastic = -face.penalty * g;
          if (face.damping == 0.)
            return p_elastic;
          gaps[key] = g;
          if (!(dt > 0.))
            return p_elastic;
          const auto   it       = previous_gaps.find(key);
          const double previous = (it == previous_gaps.end() ? 0. : it->second);
          const double rate     = (g - previous) / dt;
          return std::max(0., p_elastic - face.damping * rate);
        };
      std::uint64_t                                in_contact = 0, slipping = 0;
      std::map<types::boundary_id, Tensor<1, dim>> surface_force;
      for (const types::boundary_id id : parameters.surfaces)
        surface_force[id] = Tensor<1, dim>();
      // The same keys on every rank (their sums are collective).
      if (parameters.opened_faces)
        for (unsigned int k = 0; k < context.n_plies; ++k)
          surface_force[opened_face_id + k] = Tensor<1, dim>();
      Tensor<1, dim> impactor_force;

      std::vector<types::global_dof_index> dofs;
      Vector<double>                       cell_force;
      auto distribute = [&](const SurfaceFace &face) {
        dofs.resize(face.cell->get_fe().n_dofs_per_cell());
        face.cell->get_dof_indices(dofs);
        context.hanging_constraints->distribute_local_to_global(cell_force,
                                                                dofs,
                                                                f);
      };

      // Surface pairs: each face pushes its own sample points out of the
      // partner faces they penetrate.
      if (search)
        {
          decltype(anchors) kept;
          const auto       &pairs = search->pairs();
          for (std::size_t begin = 0; begin < pairs.size();)
            {
              std::size_t end = begin;
              while (end < pairs.size() &&
                     pairs[end].local_face == pairs[begin].local_face)
                ++end;
              const unsigned int               local = pairs[begin].local_face;
              const SurfaceFace               &face  = faces[searched[local]];
              const contact::ContactFace<dim> &own   = current[local];
              const std::vector<double>        w     = sample_weights(own);
              const double                     eps   = face.penalty;
              const double eps_t = parameters.tangential_ratio * eps;
              cell_force.reinit(face.cell->get_fe().n_dofs_per_cell());
              bool touched = false;
              for (unsigned int q = 0; q < w.size(); ++q)
                {
                  const Point<dim> x = own.point(sample_quadrature.point(q));
                  // The nearest partner face the point penetrates.
                  const contact::ContactFace<dim> *partner = nullptr;
                  contact::Projection<dim>         best;
                  for (std::size_t k = begin; k < end; ++k)
                    {
                      const auto &other = search->partner(pairs[k]);
                      const auto  pr    = contact::project_point(x, other);
                      if (pr.inside && pr.gap < 0. &&
                          pr.distance < best.distance)
                        {
                          best    = pr;
                          partner = &other;
                        }
                    }
                  if (partner == nullptr)
                    continue;
                  touched = true;
                  ++in_contact;
                  // The gap's key is the point alone (its own face twice):
                  // a point sliding onto the next partner face keeps its
                  // gap rate.
                  const double   p        = pressure(face,
                                            std::make_tuple(own.id, own.id, q),
                                            best.gap);
                  Tensor<1, dim> traction = p * best.normal;
                  stored += 0.25 * best.gap * best.gap * eps * w[q];
                  if (mu > 0. && eps_t > 0.)
                    {
                      const auto key = std::make_tuple(own.id, partner->id, q);
                      auto       it  = anchors.find(key);
                      Anchor     anchor;
                      if (it != anchors.end())
                        anchor = it->second;
                      else
                        anchor.reference_point = best.reference_point;
                      const Point<dim> a =
                        partner->point(anchor.reference_point);
                      Tensor<1, dim> g = x - a;
                      g -= (g * best.normal) * best.normal;
                      Tensor<1, dim> t     = -eps_t * g;
                      const double   limit = mu * p;
                      if (t.norm() > limit)
                        {
                          t *= limit / t.norm();
                          ++slipping;
                          // The anchor follows: g_T = -t / eps_t.
                          const Point<dim> moved = x + t / eps_t;
                          const auto       pr =
                            contact::project_point(moved, *partner);
                          dissipation +=
                            0.5 * limit * pr.point.distance(a) * w[q];
                          anchor.reference_point = pr.reference_point;
                        }
                      traction += t;
                      kept[key] = anchor;
                    }
                  const Tensor<1, dim> force = w[q] * traction;
                  surface_force[face.boundary] += force;
                  add_point_force(face, q, force, cell_force);
                }
              if (touched)
                distribute(face);
              begin = end;
            }
          anchors.swap(kept);
          stats.n_faces = search->statistics().n_faces;
          stats.n_pairs = search->statistics().n_pairs;
        }

      // The rigid impactor.
      if (parameters.impactor_radius > 0.)
        {
          const double R = parameters.impactor_radius;
          for (const SurfaceFace &face : faces)
            {
              if (!face.impactor)
                continue;
              const contact::ContactFace<dim> own  = deformed_face(face, u);
              BoundingBox<dim>                box  = own.bounding_box();
              bool                            near = true;
              for (unsigned int d = 0; d < dim; ++d)
                near = near && impactor_center[d] > box.lower_bound(d) - R &&
                       impactor_center[d] < box.upper_bound(d) + R;
              if (!near)
                continue;
              const std::vector<double> w = sample_weights(own);
              cell_force.reinit(face.cell->get_fe().n_dofs_per_cell());
              bool touched = false;
              for (unsigned int q = 0; q < w.size(); ++q)
                {
                  const Point<dim> x = own.point(sample_quadrature.point(q));
                  const Tensor<1, dim> d = x - impactor_center;
                  const double         r = d.norm();
                  if (!(r < R) || r == 0.)
                    continue;
                  touched = true;
                  // The impactor's key: no face has the invalid id.
                  const double p = pressure(
                    face,
                    std::make_tuple(own.id, contact::invalid_face_id, q),
                    r - R);
                  const Tensor<1, dim> force = (p * w[q] / r) * d;
                  impactor_force -= force;
                  stored += 0.5 * (R - r) * (R - r) * face.penalty * w[q];
                  ++in_contact;
                  add_point_force(face, q, force, cell_force);
                }
              if (touched)
                distribute(face);
            }
          impactor_force = Utilities::MPI::sum(impactor_force, context.comm);
          impactor_work_done += 0.5 * (impactor_force + impactor_force_old) *
                                (impactor_center - impactor_center_old);
          impactor_center_old   = impactor_center;
          impactor_force_old    = impactor_force;
          impactor_acceleration = impactor_force / parameters.impactor_mass;
        }
      f.compress(VectorOperation::add);

      previous_gaps.swap(gaps);
      stats.friction_dissipation +=
        Utilities::MPI::sum(dissipation, context.comm);
      stats.stored_energy       = Utilities::MPI::sum(stored, context.comm);
      stats.n_points_in_contact = Utilities::MPI::sum(in_contact, context.comm);
      stats.n_slipping_points   = Utilities::MPI::sum(slipping, context.comm);
      for (auto &[id, force] : surface_force)
        force = Utilities::MPI::sum(force, context.comm);
      stats.force             = surface_force;
      stats.impactor_force    = impactor_force;
      stats.impactor_center   = impactor_center;
      stats.impactor_velocity = impactor_velocity;
    }



    template <int dim>
    double
    SurfaceContact<dim>::max_eigenvalue(const VectorType &mass) const
    {
      if (!active())
        return 0.;
      VectorType k;
      context.initialize_vector(k);
      const double ratio = std::max(1., parameters.tangential_ratio);
      std::vector<types::global_dof_index> dofs;
      for (const SurfaceFace &face : faces)
        {
          const auto                     &fe = face.cell->get_fe();
          Vector<double>                  cell_k(fe.n_dofs_per_cell());
          const contact::ContactFace<dim> reference(0, 0, face.vertices);
          const std::vector<double>       w = sample_weights(reference);
          // A pair couples both faces' points: twice the own stiffness.
          const double scale = face.penalty * (face.search ? 2. * ratio : 1.);
          const ShapeTable &shapes = *face.shapes;
          for (unsigned int q = 0; q < w.size(); ++q)
            {
              std::array<double, dim> sum{};
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                sum[shapes.component[i]] += std::abs(shapes.at_samples[q][i]);
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                cell_k[i] += scale * w[q] * std::abs(shapes.at_samples[q][i]) *
                             sum[shapes.component[i]];
            }
          dofs.resize(fe.n_dofs_per_cell());
          face.cell->get_dof_indices(dofs);
          context.hanging_constraints->distribute_local_to_global(cell_k,
                                                                  dofs,
                                                                  k);
        }
      k.compress(VectorOperation::add);
      double lambda = 0.;
      for (unsigned int i = 0; i < k.locally_owned_size(); ++i)
        if (mass.local_element(i) > 0.)
          lambda = std::max(lambda, k.local_element(i) / mass.local_element(i));
      return Utilities::MPI::max(lambda, context.comm);
    }



    template class SurfaceContact<2>;
    template class SurfaceContact<3>;
  } // namespace contact
} // namespace plyfrac
