#ifndef plyfrac_discretization_force_term_h
#define plyfrac_discretization_force_term_h

#include <plyfrac/base/profiler.h>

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
        tangent
      };

      Mode mode = Mode::residual;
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
      /// The stable-step operator of explicit runs: every face next to an
      /// inelastic ply couples by the penalty alone.
      bool penalty_only_inelastic_faces = false;

      /// True if the points' trial states follow this evaluation.
      bool
      updates_states() const
      {
        return mode == Mode::residual;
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
     * rejects the states of a step. The model keeps a list of them and
     * evaluates them in order.
     */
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
    };
  } // namespace discretization
} // namespace plyfrac

#endif
