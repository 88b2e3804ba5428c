#ifndef plyfrac_solver_bulk_plies_h
#define plyfrac_solver_bulk_plies_h

#include <plyfrac/base/profiler.h>
#include <plyfrac/discretization/cell_coupling_data.h>
#include <plyfrac/discretization/embedded_crack.h>
#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/discretization/force_term.h>
#include <plyfrac/discretization/material_history.h>
#include <plyfrac/material/elastic_constants.h>
#include <plyfrac/material/material_model.h>
#include <plyfrac/material/point_material.h>
#include <plyfrac/solver/model_parameters.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /// Cell-averaged fields for output (one entry per active cell).
    struct CellFields
    {
      /// Global (Cauchy) stress (MPa), Voigt xx, yy, zz, xy, yz, zx.
      std::vector<std::array<double, 6>> stress;
      /// Stress in the ply frame (MPa), Voigt 11, 22, 33, 12, 23, 31; with
      /// finite kinematics the Cauchy stress in the current ply frame (the
      /// fibres rotated by R of F = R U).
      std::vector<std::array<double, 6>> ply_stress;
      /// Fibre direction (global, unit vector).
      std::vector<std::array<double, 3>> fibre;
      /// Rotation of each cell (degrees): finite kinematics the angle of R
      /// of the polar decomposition of the cell-mean F, else the
      /// infinitesimal rotation |skew grad u|.
      std::vector<double> rotation;
      /// Largest rotation of a cell (degrees).
      double max_rotation = 0.;
      /// Internal variable kappa (cell average; dimensionless).
      std::vector<double> kappa;
      /// Equivalent plastic strain sqrt(2/3 eps_p : eps_p) (cell average).
      std::vector<double> plastic_strain;
      /// Pre-peak failure index (largest of the cell; 1 at first yield).
      std::vector<double> failure_index;
      /// Fracture indicator (largest of the cell; 0 at the peak, 1 fully
      /// softened).
      std::vector<double> fracture_indicator;
      /// Crack normal (global, unit) of the point with the largest fracture
      /// indicator; zero where nothing softens.
      std::vector<std::array<double, 3>> crack_normal;
    };

    /**
     * What one pass of material updates over the cells did (summed over all
     * ranks).
     */
    struct MaterialUpdateStatistics
    {
      /// Points whose return map failed even after sub-stepping.
      unsigned int n_failed = 0;
      /// Points that needed sub-steps.
      unsigned int n_substepped = 0;
      /// Points on the plastic or softening branch in this update.
      unsigned int n_plastic = 0;
      /// Local Newton iterations, summed.
      double local_iterations = 0.;
      /// Finite kinematics: the largest principal stretch of any point
      /// (dimensionless; 1 in small strain), the cheap bound of the explicit
      /// stable step (doc/theory/kinematics.md).
      double largest_stretch = 1.;
      /// Where and why the first failure happened (empty if none).
      std::string failure;
      /**
       * Inverted cells = erode: cells eroded in this update, the elastic
       * energy 1/2 S : C^-1 : S (mJ) of their points that were still valid,
       * and where the first one was.
       */
      unsigned int n_eroded      = 0;
      double       eroded_energy = 0.;
      std::string  first_erosion;
    };

    /// A ply material point that has begun to soften (a crack band).
    template <int dim>
    struct FracturePoint
    {
      /// Location (mm) and ply index.
      dealii::Point<dim> location;
      unsigned int       ply;
      /// Crack area (mm^2) the point stands for once cracked: its
      /// volume (mm^3, the 2-D width included) over its band width.
      double area;
      /// material::FailureMode of the softening, fracture indicator (0
      /// at the peak, 1 fully softened) and whether it passed the crack
      /// limit.
      unsigned int failure_mode;
      double       fracture_indicator;
      bool         cracked;
    };

    /**
     * The bulk plies: the ply material at the quadrature points of every
     * locally owned cell (doc/theory/material.md), as the first force term
     * of the model. It owns the ply models, the elastic stiffness and ply
     * frame of every point, the material history and the crack-band widths;
     * it evaluates the stress divergence f_i = sum_q sigma : eps(phi_i) JxW
     * (N), its tangent (N/mm) and the elastic operator, and fills the cell
     * data the DE faces read (CellCouplingData: stress correction, secant
     * weights, tangent correction). Embedded smeared cracks are tracked
     * from cell to cell (doc/theory/material.md, section 8).
     *
     * Implemented in bulk_plies.cc (setup, the kernel data, the force
     * loops and what the drivers and the output read) and
     * ply_point_update.cc (the point update and crack tracking).
     */
    template <int dim>
    class BulkPlies : public discretization::ForceTerm<dim>
    {
    public:
      /// The referenced objects belong to the model and outlive this one.
      BulkPlies(const ModelParameters<dim> &parameters,
                const dealii::parallel::distributed::Triangulation<dim> &tria,
                const discretization::FESpace<dim>                      &space,
                const dealii::AffineConstraints<double> &hanging,
                discretization::CellCouplingData<dim>   &coupling,
                const double                             thickness_scale,
                MPI_Comm                                 comm);

      /// The ply models and the history storage (once, before the DoFs).
      void
      setup_models();

      /// Point stiffnesses and frames, the faces' cell stiffness and the
      /// crack-band widths of the current mesh (after every refinement).
      void
      setup_mesh_data();

      /**
       * Force (N) and/or tangent (N/mm) of @p evaluation. A residual
       * updates the trial states of the points with history from their
       * committed states (statistics()); the other modes leave them.
       */
      void
      add(const discretization::Evaluation &evaluation) override;

      Profiler::Phase
      phase() const override
      {
        return Profiler::Phase::bulk;
      }

      /// Accept the trial states of the last residual.
      void
      commit() override;

      /// Back to the committed states.
      void
      reset() override;

      /// Attach the material history to the cells.
      void
      prepare_refinement(dealii::parallel::distributed::Triangulation<dim>
                           &triangulation) override;

      /// The material history back on the new cells, and the point data of
      /// the new mesh (setup_mesh_data()).
      void
      finish_refinement(dealii::parallel::distributed::Triangulation<dim>
                          &triangulation) override;

      /// The same data as for a refinement, for a checkpoint.
      void
      prepare_checkpoint(dealii::parallel::distributed::Triangulation<dim>
                           &triangulation) override;

      /// The data of prepare_checkpoint() from a load()ed mesh.
      void
      finish_restart(dealii::parallel::distributed::Triangulation<dim>
                       &triangulation) override;

      /// The material updates of the last residual, summed over all ranks.
      const MaterialUpdateStatistics &
      statistics() const
      {
        return last_update;
      }

      /// Bulk viscosity force (N) at the velocity @p v into @p f (added);
      /// see solver::BulkViscosity.
      void
      add_bulk_viscosity(const VectorType &v,
                         VectorType       &f,
                         const double      linear,
                         const double      quadratic) const;

      /// True if some ply material has history (plasticity, softening).
      bool
      has_history() const
      {
        return !history.empty();
      }

      /// True if the ply material @p material has history.
      bool
      inelastic(const unsigned int material) const
      {
        return inelastic_material[material];
      }

      /// The material history (committed and trial states of the points).
      discretization::MaterialHistory<dim> &
      material_history()
      {
        return history;
      }

      const discretization::MaterialHistory<dim> &
      material_history() const
      {
        return history;
      }

      /// Ply frames of the points of cells with history.
      const std::vector<material::PointFrame> &
      point_frames() const
      {
        return point_rotation;
      }

      /// Crack-band width h (mm) of a cell: measure^(1/dim) / degree.
      double
      characteristic_length(const unsigned int active_cell_index) const
      {
        return cell_size[active_cell_index];
      }

      /// Elastic stiffness (MPa) of point @p q of a locally owned cell.
      const dealii::SymmetricTensor<4, dim> &
      elastic_stiffness(const unsigned int active_cell_index,
                        const unsigned int q) const
      {
        return point_stiffness[active_cell_index * n_q_points + q];
      }

      /// Warnings of the last setup_mesh_data() (cells too large for a
      /// softening mode).
      const std::vector<std::string> &
      setup_warnings() const
      {
        return warnings;
      }

      /// Energy dissipated by the ply material, committed states (mJ, all
      /// ranks). Collective.
      double
      dissipated_energy() const;

      /// True if a point of @p cell (locally owned) has begun to soften or
      /// to yield (its failure mode is set).
      bool
      softening_started(
        const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
        const;

      /// See SolidModel::flag_cells_at_failure().
      unsigned int
      flag_cells_at_failure(const double threshold, const unsigned int levels);

      /// See SolidModel::fe_cells_at_failure().
      unsigned int
      fe_cells_at_failure() const;

      /// The committed softening points of the locally owned cells.
      std::vector<FracturePoint<dim>>
      fracture_points() const;

      /// See SolidModel::process_zone_strain().
      double
      process_zone_strain(VectorType &c, double *strain_scale) const;

      /// Cell-averaged stresses, fibre directions and rotations of @p u
      /// (indexed by active_cell_index(); collective).
      CellFields
      cell_fields(const VectorType &u) const;

      /**
       * The same for the cells of @p cells only: entry k of each field is
       * cells[k]'s; zero where cells[k] is invalid or not locally owned.
       * Collective (every rank calls it, with its own list).
       */
      CellFields
      cell_fields(
        const VectorType &u,
        const std::vector<
          typename dealii::DoFHandler<dim>::active_cell_iterator> &cells) const;

    private:
      /// What a point of finite kinematics carries besides PointData, kept
      /// apart so that the small-strain loop fills none of it.
      struct FinitePoint
      {
        /// The scalar shape gradients (1/mm) at q, shape function i being
        /// scalar function shape[i].second in component shape[i].first.
        const dealii::Tensor<1, dim>                             *gradient;
        const std::vector<std::pair<unsigned int, unsigned int>> *shape;
        /// The deformation gradient, its determinant and grad du.
        dealii::Tensor<2, dim> F, grad_du;
        double                 J;
      };

      /// What the cell loop of for_each_point() hands to a kernel at one
      /// quadrature point of a locally owned cell.
      struct PointData
      {
        typename dealii::DoFHandler<dim>::active_cell_iterator cell;
        /// Index of the cell's ply material.
        unsigned int material;
        unsigned int q;
        /// JxW (mm^dim) times the out-of-plane scale (mm^3 in all cases).
        double JxW;
        /// Symmetric gradients of the cell's shape functions at q; with
        /// finite kinematics the variations of E, sym(F^T grad phi_i).
        const std::vector<dealii::SymmetricTensor<2, dim>> &sym_grad;
        /// Strain of u (finite kinematics: Green-Lagrange E), and its
        /// derivative along du if one was given (else zero).
        dealii::SymmetricTensor<2, dim> strain, dstrain;
        /// Finite kinematics only (else null).
        const FinitePoint *finite;
      };


      /// The DoFs of a cell as the cell loop hands them to finish_cell():
      /// global indices, and the vectors' local indices (null if the
      /// cell has a hanging-node constrained DoF or the vectors of the
      /// loop do not have the model's layout).
      struct CellDoFs
      {
        const std::vector<dealii::types::global_dof_index> &global;
        const unsigned int                                 *local;
      };

      /**
       * The one loop over the locally owned cells and their quadrature
       * points behind the force, tangent and stiffness evaluations:
       * start_cell(n) before the points of a cell with n shape functions,
       * point(PointData) at each point, finish_cell(CellDoFs) after them.
       * The geometry comes from the kernel data of setup_kernel_data(), so
       * no FEValues is reinitialised: the gradients and JxW are those an
       * hp::FEValues gives, bit for bit. @p target: the vector the loop
       * adds to, if any (its layout decides CellDoFs::local). With
       * finite kinematics the points carry E(u), its variations and F
       * (doc/theory/kinematics.md), unless @p linear (the elastic operator
       * and the bulk viscosity are linear in their argument).
       */
      template <typename StartCell, typename Point, typename FinishCell>
      void
      for_each_point(const VectorType &u,
                     const VectorType *du,
                     const VectorType *target,
                     const StartCell  &start_cell,
                     const Point      &point,
                     const FinishCell &finish_cell,
                     const bool        linear = false) const;

      /// Whether the loops use finite kinematics (Kinematics = finite).
      bool
      finite_kinematics() const
      {
        return parameters.finite_kinematics();
      }

      /// f += local_f on the DoFs of @p dofs (the hanging-node constraints
      /// applied).
      void
      distribute(const dealii::Vector<double> &local_f,
                 const CellDoFs               &dofs,
                 VectorType                   &f) const;

      /// Per-cell data of the cell loop, computed once per mesh: the real
      /// shape gradients and JxW of every point, the DoF indices.
      void
      setup_kernel_data();


      /// One locally owned cell of the cell loop.
      struct KernelCell
      {
        typename dealii::DoFHandler<dim>::active_cell_iterator cell;
        /// Ply material, active FE index, number of DoFs.
        unsigned int material, fe_index, n_dofs;
        /// Start of the cell's entries in kernel_dofs / kernel_local_dofs
        /// and in kernel_gradients (q-major, then scalar shape function).
        std::size_t dof_offset, gradient_offset;
        /// True if a DoF of the cell is constrained (hanging node).
        bool constrained;
      };
      std::vector<KernelCell>                      kernel_cells;
      std::vector<dealii::types::global_dof_index> kernel_dofs;
      std::vector<unsigned int>                    kernel_local_dofs;
      /// Real-space gradients (1/mm) of the scalar shape functions.
      std::vector<dealii::Tensor<1, dim>> kernel_gradients;
      /// JxW (mm^dim) times the out-of-plane scale, per cell and point.
      std::vector<double> kernel_JxW;
      /// Per FE index: the vector component and the scalar shape function
      /// of each shape function, and the number of scalar ones.
      std::vector<std::vector<std::pair<unsigned int, unsigned int>>>
                                kernel_shape_index;
      std::vector<unsigned int> kernel_n_scalar;

      /// Read the geometry from an hp::FEValues in every evaluation (the
      /// reference path of use_reference_kernel()).
      bool reference_kernel = false;

    public:
      /// Memory of the kernel data per locally owned cell (bytes).
      double
      kernel_bytes_per_cell() const;

      /**
       * With @p reference, every evaluation reinitialises an hp::FEValues
       * per cell and gathers and scatters through the DoF handler and the
       * constraints (the path the kernel data replace); for the test that
       * both give the same forces and tangents.
       */
      void
      use_reference_kernel(const bool reference)
      {
        reference_kernel = reference;
      }

    private:
      /// Add to @p f (N) the forces of the stress that @p stress_at gives
      /// for each point (PointData of @p x; MPa): f_i += sigma : eps(phi_i)
      /// JxW.
      template <typename StressAt>
      void
      add_point_stress_forces(const VectorType &x,
                              VectorType       &f,
                              const StressAt   &stress_at) const;

      /// The residual: stresses of the trial states, the cells' stress
      /// corrections and (with @p secant_face_symmetry, explicit runs) the
      /// cells' secant weights for the DE faces.
      void
      add_residual(const VectorType &u,
                   VectorType       &f,
                   const bool        secant_face_symmetry);

      /// local_K += the initial-stress term of finite kinematics at point
      /// @p p with the second Piola-Kirchhoff stress @p S (MPa).
      void
      add_geometric_stiffness(const PointData                       &p,
                              const dealii::SymmetricTensor<2, dim> &S,
                              dealii::FullMatrix<double> &local_K) const;

      /// What the residual reports for an inverted point @p p.
      std::string
      inverted_cell_message(const PointData &p) const;

      /// Inverted cells = erode: mark the cell with active index @p c as
      /// eroded (CellCouplingData::eroded).
      void
      erode_cell(const unsigned int c);

      /// f += K_t(u) du, and the cells' tangent corrections.
      void
      add_tangent_action(const VectorType &u,
                         const VectorType &du,
                         VectorType       &f) const;

      /// K += K_t(u) with the constraints eliminated, and the cells'
      /// tangent corrections.
      void
      add_tangent(const VectorType                        &u,
                  const dealii::AffineConstraints<double> &constraints,
                  dealii::TrilinosWrappers::SparseMatrix  &K) const;

      /**
       * Stress (MPa) at point @p q of @p cell for the strain @p strain, and
       * the tangent if @p tangent is not null: elastic points use the
       * precomputed stiffness, points with history are updated from the
       * committed state into @p new_state. At the onset of softening the
       * crack-band width becomes the cell's extent along the crack normal
       * (the update is repeated with it), stored in the state.
       */
      material::MaterialResponse
      point_stress(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
        const unsigned int                     material_index,
        const unsigned int                     q,
        const dealii::SymmetricTensor<2, dim> &strain,
        material::MaterialState               &new_state,
        dealii::SymmetricTensor<2, dim>       &stress,
        dealii::SymmetricTensor<4, dim>       *tangent) const;

      /// Whether the smeared cracks of @p material_index are embedded in
      /// their cells (Q1 plies of a crack-placing model).
      bool
      embeds_cracks(const unsigned int material_index) const;

      /**
       * Crack tracking (doc/theory/material.md, section 8, "Crack
       * tracking"): the plane of a crack opening at point @p q of @p cell
       * with the unit model-frame normal @p normal (nullptr: any normal).
       * The plane of a crack already open in the cell (converged, or at
       * another point in this Newton iterate); else that of a crack of a
       * face neighbour if it crosses the cell (the crack runs on); with
       * @p new_cracks, else a parallel crack's or the cell's own plane.
       * Invalid where the point must stay elastic (or, without
       * @p new_cracks, where no crack runs into the cell).
       */
      discretization::CrackPlane<dim>
      embedded_crack_plane(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
        const unsigned int                                            q,
        const dealii::Tensor<1, dim>                                 *normal,
        const bool new_cracks) const;

      /**
       * Crack index of the tracking (issue 18, item 3: cost in proportion
       * to the cracks): mark @p cell as holding a converged or trial state
       * with an embedded crack plane, and the cell and its face neighbours
       * as near one. Marks are kept until the mesh changes, so they are a
       * superset of the cells that have such a state.
       */
      void
      mark_crack_cell(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell)
        const;

      /// Rebuild the crack index from the states (after a mesh change).
      void
      setup_crack_index();

      /// The embedded crack of a converged or trial @p state at point @p k
      /// (cell * n_q_points + q): its plane, if it has one.
      bool
      state_crack_plane(const material::MaterialState   &state,
                        const unsigned int               k,
                        discretization::CrackPlane<dim> &plane) const;

      /// The failure modes (material::FailureMode values) of a material's
      /// model, for the crack-band size warning.
      std::vector<unsigned int>
      failure_modes(const unsigned int material) const;

      /// Point stiffnesses and frames, and the faces' cell stiffness.
      void
      setup_point_data();

      /// Crack-band widths and the warnings of cells too large for them.
      void
      setup_cell_sizes();

      /// Sums of coupling.tangent_correction, filled in the tangent loops.
      struct TangentCorrectionSum;

      /// Clear coupling.tangent_correction; false if the model needs none.
      bool
      begin_tangent_correction() const;

      /// Add point @p p (its state and algorithmic tangent @p D) to the
      /// sums of its cell.
      void
      add_tangent_correction(const PointData                       &p,
                             const material::MaterialState         &state,
                             const dealii::SymmetricTensor<4, dim> &D,
                             TangentCorrectionSum &correction) const;

      const ModelParameters<dim>                              &parameters;
      const dealii::parallel::distributed::Triangulation<dim> &triangulation;
      const discretization::FESpace<dim>                      &space;
      const dealii::AffineConstraints<double>                 &hanging;
      discretization::CellCouplingData<dim>                   &coupling;
      /// Out-of-plane scale of every integral: the width in 2-D, else 1.
      const double thickness_scale;
      MPI_Comm     comm;

      std::vector<material::Matrix6> ply_stiffness;
      /// One model per ply material, and whether it has history.
      std::vector<std::shared_ptr<const material::MaterialModel>> models;
      std::vector<bool>                    inelastic_material;
      discretization::MaterialHistory<dim> history;
      /// Ply frames of the points of cells with history.
      std::vector<material::PointFrame>            point_rotation;
      std::vector<double>                          cell_size;
      std::vector<std::string>                     warnings;
      std::vector<dealii::SymmetricTensor<4, dim>> point_stiffness;
      /**
       * Local tangents (N/mm) of the cells whose ply material has no
       * history, under small strains: they do not change while the mesh
       * stays, so add_tangent() forms each once after setup and re-adds
       * it (the same matrix to the bit). Empty for the other cells, and
       * for the cells beyond elastic_tangent_budget bytes per rank.
       */
      mutable std::vector<dealii::FullMatrix<double>> elastic_tangent;
      mutable std::size_t                             elastic_tangent_bytes = 0;
      static constexpr std::size_t      elastic_tangent_budget = 512u << 20;
      std::vector<dealii::Tensor<2, 3>> point_frame;
      unsigned int                      n_q_points = 0;
      /// Crack index (mark_crack_cell()): per active cell whether it has,
      /// or is a face neighbour of a cell that has, an embedded crack; and
      /// the cells that have one, by active cell index.
      mutable std::vector<char> crack_in_cell, crack_near_cell;
      mutable std::map<unsigned int,
                       typename dealii::DoFHandler<dim>::active_cell_iterator>
        crack_cells;
      /// The last residual's material updates, summed over all ranks.
      MaterialUpdateStatistics last_update;
    };
  } // namespace solver
} // namespace plyfrac

#endif
