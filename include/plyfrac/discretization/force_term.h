#ifndef plyfrac_discretization_force_term_h
#define plyfrac_discretization_force_term_h

#include <plyfrac/base/profiler.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

namespace plyfrac
{
  namespace discretization
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * How a run evaluates its model, chosen by the driver once for the whole
     * run (SolidModel::set_formulation()) and carried by every Evaluation,
     * so that no term reads a mode from elsewhere.
     */
    struct Formulation
    {
      /**
       * How the DE faces next to plies with an inelastic material treat the
       * symmetry term {C eps(phi)} n . [[u]] of the interior penalty. Its
       * elastic C is not controlled by a softened cell's energy: kept in
       * full, it made the coupling indefinite (an explicit run gained
       * energy) and lowered the bend's peak 7 % below the continuous FE
       * one. False (implicit): such faces drop it (incomplete interior
       * penalty; consistent, and the tangent stays exact). True (explicit
       * dynamics, which needs a symmetric operator: central differences
       * grow on the complex eigenvalues of an unsymmetric one): the
       * symmetry term is scaled by the smaller secant ratio w of the two
       * cells in the last step (CellCouplingData::symmetry_weight, 1 while
       * elastic) and the consistency flux by min(1, 2 w), so a fully
       * softened cell's faces couple by the penalty alone. With the
       * consistency flux kept in full, the internal work of an explicitly
       * cracking ply fell below the energy it dissipated
       * (doc/user_guide.md, "Discrete elements").
       */
      bool secant_face_symmetry = false;
      /**
       * Static solver: a softening interface point keeps the branch of its
       * last converged update (interface::SofteningBranch) until the
       * active-set check changes it (SolidModel::update_held_branches()).
       */
      bool hold_softening_branches = false;
      /**
       * Finite kinematics (doc/theory/kinematics.md, "DE faces"). True
       * (explicit dynamics): the intact DE faces' symmetry term is the
       * derivative of the consistency flux {P} N and the penalty's
       * acoustic tensor turns with the face, so the face terms are the
       * variation of one objective energy; without it a freely spinning DE
       * body gained energy and went unstable within a fraction of a
       * revolution. False (implicit): the linear symmetry term and the
       * reference penalty, whose tangent is exact (the objective terms'
       * tangent would need second derivatives of P and of the frame).
       */
      bool objective_face_terms = false;
    };

    /**
     * What a force term evaluates, stated once by the caller (no mode flags
     * on the model, no null pointers that select the evaluation). Forces in
     * N, stiffnesses in N/mm.
     */
    struct Evaluation
    {
      enum class Mode
      {
        /// f_int(u); the trial states of the points are updated.
        residual,
        /// K_elastic x (x in u): the elastic (intact) operator, states
        /// untouched; power iteration and stiffness-proportional damping.
        elastic_operator,
        /// f = K_t(u) du without eliminating any constraint (the lift of a
        /// prescribed increment).
        tangent_action,
        /// K_t(u) with the constraints eliminated into K.
        tangent,
        /// f_ext(t): the applied loads at the load factor or time
        /// Evaluation::time (N); terms that are not loads add nothing.
        external_force,
        /// f = C v: the damping forces (N) at the velocity Evaluation::v
        /// (mm/s; bulk viscosity, Rayleigh damping); explicit runs.
        damping
      };

      Mode mode = Mode::residual;
      /// The run's formulation (stamped by SolidModel).
      Formulation formulation;
      /// Displacement (mm, ghosted).
      const VectorType *u = nullptr;
      /// Increment (mm, ghosted) of Mode::tangent_action.
      const VectorType *du = nullptr;
      /// The force vector added to (residual, elastic operator, tangent
      /// action).
      VectorType *f = nullptr;
      /// Constraints and matrix of Mode::tangent.
      const dealii::AffineConstraints<double> *constraints = nullptr;
      dealii::TrilinosWrappers::SparseMatrix  *K           = nullptr;
      /// Velocity (mm/s, ghosted) of Mode::damping.
      const VectorType *v = nullptr;
      /// Load factor or time (s) of Mode::external_force.
      double time = 0.;
      /// Time step (s) of an explicit residual: the rate of a contact
      /// gap is taken over it (0: no rate).
      double dt = 0.;
      /// The stable-step operator of explicit runs: every face next to an
      /// inelastic ply couples by the penalty alone.
      bool penalty_only_inelastic_faces = false;

      /// True if the points' trial states follow this evaluation.
      bool
      updates_states() const
      {
        return mode == Mode::residual;
      }

