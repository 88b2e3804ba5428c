#ifndef plyfrac_solver_solid_model_h
#define plyfrac_solver_solid_model_h

#include <plyfrac/base/profiler.h>
#include <plyfrac/contact/contact_context.h>
#include <plyfrac/contact/tied_surfaces.h>
#include <plyfrac/discretization/cell_coupling_data.h>
#include <plyfrac/discretization/crack_faces.h>
#include <plyfrac/discretization/embedded_crack.h>
#include <plyfrac/discretization/face_topology.h>
#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/discretization/force_term.h>
#include <plyfrac/discretization/material_history.h>
#include <plyfrac/interface/crack_inserter.h>
#include <plyfrac/interface/de_face_coupling.h>
#include <plyfrac/interface/interface_registry.h>
#include <plyfrac/material/elastic_constants.h>
#include <plyfrac/material/material_model.h>
#include <plyfrac/material/point_material.h>
#include <plyfrac/solver/bulk_plies.h>
#include <plyfrac/solver/external_loads.h>
#include <plyfrac/solver/model_parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace interface
  {
    template <int dim>
    class FaceHistoryTransfer;
  }

  namespace solver
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * The discretised laminate: mesh (p4est), finite element space,
     * material state at quadrature points, lumped mass, boundary
     * conditions and loads. It evaluates internal and external forces and
     * the stiffness; the explicit and static drivers advance it in time.
     *
     * Forces are in N, displacements in mm, energies in mJ (N mm); in 2-D
     * every integral is multiplied by the model's width.
     */
    template <int dim>
    class SolidModel
    {
    public:
      SolidModel(const ModelParameters<dim> &parameters, MPI_Comm comm);

      /// Build mesh, DoFs, material data, mass and loads.
      void
      setup();

      /**
       * setup() on the mesh of the checkpoint @p file (written by
       * save_checkpoint() on any number of ranks, from the same
       * parameters): the refined p4est forest instead of the refinements
       * of the input, the material and face histories, the crack planes,
       * the opened faces and the eroded cells of the checkpoint, and
       * @p vectors (as many as were saved; owned values, ghosts updated).
       * Collective.
       */
      void
      setup_from_checkpoint(const std::string       &file,
                            std::vector<VectorType> &vectors);

      /**
       * Write the model's part of a checkpoint to @p file (deal.II's
       * Triangulation::save(): the files @p file, @p file_fixed.data,
       * @p file_variable.data and @p file.info): the forest, @p vectors
       * and every cell's history. Collective.
       */
      void
      save_checkpoint(const std::string                     &file,
                      const std::vector<const VectorType *> &vectors);

      /// A vector with the owned and (locally relevant) ghost layout.
      void
      initialize_vector(VectorType &v) const;

      /**
       * Internal force f_int(u) (N). @p u must have ghost values. The result
       * is not condensed: entries on Dirichlet DoFs hold the reaction side.
       * Hanging-node constraints are applied (f condensed onto masters).
       * Material points with history are updated from their committed
       * state to the strain of @p u; the new states are trial states until
       * commit_material_state(). A failed return map never produces NaN:
       * its point keeps the old stress and the failure is counted and
       * described in the result (the caller decides).
       */
      MaterialUpdateStatistics
      internal_force(const VectorType &u, VectorType &f);

      /// K_elastic x (N) with the elastic stiffness of every point, for the
      /// power iteration and stiffness-proportional damping.
      void
      elastic_force(const VectorType &x, VectorType &f) const;

      /// Accept the trial material states of the last internal_force()
      /// (ply points and interface points).
      void
      commit_material_state();

      /**
       * Crack insertion, a step of its own after commit_material_state():
       * the DE faces of cells whose committed ply points passed their crack
       * limit open (interface::CrackInserter; Discrete elements/Open faces
       * of cracked cells). Returns the number of faces opened, all ranks.
       * Collective.
       */
      unsigned int
      insert_cracks();

      /// Go back to the committed material states.
      void
      reset_material_state();

      /**
       * The run's formulation (discretization::Formulation), set by the
       * driver at its start: the explicit driver uses the secant face
       * symmetry, the static one holds the softening interface points on
       * their branch within a load step (from the next internal_force()
       * on, a point softening in its committed state keeps the branch of
       * its last converged update until update_held_branches() changes
       * it). The default (neither) is the law's own choice at every update
       * and the intact symmetry term. Every Evaluation of the force terms
       * carries it.
       */
      void
      set_formulation(const discretization::Formulation &formulation)
      {
        run_formulation = formulation;
      }

      const discretization::Formulation &
      formulation() const
      {
        return run_formulation;
      }

      /**
       * Active-set check after a converged Newton iteration: compare each
       * held branch with the one the law picks at the point's last jump
       * (relative hysteresis @p tolerance) and take the law's where they
       * differ. Returns the number of points changed on all ranks (0: the
       * converged state is consistent). A point that changed twice already
       * in this step is held on the unloading branch instead (its damage
       * lags by one step; this breaks the cycles of a step that would need
       * a snap-back). With @p log, each such point is printed on the
       * standard error.
       */
      unsigned int
      update_held_branches(const double tolerance, const bool log = false);

      /// True if some ply material has history (plasticity, softening).
      bool
      has_material_history() const
      {
        return bulk->has_history();
      }

      /// Energy dissipated by the ply material, committed states (mJ).
      double
      dissipated_energy() const;

      /**
       * Refine and coarsen the cells flagged on the triangulation (and
       * repartition), moving the material history and the vectors in
       * @p vectors (owned values; ghosts are updated) to the new mesh, then
       * rebuild DoFs, mass, constraints and loads.
       */
      void
      refine_and_transfer(const std::vector<VectorType *> &vectors);

      /// True if a point of @p cell (locally owned) has begun to soften or
      /// to yield (its failure mode is set).
      bool
      softening_started(
        const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
        const;

      /**
       * Flag the locally owned cells in which a committed material point
       * reaches the failure index @p threshold, unless they are already
       * @p levels refinements finer than the initial mesh or have begun to
       * soften (splitting them would change the crack band that
       * regularises their dissipation). Returns the number of flagged
       * cells on all ranks.
       */
      unsigned int
      flag_cells_at_failure(const double threshold, const unsigned int levels);

      /**
       * The refinement batch of the drivers: every
       * Solver/Refinement/Interval steps (if a threshold is set) flag
       * (flag_cells_at_failure()) and, if any cell was flagged, refine with
       * refine_and_transfer(). Returns true if the mesh changed.
       */
      bool
      refine_ahead_of_cracks(const unsigned int               step,
                             const std::vector<VectorType *> &vectors);

      /// The bulk plies, the first force term (ply points, their history,
      /// the cell kernel data).
      BulkPlies<dim> &
      bulk_plies()
      {
        return *bulk;
      }

      const BulkPlies<dim> &
      bulk_plies() const
      {
        return *bulk;
      }

      /**
       * With @p reference, the bulk plies and the DE faces read their
       * geometry from FEValues in every evaluation instead of their kernel
       * data (BulkPlies::use_reference_kernel(),
       * interface::DEFaceCoupling::use_reference_kernel()); for the test
       * that both paths agree.
       */
      void
      use_reference_kernels(const bool reference);

      /// Memory of the DE faces' kernel data per face (bytes; 0 without a
      /// DE region).
      double
      kernel_bytes_per_face() const;

      /// The wall time of the tangent assemblies so far (assemble_stiffness()),
      /// in all and per force term, and their number.
      struct TangentAssemblyTime
      {
        unsigned int assemblies    = 0;
        double       total_seconds = 0., bulk_seconds = 0., face_seconds = 0.,
               tie_seconds = 0.;
        /// Locally owned cells and DE faces (with their kernel data) of the
        /// last assembly.
        unsigned int cells = 0, faces = 0;
      };
      const TangentAssemblyTime &
      tangent_assembly_time() const
      {
        return assembly_time;
      }

      /// Committed material state of point @p q of a locally owned cell.
      const material::MaterialState &
      material_state(
        const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
        const unsigned int q) const
      {
        return bulk->material_history().committed_state(
          cell->active_cell_index(), q);
      }

      /// Crack-band width h (mm) of a cell: measure^(1/dim) / degree.
      double
      characteristic_length(const unsigned int active_cell_index) const
      {
        return bulk->characteristic_length(active_cell_index);
      }

      /// Warnings found at setup (cells too large for a softening mode).
      const std::vector<std::string> &
      setup_warnings() const
      {
        return bulk->setup_warnings();
      }

      /// External force vector at time t (N), condensed like internal_force:
      /// the ExternalLoads term in Mode::external_force.
      void
      external_force(const double t, VectorType &f);

      /// Inverted cells = erode: zero @p f at the DoFs of eroded DE cells
      /// (their loads go with them).
      void
      remove_loads_of_eroded_cells(VectorType &f) const;

      /**
       * Assemble the tangent stiffness K (N/mm) at @p u (ghosted) with the
       * (homogeneous) constraints eliminated: the elastic stiffness, or the
       * algorithmic tangent D_ct of the points with history, evaluated from
       * their committed states (not symmetric while softening). The
       * sparsity pattern is built on the first call.
       */
      void
      assemble_stiffness(const VectorType                        &u,
                         const dealii::AffineConstraints<double> &constraints,
                         dealii::TrilinosWrappers::SparseMatrix  &K) const;

      /**
       * f = K_t(u) du (N): the tangent of assemble_stiffness() applied to
       * @p du (both ghosted), without eliminating any constraint; used to
       * lift prescribed displacement increments into a Newton step.
       */
      void
      tangent_action(const VectorType &u,
                     const VectorType &du,
                     VectorType       &f) const;


      /// True if the tangent may be unsymmetric (some material softens).
      bool
      tangent_may_be_unsymmetric() const
      {
        // Finite kinematics: the DE faces' consistency flux is
        // differentiated exactly, their symmetry term keeps its linear form.
        return has_material_history() ||
               registry.interlaminar_law() != nullptr ||
               (parameters.finite_kinematics() && has_discrete_region());
      }

      /// True if the locally owned DoF with local index k (0 <= k <
      /// locally owned size) carries a Dirichlet condition.
      bool
      is_dirichlet_local(const unsigned int k) const
      {
        return dirichlet_flag[k];
      }

      /// Local indices of the owned Dirichlet DoFs.
      const std::vector<std::pair<unsigned int, int>> &
      owned_dirichlet_dofs() const
      {
        return owned_dirichlet;
      }

      /// Weight of each owned DoF (local index) in energy sums: 0 on
      /// hanging-node DoFs, whose motion their masters carry, else 1.
      const std::vector<double> &
      energy_weights() const
      {
        return energy_weight;
      }

      /// Hanging-node constraints plus Dirichlet values of time t.
      void
      make_constraints(const double                       t,
                       dealii::AffineConstraints<double> &constraints,
                       const bool                         homogeneous) const;

      /// Set the Dirichlet DoFs of @p u (owned entries) to their values at t.
      void
      apply_dirichlet_values(const double t, VectorType &u) const;

      /// Zero the Dirichlet DoFs of @p v.
      void
      zero_dirichlet(VectorType &v) const;

      /// Lumped (diagonal) mass (t), condensed on hanging nodes.
      const VectorType &
      lumped_mass() const
      {
        return mass;
      }

      /// Reaction (N) per boundary id with Dirichlet conditions, from the
      /// residual r = f_int + M a - f_ext on the Dirichlet DoFs.
      std::map<dealii::types::boundary_id, dealii::Tensor<1, dim>>
      reactions(const VectorType &residual) const;

      /**
       * Reaction (N) at each point of Boundary conditions/Pinned points,
       * in the order of pinned_points(): the sum over every node held at
       * the point (the DE cells meeting there each have their own) of the
       * residual on its held components; the other components are zero.
       */
      std::vector<dealii::Tensor<1, dim>>
      pinned_reactions(const VectorType &residual) const;

      /// The distinct pinned points (mm), in the order of the entry.
      const std::vector<dealii::Point<dim>> &
      pinned_points() const
      {
        return pinned_locations;
      }

      /// Displacement (mm) at each probe point.
      std::vector<dealii::Tensor<1, dim>>
      probe_values(const VectorType &u) const;

      /// Cell-averaged stresses, fibre directions and rotations.
      CellFields
      cell_fields(const VectorType &u) const;

      /// The same for @p cells only (BulkPlies::cell_fields(); collective).
      CellFields
      cell_fields(
        const VectorType &u,
        const std::vector<
          typename dealii::DoFHandler<dim>::active_cell_iterator> &cells) const;

      /// The cell holding each probe point on the one rank that evaluates
      /// it; an invalid iterator on the other ranks.
      std::vector<typename dealii::DoFHandler<dim>::active_cell_iterator>
      probe_cells() const;

      /// Total applied load factors: the vector sum of point, patch and
      /// body forces at time t (N).
      dealii::Tensor<1, dim>
      applied_load(const double t) const;

      /// K_elastic x (N) with the elastic stiffness of every point; with
      /// @p penalty_only_inelastic_faces the faces next to inelastic plies
      /// couple by the penalty alone (the explicit runs' operator once a
      /// cell softens).
      void
      elastic_operator(const VectorType &x,
                       VectorType       &f,
                       const bool        penalty_only_inelastic_faces) const;

      /// True if some ply material has history (elastic-plastic or
      /// softening).
      bool
      has_inelastic_material() const
      {
        return bulk->has_history();
      }


      /// Largest eigenvalue of M^{-1} K by @p n power iterations (1/s^2,
      /// solver::max_eigenvalue_estimate());
      /// in explicit runs with softening plies in a DE region the larger
      /// of those of the operator with the full face coupling and with the
      /// penalty alone on the faces next to those plies.
      double
      max_eigenvalue_estimate(const unsigned int n) const;

      MPI_Comm                                          comm;
      ModelParameters<dim>                              parameters;
      dealii::parallel::distributed::Triangulation<dim> triangulation;
      std::unique_ptr<discretization::FESpace<dim>>     space;
      dealii::AffineConstraints<double>                 hanging_constraints;
      /// Wall time per phase of the run (printed at its end).
      mutable Profiler profiler;

      /// Faces with a history, all ranks: areas of delaminated and damaged
      /// interlaminar faces and of opened crack faces (mm^2), the energy
      /// the interface laws and friction dissipated (mJ). Collective.
      interface::InterfaceStatistics
      interface_statistics() const;

      /// Beyond @p t_turn (s) the histories of every load and prescribed
      /// displacement continue straight with their slope before it
      /// (TimeFunction::value_continued()): path following's bordered
      /// Newton may try load factors past a turn of the history.
      /// Infinity (the default) = never.
      void
      continue_histories_after(const double t_turn);

      /// Failed interface points, all ranks, that close into contact or
      /// open again in the increment being solved (trial against committed
      /// states). Collective.
      unsigned int
      interface_contact_changes() const;

      /**
       * Number of cells of the FE (continuous) region, over all ranks, in
       * which some point's committed failure index has reached 1: the DE
       * region does not cover the damage. 0 without a DE region, with the
       * whole structure DE, or without a material that has a failure
       * criterion.
       */
      unsigned int
      fe_cells_at_failure() const;

      /**
       * After a converged step at time @p t (s): the message to warn, once
       * per run, that cells of the FE region have reached the failure
       * criterion; empty if there are none or the warning was given.
       */
      std::string
      fe_failure_warning(const double t) const;

      /// A ply material point that has begun to soften (a crack band).
      using FracturePoint = solver::FracturePoint<dim>;

      /// The committed softening points of the locally owned cells.
      std::vector<FracturePoint>
      fracture_points() const;

      /// Cracked area (mm^2, all ranks) of each ply: the crack areas of
      /// its points that passed the crack limit.
      std::vector<double>
      cracked_area_by_ply() const;

      /// Areas of one interlaminar interface (the faces between two plies).
      struct InterfaceArea
      {
        /// The plies on either side (lower number first).
        unsigned int lower_ply, upper_ply;
        /// Failed (delaminated) and softening (damaged) area (mm^2; x width
        /// in 2-D), as in interface_statistics().
        double delaminated, damaged;
      };

      /// The areas of every pair of plies with interlaminar points, ordered
      /// by the pair (all ranks). Collective.
      std::vector<InterfaceArea>
      interface_areas_by_ply_pair() const;

      /// Opened crack faces of each ply (3-D): their area (mm^2, all ranks)
      /// and the part of it whose normals lie within @p tolerance degrees
      /// of the ply's in-plane transverse direction (-sin a, cos a, 0),
      /// i.e. cracks along the fibres. Empty in 2-D.
      std::vector<std::pair<double, double>>
      crack_alignment_by_ply(const double tolerance) const;

      /// One quadrature point of an interface face with a history.
      struct InterfacePoint
      {
        /// Location (mm) and unit normal (from the canonical side).
        dealii::Point<dim>     location;
        dealii::Tensor<1, dim> normal;
        /// Area (mm^2, the 2-D width included) the point stands for.
        double area;
        /// Active cell index and face number of the canonical side.
        unsigned int cell, face;
        /// True for an opened crack face inside a ply (else interlaminar).
        bool crack;
        /// Converged state: status, damage, contact, local jump (mm; normal
        /// gap first, then slip), traction (MPa), energies (mJ/mm^2).
        interface::InterfaceState state;
      };

      /// The committed state of every locally owned interface point
      /// (interlaminar faces with a law, from setup on; opened crack faces;
      /// tied faces).
      std::vector<InterfacePoint>
      interface_points() const;

      /**
       * Path following by crack opening: the linear functional c with
       * c . u = mean opening (mm) of the process zone, i.e. of the
       * interface points that are softening in their committed state, each
       * measured along its committed opening from the law's origin (along
       * the face normal if that is zero) and weighted by its area. Writes c
       * (not ghosted, hanging-node constraints applied) and returns the zone's
       * area (mm^2, all ranks); 0 and c = 0 if no point is softening. If
       * @p softening_range is given, it receives the zone's mean effective
       * opening from onset to full damage (mm), the scale of the
       * increments. With finite kinematics each opening is measured along
       * its direction in the frame of the current configuration @p u.
       */
      double
      process_zone_opening(const VectorType &u,
                           VectorType       &c,
                           double           *softening_range = nullptr) const;

      /**
       * Path following in the ply material: the linear functional c with
       * c . u = mean strain (dimensionless) of the crack bands, i.e. of the
       * ply points that soften in their committed state (fracture
       * indicator below 1), each measured along its committed plastic
       * strain direction (ply frame, unit) and weighted by its volume.
       * Writes c like process_zone_opening() and returns the bands' volume
       * (mm^3, all ranks); 0 and c = 0 if no point softens. If @p
       * strain_scale is given, it receives the bands' mean strain along
       * that direction (the scale of the increments).
       */
      double
      process_zone_strain(VectorType &c, double *strain_scale = nullptr) const;

      /// True if some cells carry FE_DGQ (a DE region exists).
      /**
       * Per active cell: bit f set if face f of the (locally owned) cell is
       * an opened DE face, a crack face or an interlaminar face all of
       * whose points have failed in the committed state (tied faces are
       * not). Both sides of such a face have the bit. Entries of other
       * cells are unspecified. Collective.
       */
      std::vector<unsigned int>
      opened_face_masks() const;

      /// Number of opened DE faces (see opened_face_masks()), counted once
      /// per face, over all ranks. Collective.
      std::uint64_t
      n_opened_faces() const;

      /// What the contact terms see of the model (contact::SurfaceContact).
      contact::ContactContext<dim>
      contact_context() const;

      /// Tied Gauss points (Contact/Tied surfaces) over all ranks.
      std::uint64_t
      n_tied_points() const
      {
        return ties ? ties->n_points() : 0;
      }

      /// Tied Gauss points whose partner cell is owned by another rank.
      std::uint64_t
      n_remote_tied_points() const
      {
        return ties ? ties->n_remote_points() : 0;
      }

      /// The ply of @p cell (its material id is the ply index).
      template <typename Iterator>
      const geometry::Ply &
      ply_of(const Iterator &cell) const
      {
        return parameters.ply_of(cell);
      }

      /// True if some cells are discrete elements (FE_DGQ).
      bool
      has_discrete_region() const
      {
        return parameters.has_discrete_region();
      }

    private:
      using CellStates = std::vector<std::vector<double>>;

      /// The dimension, the coarse cells and a moment of their vertices:
      /// a checkpoint's mesh loads only onto the same coarse mesh.
      std::string
      coarse_mesh_signature() const;

      /// Copies of @p vectors with the ghost values, as the mesh transfers
      /// (refinement, checkpoint) read them.
      std::vector<VectorType>
      ghosted_copies(const std::vector<const VectorType *> &vectors) const;

      /// setup() or setup_from_checkpoint() (@p checkpoint not empty).
      void
      setup_model(const std::string       &checkpoint,
                  std::vector<VectorType> *vectors);

      /// The last cell data of a checkpoint: erosion and the crack
      /// inserter's masks and planes; checks the vector count.
      void
      restore_cell_states(std::vector<VectorType> &vectors);

      /// The bulk plies (ply points, their history and crack tracking),
      /// the first force term.
      std::unique_ptr<BulkPlies<dim>> bulk;

      /// The DE faces (interior penalty, transition faces, interlaminar
      /// laws, crack faces); null without a DE region.
      std::unique_ptr<interface::DEFaceCoupling<dim>> de_faces;

      /// The interface points: laws, face records, held branches
      /// (interface::InterfaceRegistry); records are created by the face
      /// loops.
      mutable interface::InterfaceRegistry<dim> registry;
      /// The tied surfaces (Contact/Tied surfaces); null without ties.
      std::unique_ptr<contact::TiedSurfaces<dim>> ties;
      /// The force terms (bulk plies, DE faces, ties) in their order of
      /// evaluation; owned by the members above.
      std::vector<discretization::ForceTerm<dim> *> force_terms;
      /// Add every force term's part of @p evaluation; with @p timed each
      /// in its Profiler phase.
      void
      add_force_terms(const discretization::Evaluation &evaluation,
                      const bool                        timed) const;
      /// See tangent_assembly_time().
      mutable TangentAssemblyTime assembly_time;

      /// Crack insertion (Discrete elements/Open faces of cracked cells):
      /// opens the DE faces of cracked cells; null without it.
      std::unique_ptr<interface::CrackInserter<dim>> crack_inserter;
      /// The commit of commit_material_state() before crack insertion:
      /// interface points start their law at onset, trial states become
      /// committed, ply histories are committed.
      void
      commit_states();
      /// True once fe_failure_warning() has returned a warning.
      mutable bool fe_failure_warned = false;

      /**
       * DoFs whose support point lies on a face of boundary @p id, with
       * their vector component (FE_Q and FE_DGQ cells alike; DG nodes on
       * the face carry the trace there), of the locally owned and the
       * ghost cells.
       */
      std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>
      boundary_dofs(const dealii::types::boundary_id id) const;

      void
      setup_dofs();
      void
      setup_mass();
      /// Every boundary id of the boundary conditions and of the contact,
      /// tied and impactor surfaces is on a face, else an InputError.
      void
      check_boundary_ids() const;
      void
      setup_dirichlet_dofs();
      void
      setup_dof_lists();
      /// The external loads and the probes.
      void
      setup_loads();
      /// The cell and reference point of each probe (one rank each).
      void
      setup_probes();
      /// Zero conditions of the pinned points in setup_dirichlet_dofs().
      void
      mark_pinned_points();
      /**
       * Hold @p dof by @p condition (of add_condition()): the prescribed
       * displacement of that index, or zero (-1). A DoF already held at
       * another value is a conflict, counted for
       * report_dirichlet_conflicts().
       */
      void
      fix_dof(const dealii::types::global_dof_index dof,
              const int                             prescribed_index,
              const unsigned int                    condition);
      /// Register a condition for fix_dof(): its entry and the text of
      /// messages (the entry, then @p where); its index.
      unsigned int
      add_condition(const std::string &entry, const std::string &where);
      /// An InputError on every rank, naming both conditions, if any rank
      /// found a DoF held at two values.
      void
      report_dirichlet_conflicts();

      /// Value (mm) of each prescribed displacement at time t.
      std::vector<double>
      prescribed_values(const double t) const;

      /// Out-of-plane scale of every integral: the width in 2-D, else 1.
      double
      thickness_scale() const;

      /// Per-cell data of the face terms (stiffness, stress correction,
      /// secant weights, tangent correction, inelastic plies).
      mutable discretization::CellCouplingData<dim> coupling;

      VectorType mass;
      /// Dirichlet DoFs (locally relevant) and the index of the prescribed
      /// condition that sets them (-1: zero).
      std::map<dealii::types::global_dof_index, int> dirichlet_dofs;
      /// The conditions of setup_dirichlet_dofs() while it runs.
      struct DirichletConflicts
      {
        /// (entry, message text) of each condition, and each held DoF's.
        std::vector<std::pair<std::string, std::string>>        conditions;
        std::map<dealii::types::global_dof_index, unsigned int> condition_of;
        unsigned int                                            count = 0;
        std::string first, second, second_entry;
      } dirichlet_conflicts;
      /// The owned ones by local index, with their condition (-1: zero).
      std::vector<std::pair<unsigned int, int>> owned_dirichlet;
      std::vector<bool>                         dirichlet_flag;
      std::vector<double>                       energy_weight;
      std::map<
        dealii::types::boundary_id,
        std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>>
        reaction_dofs;
      /// The distinct pinned points and, per point, its held DoFs that this
      /// rank owns (with their component).
      std::vector<dealii::Point<dim>> pinned_locations;
      std::vector<
        std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>>
        pinned_dofs;

      ExternalLoads<dim> external_loads;
      /// See continue_histories_after().
      double history_turn = std::numeric_limits<double>::infinity();

      /// Set by the driver (set_formulation()).
      discretization::Formulation run_formulation;

      struct ProbeLocation
      {
        bool                                                   found = false;
        typename dealii::DoFHandler<dim>::active_cell_iterator cell;
        dealii::Point<dim>                                     unit_point;
      };
      std::vector<ProbeLocation> probe_locations;
    };
  } // namespace solver
} // namespace plyfrac

#endif
