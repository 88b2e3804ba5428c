#include <plyfrac/base/ghost_exchange.h>
#include <plyfrac/discretization/matrix_scatter.h>
#include <plyfrac/geometry/mesh_builder.h>
#include <plyfrac/material/frame_rotation.h>
#include <plyfrac/material/plane_reduction.h>
#include <plyfrac/solver/bulk_plies.h>

#include <deal.II/base/mpi.h>
#include <deal.II/hp/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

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

      /// A Voigt stress (xx, yy, zz, xy, yz, zx) as a 3 x 3 matrix.
      Eigen::Matrix3d
      voigt_matrix(const material::Vector6 &v)
      {
        Eigen::Matrix3d m;
        m << v(0), v(3), v(5), v(3), v(1), v(4), v(5), v(4), v(2);
        return m;
      }

      material::Vector6
      matrix_voigt(const Eigen::Matrix3d &m)
      {
        material::Vector6 v;
        v << m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(1, 2), m(2, 0);
        return v;
      }

      /// F (dim x dim) in 3-D, with @p F33 out of the plane in 2-D.
      template <int dim>
      Eigen::Matrix3d
      embed_deformation_gradient(const Tensor<2, dim> &F, const double F33)
      {
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            m(i, j) = F[i][j];
        if (dim == 2)
          m(2, 2) = F33;
        return m;
      }

      /// Cauchy stress J^-1 F S F^T of the second Piola-Kirchhoff stress
      /// @p S (Voigt, MPa).
      material::Vector6
      cauchy_stress(const Eigen::Matrix3d &F, const material::Vector6 &S)
      {
        return matrix_voigt(F * voigt_matrix(S) * F.transpose() /
                            F.determinant());
      }

      /// The rotation R of the polar decomposition F = R U.
      Eigen::Matrix3d
      polar_rotation(const Eigen::Matrix3d &F)
      {
        const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F,
                                                    Eigen::ComputeFullU |
                                                      Eigen::ComputeFullV);
        Eigen::Matrix3d                         U = svd.matrixU();
        if ((U * svd.matrixV().transpose()).determinant() < 0.)
          U.col(2) *= -1.;
        return U * svd.matrixV().transpose();
      }
    } // namespace

    /**
     * Cell by cell, the mean over the cell of (C - D) eps(phi_j) at its
     * plastic points (CellCouplingData::tangent_correction), summed in the
     * tangent loops that evaluate D anyway.
     */
    template <int dim>
    struct BulkPlies<dim>::TangentCorrectionSum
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
    BulkPlies<dim>::BulkPlies(
      const ModelParameters<dim>                              &parameters,
      const dealii::parallel::distributed::Triangulation<dim> &triangulation,
      const discretization::FESpace<dim>                      &space,
      const dealii::AffineConstraints<double>                 &hanging,
      discretization::CellCouplingData<dim>                   &coupling,
      const double                                             thickness_scale,
      MPI_Comm                                                 comm)
        : parameters(parameters)
        , triangulation(triangulation)
        , space(space)
        , hanging(hanging)
        , coupling(coupling)
        , thickness_scale(thickness_scale)
        , comm(comm)
    {}



    template <int dim>
    std::vector<unsigned int>
    BulkPlies<dim>::failure_modes(const unsigned int material) const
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
    BulkPlies<dim>::setup_cell_sizes()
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
            const unsigned int material = parameters.ply_of(cell).material;
            if (inelastic_material[material])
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
    void
    BulkPlies<dim>::setup_models()
    {
      models.clear();
      inelastic_material.clear();
      for (const auto &m : parameters.materials)
        {
          models.push_back(m.create_model());
          inelastic_material.push_back(models.back()->inelastic());
        }
      coupling.inelastic_ply.clear();
      for (const auto &ply : parameters.geometry.laminate.plies)
        coupling.inelastic_ply.push_back(inelastic_material[ply.material]);
      const bool any_history =
        std::find(inelastic_material.begin(), inelastic_material.end(), true) !=
        inelastic_material.end();
      if (any_history)
        history.reinit(triangulation.n_active_cells(), space.quadrature[0]);
    }



    template <int dim>
    void
    BulkPlies<dim>::setup_mesh_data()
    {
      setup_point_data();
      setup_cell_sizes();
      setup_kernel_data();
      setup_crack_index();
    }



    template <int dim>
    void
    BulkPlies<dim>::setup_point_data()
    {
      ply_stiffness.clear();
      for (const auto &m : parameters.materials)
        ply_stiffness.push_back(m.elastic.stiffness());

      n_q_points = space.quadrature[0].size();
      point_stiffness.resize(triangulation.n_active_cells() * n_q_points);
      point_frame.resize(triangulation.n_active_cells() * n_q_points);
      point_rotation.assign(has_history()
                              ? triangulation.n_active_cells() * n_q_points
                              : 0,
                            material::PointFrame());
      hp::FEValues<dim> hp_values(space.mapping,
                                  space.fe,
                                  space.quadrature,
                                  update_quadrature_points);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            hp_values.reinit(cell);
            const auto          &values = hp_values.get_present_fe_values();
            const geometry::Ply &ply    = parameters.ply_of(cell);
            const unsigned int   base = cell->active_cell_index() * n_q_points;
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                const Tensor<2, 3> R =
                  geometry::material_frame(parameters.geometry,
                                           ply,
                                           values.quadrature_point(q));
                point_frame[base + q] = R;
                if (has_history())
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
        parameters.has_discrete_region() || !parameters.contact.tied.empty();
      coupling.stiffness.assign(face_terms ? triangulation.n_active_cells() : 0,
                                SymmetricTensor<4, dim>());
      if (face_terms)
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned() || cell->is_ghost())
            {
              const geometry::Ply &ply = parameters.ply_of(cell);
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



    namespace
    {
      /// The symmetric gradient of a vector shape function whose only
      /// nonzero component is @p c, from the gradient @p g of its scalar
      /// shape function (as FEValuesViews::Vector::symmetric_gradient()
      /// forms it, bit for bit).
      inline SymmetricTensor<2, 2>
      symmetric_row(const unsigned int c, const Tensor<1, 2> &g)
      {
        if (c == 0)
          return SymmetricTensor<2, 2>({g[0], 0, g[1] / 2});
        return SymmetricTensor<2, 2>({0, g[1], g[0] / 2});
      }

      inline SymmetricTensor<2, 3>
      symmetric_row(const unsigned int c, const Tensor<1, 3> &g)
      {
        if (c == 0)
          return SymmetricTensor<2, 3>({g[0], 0, 0, g[1] / 2, g[2] / 2, 0});
        if (c == 1)
          return SymmetricTensor<2, 3>({0, g[1], 0, g[0] / 2, 0, g[2] / 2});
        return SymmetricTensor<2, 3>({0, 0, g[2], 0, g[0] / 2, g[1] / 2});
      }

      /**
       * Total Lagrangian kinematics of a point (doc/theory/kinematics.md):
       * H = grad u from the DoF values @p u and the scalar gradients, F = I
       * + H, E = sym H + H^T H / 2, the variations sym(F^T grad phi_i)
       * into @p variation, and with @p du grad du and dE = sym(F^T grad
       * du).
       */
      template <int dim, typename PointData, typename FinitePoint>
      void
      finite_point_kinematics(
        const Vector<double>                                     &u,
        const Vector<double>                                     *du,
        const std::vector<std::pair<unsigned int, unsigned int>> &shape,
        const Tensor<1, dim>                                     *gradient,
        std::vector<SymmetricTensor<2, dim>>                     &variation,
        PointData                                                &data,
        FinitePoint                                              &finite)
      {
        Tensor<2, dim> H, dH;
        for (unsigned int i = 0; i < shape.size(); ++i)
          {
            H[shape[i].first] += u(i) * gradient[shape[i].second];
            if (du)
              dH[shape[i].first] += (*du)(i)*gradient[shape[i].second];
          }
        const Tensor<2, dim> F = unit_symmetric_tensor<dim>() + H;
        finite.F               = F;
        finite.J               = determinant(F);
        data.strain     = symmetrize(H) + 0.5 * symmetrize(transpose(H) * H);
        finite.grad_du  = dH;
        data.dstrain    = symmetrize(transpose(F) * dH);
        finite.gradient = gradient;
        finite.shape    = &shape;
        for (unsigned int i = 0; i < shape.size(); ++i)
          variation[i] = symmetrize(
            outer_product(F[shape[i].first], gradient[shape[i].second]));
      }
    } // namespace



    template <int dim>
    void
    BulkPlies<dim>::setup_kernel_data()
    {
      const hp::FECollection<dim> &fe = space.fe;
      kernel_shape_index.assign(fe.size(), {});
      kernel_n_scalar.assign(fe.size(), 0);
      for (unsigned int k = 0; k < fe.size(); ++k)
        {
          for (unsigned int i = 0; i < fe[k].n_dofs_per_cell(); ++i)
            {
              const auto index = fe[k].system_to_component_index(i);
              kernel_shape_index[k].emplace_back(index.first, index.second);
              kernel_n_scalar[k] =
                std::max(kernel_n_scalar[k], index.second + 1);
            }
        }

      kernel_cells.clear();
      kernel_dofs.clear();
      kernel_local_dofs.clear();
      elastic_tangent.clear();
      elastic_tangent_bytes = 0;
      kernel_gradients.clear();
      kernel_JxW.clear();
      hp::FEValues<dim>                    hp_values(space.mapping,
                                  space.fe,
                                  space.quadrature,
                                  update_gradients | update_JxW_values);
      std::vector<types::global_dof_index> dofs;
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            hp_values.reinit(cell);
            const auto        &values   = hp_values.get_present_fe_values();
            const unsigned int fe_index = cell->active_fe_index();
            const unsigned int n        = values.dofs_per_cell;
            dofs.resize(n);
            cell->get_dof_indices(dofs);
            KernelCell k{cell,
                         parameters.ply_of(cell).material,
                         fe_index,
                         n,
                         kernel_dofs.size(),
                         kernel_gradients.size(),
                         false};
            for (const types::global_dof_index g : dofs)
              {
                k.constrained = k.constrained || hanging.is_constrained(g);
                kernel_dofs.push_back(g);
                kernel_local_dofs.push_back(space.local_index(g));
              }
            // The scalar gradient of each scalar shape function, read from
            // the first vector shape function that carries it.
            const unsigned int n_scalar = kernel_n_scalar[fe_index];
            std::vector<int>   first(n_scalar, -1);
            for (unsigned int i = 0; i < n; ++i)
              if (first[kernel_shape_index[fe_index][i].second] < 0)
                first[kernel_shape_index[fe_index][i].second] = i;
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                kernel_JxW.push_back(values.JxW(q) * thickness_scale);
                for (unsigned int t = 0; t < n_scalar; ++t)
                  kernel_gradients.push_back(values.shape_grad_component(
                    first[t], q, kernel_shape_index[fe_index][first[t]].first));
              }
            kernel_cells.push_back(k);
          }
    }



    template <int dim>
    double
    BulkPlies<dim>::kernel_bytes_per_cell() const
    {
      if (kernel_cells.empty())
        return 0.;
      const double bytes =
        kernel_cells.size() * sizeof(KernelCell) +
        kernel_dofs.size() *
          (sizeof(types::global_dof_index) + sizeof(unsigned int)) +
        kernel_gradients.size() * sizeof(Tensor<1, dim>) +
        kernel_JxW.size() * sizeof(double);
      return bytes / kernel_cells.size();
    }



    template <int dim>
    void
    BulkPlies<dim>::distribute(const Vector<double> &local_f,
                               const CellDoFs       &dofs,
                               VectorType           &f) const
    {
      if (dofs.local)
        for (unsigned int i = 0; i < local_f.size(); ++i)
          f.local_element(dofs.local[i]) += local_f(i);
      else
        hanging.distribute_local_to_global(local_f, dofs.global, f);
    }



    template <int dim>
    template <typename StartCell, typename Point, typename FinishCell>
    void
    BulkPlies<dim>::for_each_point(const VectorType &u,
                                   const VectorType *du,
                                   const VectorType *target,
                                   const StartCell  &start_cell,
                                   const Point      &point,
                                   const FinishCell &finish_cell,
                                   const bool        linear) const
    {
      const bool finite       = finite_kinematics() && !linear;
      const bool local_gather = !reference_kernel &&
                                space.has_model_layout(u) &&
                                (!du || space.has_model_layout(*du));
      const bool local_scatter =
        !reference_kernel && target && space.has_model_layout(*target);
      // The reference path reads the geometry from an hp::FEValues.
      std::unique_ptr<hp::FEValues<dim>> hp_values;
      if (reference_kernel)
        hp_values = std::make_unique<hp::FEValues<dim>>(space.mapping,
                                                        space.fe,
                                                        space.quadrature,
                                                        update_gradients |
                                                          update_JxW_values);
      const FEValuesExtractors::Vector     displacement(0);
      Vector<double>                       local_u, local_du;
      std::vector<types::global_dof_index> dofs;
      std::vector<SymmetricTensor<2, dim>> sym_grad;
      // The reference path's scalar gradients at a point (finite).
      std::vector<Tensor<1, dim>> reference_gradient;
      FinitePoint                 finite_point;
      for (std::size_t c = 0; c < kernel_cells.size(); ++c)
        {
          const KernelCell   &k           = kernel_cells[c];
          const unsigned int  n           = k.n_dofs;
          const unsigned int  n_scalar    = kernel_n_scalar[k.fe_index];
          const auto         &shape       = kernel_shape_index[k.fe_index];
          const unsigned int *local_index = &kernel_local_dofs[k.dof_offset];
          dofs.assign(kernel_dofs.begin() + k.dof_offset,
                      kernel_dofs.begin() + k.dof_offset + n);
          local_u.reinit(n);
          local_du.reinit(du ? n : 0);
          if (local_gather)
            for (unsigned int i = 0; i < n; ++i)
              {
                local_u(i) = u.local_element(local_index[i]);
                if (du)
                  local_du(i) = du->local_element(local_index[i]);
              }
          else
            {
              k.cell->get_dof_values(u, local_u);
              if (du)
                k.cell->get_dof_values(*du, local_du);
            }
          if (reference_kernel)
            hp_values->reinit(k.cell);
          sym_grad.resize(n);
          start_cell(n);
          for (unsigned int q = 0; q < n_q_points; ++q)
            {
              const Tensor<1, dim> *gradient = nullptr;
              if (reference_kernel)
                {
                  const auto &values = hp_values->get_present_fe_values();
                  if (finite)
                    {
                      reference_gradient.resize(n_scalar);
                      for (unsigned int i = 0; i < n; ++i)
                        reference_gradient[shape[i].second] =
                          values.shape_grad_component(i, q, shape[i].first);
                      gradient = reference_gradient.data();
                    }
                  else
                    for (unsigned int i = 0; i < n; ++i)
                      sym_grad[i] =
                        values[displacement].symmetric_gradient(i, q);
                }
              else
                {
                  gradient =
                    &kernel_gradients[k.gradient_offset + q * n_scalar];
                  if (!finite)
                    for (unsigned int i = 0; i < n; ++i)
                      sym_grad[i] = symmetric_row(shape[i].first,
                                                  gradient[shape[i].second]);
                }
              PointData data{k.cell,
                             k.material,
                             q,
                             reference_kernel
                               ? hp_values->get_present_fe_values().JxW(q) *
                                   thickness_scale
                               : kernel_JxW[c * n_q_points + q],
                             sym_grad,
                             {},
                             {},
                             finite ? &finite_point : nullptr};
              if (finite)
                finite_point_kinematics(local_u,
                                        du ? &local_du : nullptr,
                                        shape,
                                        gradient,
                                        sym_grad,
                                        data,
                                        finite_point);
              else
                for (unsigned int i = 0; i < n; ++i)
                  {
                    data.strain += local_u(i) * sym_grad[i];
                    if (du)
                      data.dstrain += local_du(i) * sym_grad[i];
                  }
              point(data);
            }
          finish_cell(CellDoFs{dofs,
                               (local_scatter && !k.constrained) ? local_index
                                                                 : nullptr});
        }
    }



    template <int dim>
    void
    BulkPlies<dim>::add(const discretization::Evaluation &evaluation)
    {
      using Mode = discretization::Evaluation::Mode;
      switch (evaluation.mode)
        {
          case Mode::residual:
            add_residual(*evaluation.u,
                         *evaluation.f,
                         evaluation.formulation.secant_face_symmetry);
            break;
          case Mode::elastic_operator:
            add_point_stress_forces(
              *evaluation.u, *evaluation.f, [&](const PointData &p) {
                return point_stiffness[p.cell->active_cell_index() *
                                         n_q_points +
                                       p.q] *
                       p.strain;
              });
            break;
          case Mode::tangent_action:
            add_tangent_action(*evaluation.u, *evaluation.du, *evaluation.f);
            break;
          case Mode::tangent:
            add_tangent(*evaluation.u, *evaluation.constraints, *evaluation.K);
            break;
          case Mode::external_force:
          case Mode::damping:
            // Loads and damping are terms of their own.
            break;
        }
    }



    template <int dim>
    void
    BulkPlies<dim>::add_residual(const VectorType &u,
                                 VectorType       &f,
                                 const bool        secant_face_symmetry)
    {
      MaterialUpdateStatistics statistics;
      Vector<double>           local_f;
      material::MaterialState  scratch;
      // Cell means of C eps - sigma for the DE face fluxes.
      const bool track_correction =
        parameters.has_discrete_region() && has_history();
      if (track_correction)
        {
          coupling.stress_correction.assign(triangulation.n_active_cells(),
                                            SymmetricTensor<2, dim>());
        }
      if (track_correction && secant_face_symmetry)
        coupling.trial_symmetry_weight.assign(triangulation.n_active_cells(),
                                              1.);
      SymmetricTensor<2, dim> correction, elastic_stress;
      double                  largest_stretch_squared = 1.;
      double                  cell_volume             = 0.;
      unsigned int            current_cell            = 0;
      // Inverted cells = erode: the cell being evaluated inverts in this
      // update; the stresses of its evaluated points (quadrature index,
      // S, JxW) for the energy it held.
      bool       eroding = false;
      const bool erosion = parameters.erode_inverted_cells;
      std::vector<std::tuple<unsigned int, SymmetricTensor<2, dim>, double>>
                 cell_stresses;
      const auto start = [&](const unsigned int n) {
        local_f.reinit(n);
        correction     = SymmetricTensor<2, dim>();
        elastic_stress = SymmetricTensor<2, dim>();
        cell_volume    = 0.;
        eroding        = false;
        cell_stresses.clear();
      };
      const auto point = [&](const PointData &p) {
        const unsigned int c = p.cell->active_cell_index();
        current_cell         = c;
        if (coupling.is_eroded(c))
          return;
        if (erosion && p.finite && p.finite->J < parameters.minimum_jacobian)
          {
            // Eroded at the end of the cell (finish): its forces are
            // dropped, the valid points still count their energy.
            if (!eroding && statistics.n_eroded == 0)
              {
                std::ostringstream where;
                where << "the cell centred at (" << p.cell->center()
                      << ") mm (det F = " << p.finite->J
                      << " at its quadrature point " << p.q << ")";
                statistics.first_erosion = where.str();
              }
            eroding = true;
            return;
          }
        if (p.finite && p.finite->J < parameters.minimum_jacobian)
          {
            // An inverted cell (finite kinematics): nothing of the point
            // enters the forces, the driver stops on the failure.
            if (statistics.n_failed == 0)
              statistics.failure = inverted_cell_message(p);
            ++statistics.n_failed;
            return;
          }
        if (p.finite)
          largest_stretch_squared =
            std::max(largest_stretch_squared,
                     eigenvalues(
                       symmetrize(transpose(p.finite->F) * p.finite->F))[0]);
        SymmetricTensor<2, dim>          stress;
        material::MaterialState         &state = inelastic_material[p.material]
                                                   ? history.trial_state(c, p.q)
                                                   : scratch;
        const material::MaterialResponse r     = point_stress(
          p.cell, p.material, p.q, p.strain, state, stress, nullptr);
        if (inelastic_material[p.material])
          {
            if (state.failure_mode != 0 &&
                state.crack_strain_direction.squaredNorm() > 0.)
              mark_crack_cell(p.cell);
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
        if (erosion)
          cell_stresses.emplace_back(p.q, stress, p.JxW);
        for (unsigned int i = 0; i < local_f.size(); ++i)
          local_f(i) += (stress * p.sym_grad[i]) * p.JxW;
      };
      const auto finish = [&](const CellDoFs &dofs) {
        if (eroding)
          {
            erode_cell(current_cell);
            ++statistics.n_eroded;
            // The elastic energy 1/2 S : C^-1 : S (mJ) of its valid points.
            for (const auto &[q, S, JxW] : cell_stresses)
              statistics.eroded_energy +=
                0.5 *
                (S *
                 (invert(point_stiffness[current_cell * n_q_points + q]) * S)) *
                JxW;
            if (track_correction)
              coupling.stress_correction[current_cell] =
                SymmetricTensor<2, dim>();
            return;
          }
        if (coupling.is_eroded(current_cell))
          return;
        distribute(local_f, dofs, f);
        if (track_correction && cell_volume > 0.)
          {
            coupling.stress_correction[current_cell] = correction / cell_volume;
            // Secant ratio of the cell means, 1 while elastic.
            const double trial = elastic_stress.norm();
            if (secant_face_symmetry && trial > 0.)
              coupling.trial_symmetry_weight[current_cell] =
                1. - std::min(1., correction.norm() / trial);
          }
      };
      for_each_point(u, nullptr, &f, start, point, finish);
      if (track_correction)
        exchange_to_ghosts(triangulation, coupling.stress_correction);
      if (erosion)
        {
          const unsigned int local_eroded = statistics.n_eroded;
          statistics.n_eroded = Utilities::MPI::sum(local_eroded, comm);
          statistics.eroded_energy =
            Utilities::MPI::sum(statistics.eroded_energy, comm);
          if (statistics.n_eroded > 0)
            {
              const unsigned int rank =
                Utilities::MPI::min(local_eroded > 0
                                      ? Utilities::MPI::this_mpi_process(comm)
                                      : numbers::invalid_unsigned_int,
                                    comm);
              statistics.first_erosion =
                Utilities::MPI::broadcast(comm, statistics.first_erosion, rank);
              if (coupling.eroded.size() != triangulation.n_active_cells())
                coupling.eroded.assign(triangulation.n_active_cells(), 0.);
              exchange_to_ghosts(triangulation, coupling.eroded);
            }
        }

      if (finite_kinematics())
        statistics.largest_stretch =
          std::sqrt(Utilities::MPI::max(largest_stretch_squared, comm));
      if (has_history())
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
      last_update = statistics;
    }



    template <int dim>
    void
    BulkPlies<dim>::erode_cell(const unsigned int c)
    {
      if (coupling.eroded.size() != triangulation.n_active_cells())
        coupling.eroded.assign(triangulation.n_active_cells(), 0.);
      coupling.eroded[c] = 1.;
    }



    template <int dim>
    void
    BulkPlies<dim>::add_geometric_stiffness(const PointData               &p,
                                            const SymmetricTensor<2, dim> &S,
                                            FullMatrix<double> &local_K) const
    {
      // Initial-stress term delta_cd grad N_a . S grad N_b (N/mm).
      const auto        &shape    = *p.finite->shape;
      const auto        *gradient = p.finite->gradient;
      const unsigned int n        = shape.size();
      for (unsigned int i = 0; i < n; ++i)
        {
          const Tensor<1, dim> Sg = S * gradient[shape[i].second];
          for (unsigned int j = 0; j < n; ++j)
            if (shape[j].first == shape[i].first)
              local_K(i, j) += (Sg * gradient[shape[j].second]) * p.JxW;
        }
    }



    template <int dim>
    std::string
    BulkPlies<dim>::inverted_cell_message(const PointData &p) const
    {
      std::ostringstream s;
      s << "the cell centred at (" << p.cell->center()
        << ") mm is inverted: det F = " << p.finite->J
        << " at its quadrature point " << p.q
        << ", below Minimum Jacobian = " << parameters.minimum_jacobian
        << " (the mesh cannot follow this deformation there: refine it, "
           "or shorten the load or time step)";
      return s.str();
    }



    template <int dim>
    void
    BulkPlies<dim>::commit()
    {
      if (has_history())
        history.commit();
    }



    template <int dim>
    void
    BulkPlies<dim>::reset()
    {
      if (has_history())
        history.reset_trial();
    }



    template <int dim>
    template <typename StressAt>
    void
    BulkPlies<dim>::add_point_stress_forces(const VectorType &x,
                                            VectorType       &f,
                                            const StressAt   &stress_at) const
    {
      Vector<double> local_f;
      for_each_point(
        x,
        nullptr,
        &f,
        [&](const unsigned int n) { local_f.reinit(n); },
        [&](const PointData &p) {
          const SymmetricTensor<2, dim> stress = stress_at(p);
          for (unsigned int i = 0; i < local_f.size(); ++i)
            local_f(i) += (stress * p.sym_grad[i]) * p.JxW;
        },
        [&](const CellDoFs &dofs) { distribute(local_f, dofs, f); },
        true);
    }



    template <int dim>
    void
    BulkPlies<dim>::prepare_refinement(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      if (has_history())
        material_history().prepare_for_refinement(triangulation);
    }



    template <int dim>
    void
    BulkPlies<dim>::finish_refinement(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      if (has_history())
        material_history().unpack_after_refinement(triangulation);
      setup_mesh_data();
    }



    template <int dim>
    void
    BulkPlies<dim>::prepare_checkpoint(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      if (has_history())
        material_history().prepare_for_serialization(triangulation);
    }



    template <int dim>
    void
    BulkPlies<dim>::finish_restart(
      parallel::distributed::Triangulation<dim> &triangulation)
    {
      if (has_history())
        material_history().deserialize(triangulation);
      setup_mesh_data();
    }



    template <int dim>
    void
    BulkPlies<dim>::add_bulk_viscosity(const VectorType &v,
                                       VectorType       &f,
                                       const double      linear,
                                       const double      quadratic) const
    {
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
    }



    template <int dim>
    void
    BulkPlies<dim>::add_tangent_action(const VectorType &u,
                                       const VectorType &du,
                                       VectorType       &f) const
    {
      Vector<double>          local_f;
      material::MaterialState scratch;
      const bool              track = begin_tangent_correction();
      TangentCorrectionSum    correction;
      for_each_point(
        u,
        &du,
        &f,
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
          if (p.finite)
            {
              // Geometric term: (grad du S)_c . grad N_a.
              const Tensor<2, dim> G =
                p.finite->grad_du * Tensor<2, dim>(stress);
              for (unsigned int i = 0; i < local_f.size(); ++i)
                local_f(i) +=
                  (G[(*p.finite->shape)[i].first] *
                   p.finite->gradient[(*p.finite->shape)[i].second]) *
                  p.JxW;
            }
          if (track)
            add_tangent_correction(p, scratch, D, correction);
        },
        [&](const CellDoFs &dofs) {
          distribute(local_f, dofs, f);
          if (track)
            correction.finish(coupling.tangent_correction);
        });
      if (track)
        exchange_to_ghosts(triangulation, coupling.tangent_correction);
    }



    template <int dim>
    void
    BulkPlies<dim>::add_tangent(const VectorType                &u,
                                const AffineConstraints<double> &constraints,
                                TrilinosWrappers::SparseMatrix  &K) const
    {
      FullMatrix<double>                   local_K;
      std::vector<SymmetricTensor<2, dim>> D_grad;
      material::MaterialState              scratch;
      const bool                           track = begin_tangent_correction();
      TangentCorrectionSum                 correction;
      elastic_tangent.resize(triangulation.n_active_cells());
      // The present cell, and whether its local matrix is the kept one
      // (reused) or is to be kept once formed.
      unsigned int cell_index = 0;
      bool         reused = false, keep = false;
      for_each_point(
        u,
        nullptr,
        nullptr,
        [&](const unsigned int n) {
          local_K.reinit(n, n);
          D_grad.resize(n);
          correction.start(n);
        },
        [&](const PointData &p) {
          if (p.q == 0)
            {
              cell_index         = p.cell->active_cell_index();
              const bool elastic = !p.finite && !inelastic_material[p.material];
              const std::size_t bytes =
                local_K.m() * local_K.n() * sizeof(double);
              reused = elastic && !elastic_tangent[cell_index].empty();
              keep   = elastic && !reused &&
                     elastic_tangent_bytes + bytes <= elastic_tangent_budget;
            }
          if (reused)
            {
              // No history: the correction is zero (the faces read it).
              if (track)
                add_tangent_correction(p, scratch, {}, correction);
              return;
            }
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
          if (p.finite)
            add_geometric_stiffness(p, stress, local_K);
          if (track)
            add_tangent_correction(p, scratch, D, correction);
        },
        [&](const CellDoFs &dofs) {
          if (keep)
            {
              elastic_tangent[cell_index] = local_K;
              elastic_tangent_bytes +=
                local_K.m() * local_K.n() * sizeof(double);
            }
          discretization::add_local_matrix(reused ? elastic_tangent[cell_index]
                                                  : local_K,
                                           dofs.global,
                                           constraints,
                                           K);
          if (track)
            correction.finish(coupling.tangent_correction);
        });
      if (track)
        exchange_to_ghosts(triangulation, coupling.tangent_correction);
    }



    template <int dim>
    bool
    BulkPlies<dim>::begin_tangent_correction() const
    {
      if (!parameters.has_discrete_region() || !has_history())
        return false;
      coupling.tangent_correction.assign(triangulation.n_active_cells(), {});
      return true;
    }



    template <int dim>
    void
    BulkPlies<dim>::add_tangent_correction(
      const PointData               &p,
      const material::MaterialState &state,
      const SymmetricTensor<4, dim> &D,
      TangentCorrectionSum          &correction) const
    {
      // The same points as the residual's correction: plastic ones.
      const bool plastic = inelastic_material[p.material] && state.kappa > 0.;
      const unsigned int            c = p.cell->active_cell_index();
      const SymmetricTensor<4, dim> C_minus_D =
        plastic
          ? SymmetricTensor<4, dim>(point_stiffness[c * n_q_points + p.q] - D)
          : SymmetricTensor<4, dim>();
      correction.add(c, p.JxW, p.sym_grad, plastic ? &C_minus_D : nullptr);
    }



    template <int dim>
    double
    BulkPlies<dim>::dissipated_energy() const
    {
      if (!has_history())
        return 0.;
      hp::FEValues<dim> hp_values(space.mapping,
                                  space.fe,
                                  space.quadrature,
                                  update_JxW_values);
      double            sum = 0.;
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && coupling.inelastic(cell))
          {
            hp_values.reinit(cell);
            const auto &values = hp_values.get_present_fe_values();
            for (unsigned int q = 0; q < n_q_points; ++q)
              sum += history.committed_state(cell->active_cell_index(), q)
                       .dissipated_energy *
                     values.JxW(q) * thickness_scale;
          }
      return Utilities::MPI::sum(sum, comm);
    }



    template <int dim>
    bool
    BulkPlies<dim>::softening_started(
      const typename Triangulation<dim>::active_cell_iterator &cell) const
    {
      for (unsigned int q = 0; q < n_q_points; ++q)
        if (history.committed_state(cell->active_cell_index(), q)
              .failure_mode != 0)
          return true;
      return false;
    }



    template <int dim>
    std::vector<FracturePoint<dim>>
    BulkPlies<dim>::fracture_points() const
    {
      std::vector<FracturePoint<dim>> points;
      if (!has_history())
        return points;
      hp::FEValues<dim> hp_values(space.mapping,
                                  space.fe,
                                  space.quadrature,
                                  update_quadrature_points | update_JxW_values);
      for (const auto &cell : space.dof_handler.active_cell_iterators())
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
                   fv.JxW(q) * thickness_scale / state.band_width,
                   state.failure_mode,
                   state.fracture_indicator,
                   state.cracked});
              }
          }
      return points;
    }



    template <int dim>
    double
    BulkPlies<dim>::process_zone_strain(VectorType &c,
                                        double     *strain_scale) const
    {
      c             = 0.;
      double volume = 0., scale = 0.;
      if (strain_scale)
        *strain_scale = 0.;
      if (!has_history())
        return 0.;
      hp::FEValues<dim>                    hp_values(space.mapping,
                                  space.fe,
                                  space.quadrature,
                                  update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector     displacement(0);
      std::vector<types::global_dof_index> dofs;
      Vector<double>                       local_c;
      for (const auto &cell : space.dof_handler.active_cell_iterators())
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
            hanging.distribute_local_to_global(local_c, dofs, c);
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
    unsigned int
    BulkPlies<dim>::flag_cells_at_failure(const double       threshold,
                                          const unsigned int levels)
    {
      unsigned int flagged = 0;
      if (has_history())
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
    BulkPlies<dim>::fe_cells_at_failure() const
    {
      unsigned int count = 0;
      if (has_history() && parameters.has_discrete_region() &&
          parameters.discrete.region != discretization::RegionType::all)
        for (const auto &cell : space.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() && !space.discrete(cell) &&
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
    CellFields
    BulkPlies<dim>::cell_fields(const VectorType &u) const
    {
      std::vector<typename DoFHandler<dim>::active_cell_iterator> cells(
        triangulation.n_active_cells());
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        cells[cell->active_cell_index()] = cell;
      return cell_fields(u, cells);
    }



    template <int dim>
    CellFields
    BulkPlies<dim>::cell_fields(
      const VectorType                                                  &u,
      const std::vector<typename DoFHandler<dim>::active_cell_iterator> &cells)
      const
    {
      CellFields         fields;
      const unsigned int n_cells = cells.size();
      fields.stress.assign(n_cells, {{0, 0, 0, 0, 0, 0}});
      fields.ply_stress.assign(n_cells, {{0, 0, 0, 0, 0, 0}});
      fields.fibre.assign(n_cells, {{0, 0, 0}});
      fields.rotation.assign(n_cells, 0.);
      fields.kappa.assign(n_cells, 0.);
      fields.plastic_strain.assign(n_cells, 0.);
      fields.failure_index.assign(n_cells, 0.);
      fields.fracture_indicator.assign(n_cells, 0.);
      fields.crack_normal.assign(n_cells, {{0, 0, 0}});
      hp::FEValues<dim>                hp_values(space.mapping,
                                  space.fe,
                                  space.quadrature,
                                  update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector displacement(0);
      std::vector<Tensor<2, dim>>      gradients(n_q_points);
      const bool                       finite       = finite_kinematics();
      double                           max_rotation = 0.;
      for (unsigned int slot = 0; slot < n_cells; ++slot)
        if (const auto &cell = cells[slot];
            cell.state() == IteratorState::valid && cell->is_locally_owned() &&
            // An eroded cell (Inverted cells = erode) shows zero fields.
            !coupling.is_eroded(cell->active_cell_index()))
          {
            hp_values.reinit(cell);
            const auto &values = hp_values.get_present_fe_values();
            values[displacement].get_function_gradients(u, gradients);
            const geometry::Ply &ply   = parameters.ply_of(cell);
            const unsigned int   base  = cell->active_cell_index() * n_q_points;
            const unsigned int   index = cell->active_cell_index();
            double               volume    = 0.;
            material::Vector6    sigma_avg = material::Vector6::Zero();
            material::Vector6    ply_avg   = material::Vector6::Zero();
            Tensor<2, dim>       grad_avg;
            const bool with_history = inelastic_material[ply.material];
            double     kappa = 0., plastic = 0.;
            double     largest_indicator = -1.;
            for (unsigned int q = 0; q < n_q_points; ++q)
              {
                const Eigen::Matrix3d R = to_eigen(point_frame[base + q]);
                const Tensor<2, dim> &H = gradients[q];
                // The point's strain: sym grad u, or E with F = I + H.
                const SymmetricTensor<2, dim> e =
                  finite ? SymmetricTensor<2, dim>(
                             symmetrize(H) + 0.5 * symmetrize(transpose(H) * H))
                         : symmetrize(H);
                material::Vector6 sigma, sigma_ply;
                double            F33 = 1.;
                if (with_history)
                  {
                    // The converged state: stresses of the return map.
                    const material::MaterialState &state =
                      history.committed_state(index, q);
                    sigma     = point_rotation[base + q].T * state.stress;
                    sigma_ply = state.stress;
                    kappa += values.JxW(q) * state.kappa;
                    plastic +=
                      values.JxW(q) * equivalent_strain(state.plastic_strain);
                    fields.failure_index[slot] =
                      std::max(fields.failure_index[slot], state.failure_index);
                    if (state.failure_mode != 0 &&
                        state.fracture_indicator > largest_indicator)
                      {
                        largest_indicator = state.fracture_indicator;
                        fields.fracture_indicator[slot] =
                          state.fracture_indicator;
                        const Eigen::Vector3d n = R * state.crack_normal;
                        for (unsigned int d = 0; d < 3; ++d)
                          fields.crack_normal[slot][d] = n[d];
                      }
                  }
                else
                  {
                    const material::Matrix6 C =
                      material::rotate_stiffness_to_global(
                        ply_stiffness[ply.material], R);
                    material::Vector6 eps;
                    if (dim == 2)
                      eps = material::expand_in_plane_strain(
                        C,
                        parameters.assumption,
                        Eigen::Vector3d(e[0][0], e[1][1], 2. * e[0][1]));
                    else
                      eps = material::voigt_strain<dim>(e);
                    sigma = C * eps;
                    sigma_ply =
                      material::stress_to_global(R.transpose()) * sigma;
                    F33 = std::sqrt(std::max(0., 1. + 2. * eps(2)));
                  }
                if (finite)
                  sigma =
                    cauchy_stress(embed_deformation_gradient<dim>(
                                    unit_symmetric_tensor<dim>() + H, F33),
                                  sigma);
                sigma_avg += values.JxW(q) * sigma;
                ply_avg += values.JxW(q) * sigma_ply;
                grad_avg += values.JxW(q) * H;
                volume += values.JxW(q);
              }
            sigma_avg /= volume;
            grad_avg /= volume;
            const Tensor<2, 3> &R0 = point_frame[base];
            double              rotation;
            if (finite)
              {
                // The current ply frame: R R0 (R of the cell-mean F).
                const Eigen::Matrix3d R =
                  polar_rotation(embed_deformation_gradient<dim>(
                    unit_symmetric_tensor<dim>() + grad_avg, 1.));
                ply_avg =
                  material::stress_to_global((R * to_eigen(R0)).transpose()) *
                  sigma_avg;
                rotation =
                  std::acos(std::clamp(0.5 * (R.trace() - 1.), -1., 1.));
              }
            else
              {
                ply_avg /= volume;
                double w2 = 0.;
                for (unsigned int i = 0; i < dim; ++i)
                  for (unsigned int j = i + 1; j < dim; ++j)
                    w2 += std::pow(0.5 * (grad_avg[i][j] - grad_avg[j][i]), 2);
                rotation = std::sqrt(w2);
              }
            for (unsigned int k = 0; k < 6; ++k)
              {
                fields.stress[slot][k]     = sigma_avg(k);
                fields.ply_stress[slot][k] = ply_avg(k);
              }
            fields.kappa[slot]          = kappa / volume;
            fields.plastic_strain[slot] = plastic / volume;
            for (unsigned int d = 0; d < 3; ++d)
              fields.fibre[slot][d] = R0[d][0];
            fields.rotation[slot] = rotation * 180. / M_PI;
            max_rotation = std::max(max_rotation, fields.rotation[slot]);
          }
      fields.max_rotation = Utilities::MPI::max(max_rotation, comm);
      return fields;
    }



    template class BulkPlies<2>;
    template class BulkPlies<3>;
  } // namespace solver
} // namespace plyfrac