      /// True for the evaluations of the internal forces (residual,
      /// elastic operator, tangent and its action); false for the loads and
      /// the damping, which the terms of the internal forces ignore.
      bool
      of_internal_forces() const
      {
        return mode == Mode::residual || mode == Mode::elastic_operator ||
               mode == Mode::tangent_action || mode == Mode::tangent;
      }

      /// True if a local matrix is needed (the tangent, or its action).
      bool
      wants_matrix() const
      {
        return mode == Mode::tangent || mode == Mode::tangent_action;
      }

      static Evaluation
      residual(const VectorType &u, VectorType &f)
      {
        Evaluation e;
        e.mode = Mode::residual;
        e.u    = &u;
        e.f    = &f;
        return e;
      }

      /// The residual of an explicit step of size @p dt (s).
      static Evaluation
      explicit_residual(const VectorType &u, const double dt, VectorType &f)
      {
        Evaluation e = residual(u, f);
        e.dt         = dt;
        return e;
      }

      static Evaluation
      external_force(const double time, VectorType &f)
      {
        Evaluation e;
        e.mode = Mode::external_force;
        e.time = time;
        e.f    = &f;
        return e;
      }

      static Evaluation
      damping(const VectorType &v, VectorType &f)
      {
        Evaluation e;
        e.mode = Mode::damping;
        e.v    = &v;
        e.f    = &f;
        return e;
      }

      static Evaluation
      elastic_operator(const VectorType &x,
                       VectorType       &f,
                       const bool        penalty_only_inelastic_faces)
      {
        Evaluation e;
        e.mode                         = Mode::elastic_operator;
        e.u                            = &x;
        e.f                            = &f;
        e.penalty_only_inelastic_faces = penalty_only_inelastic_faces;
        return e;
      }

      static Evaluation
      tangent_action(const VectorType &u, const VectorType &du, VectorType &f)
      {
        Evaluation e;
        e.mode = Mode::tangent_action;
        e.u    = &u;
        e.du   = &du;
        e.f    = &f;
        return e;
      }

      static Evaluation
      tangent(const VectorType                        &u,
              const dealii::AffineConstraints<double> &constraints,
              dealii::TrilinosWrappers::SparseMatrix  &K)
      {
        Evaluation e;
        e.mode        = Mode::tangent;
        e.u           = &u;
        e.constraints = &constraints;
        e.K           = &K;
        return e;
      }
    };

    /**
     * One physics that adds to the residual and the tangent of the model
     * (bulk plies, DE faces, tied surfaces, ...): it declares its couplings in
     * the sparsity pattern, adds to f and K for an Evaluation, and accepts or
     * rejects the states of a step, and moves its per-cell data through a
     * refinement of the mesh. The model keeps a list of them and evaluates
     * them in order.
     */
    template <int dim>
    class ForceTerm
    {
    public:
      virtual ~ForceTerm() = default;

      /// Add the term's couplings to @p dsp (rows: the DoFs the term
      /// writes to).
      virtual void
      add_sparsity(const dealii::AffineConstraints<double> &constraints,
                   dealii::DynamicSparsityPattern          &dsp) const
      {
        (void)constraints;
        (void)dsp;
      }

      /// Add the term's force and/or tangent for @p evaluation.
      virtual void
      add(const Evaluation &evaluation) = 0;

      /// The Profiler phase the term's residual is timed in.
      virtual Profiler::Phase
      phase() const = 0;

      /// The step converged: accept the trial states.
      virtual void
      commit()
      {}

      /// The step was rejected: back to the committed states.
      virtual void
      reset()
      {}

      /// @p triangulation is about to be refined (after
      /// prepare_coarsening_and_refinement()): attach the term's per-cell
      /// data to its cells. Collective.
      virtual void
      prepare_refinement(
        dealii::parallel::distributed::Triangulation<dim> &triangulation)
      {
        (void)triangulation;
      }

      /// @p triangulation was refined and the DoFs distributed again: take
      /// the data back and rebuild what depends on the mesh. Collective.
      virtual void
      finish_refinement(
        dealii::parallel::distributed::Triangulation<dim> &triangulation)
      {
        (void)triangulation;
      }

      /// A checkpoint: attach the term's history to the cells before
      /// Triangulation::save() (issue 22). Collective.
      virtual void
      prepare_checkpoint(
        dealii::parallel::distributed::Triangulation<dim> &triangulation)
      {
        (void)triangulation;
      }

      /// A restart: @p triangulation was load()ed and the DoFs distributed;
      /// take the history back from the cells (in the order of
      /// prepare_checkpoint()) and build what depends on the mesh.
      /// Collective.
      virtual void
      finish_restart(
        dealii::parallel::distributed::Triangulation<dim> &triangulation)
      {
        (void)triangulation;
      }
    };
  } // namespace discretization
} // namespace plyfrac

#endif
