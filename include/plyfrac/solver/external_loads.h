#ifndef plyfrac_solver_external_loads_h
#define plyfrac_solver_external_loads_h

#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/discretization/force_term.h>
#include <plyfrac/solver/loading.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <limits>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /**
     * The external loads of a model: every point load, patch load, boundary
     * traction and body force of LoadingParameters as a nodal force vector
     * at load factor 1 (N) with its total (N) and its own history, so that
     * f_ext(t) = sum_k h_k(t) f_k. A force term of its own: it adds
     * f_ext(Evaluation::time) in Mode::external_force and nothing otherwise
     * (the drivers keep f_ext apart from f_int for the work of the loads).
     */
    template <int dim>
    class ExternalLoads : public discretization::ForceTerm<dim>
    {
    public:
      using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

      /**
       * Build the load vectors on @p space (after distribute_dofs()):
       * faces and cells by the space's quadrature, the point loads on the
       * globally nearest vertex. @p thickness_scale is the width (mm) in
       * 2-D and 1 in 3-D. Throws InputError naming the load's subsection if
       * a patch or traction finds no face. Collective.
       */
      void
      setup(const LoadingParameters<dim>            &loading,
            const discretization::FESpace<dim>      &space,
            const dealii::AffineConstraints<double> &hanging_constraints,
            const double                             thickness_scale,
            const MPI_Comm                           comm);

      /// f += f_ext(time) (N), the sum of the loads times their histories,
      /// for Mode::external_force.
      void
      add(const discretization::Evaluation &evaluation) override;

      Profiler::Phase
      phase() const override
      {
        return Profiler::Phase::bulk;
      }

      /// The total applied force at @p t (N).
      dealii::Tensor<1, dim>
      total(const double t) const;

      /// Beyond @p t_turn (s) every history continues straight
      /// (TimeFunction::value_continued()); infinity = never.
      void
      continue_histories_after(const double t_turn)
      {
        history_turn = t_turn;
      }

      /// Number of loads that act.
      unsigned int
      n_loads() const
      {
        return loads.size();
      }

    private:
      struct Load
      {
        VectorType             vector;
        dealii::Tensor<1, dim> total;
        TimeFunction           history;
      };

      Load &
      new_load(const TimeFunction &history);

      /// f += f_ext(t).
      void
      add_loads(const double t, VectorType &f) const;

      void
      add_point_load(const PointLoad<dim> &load);
      void
      add_patch_load(const PatchLoad<dim> &load);
      void
      add_traction_load(const TractionLoad<dim> &load);
      void
      add_body_force(const BodyForce<dim> &load);

      std::vector<Load>                        loads;
      const discretization::FESpace<dim>      *space       = nullptr;
      const dealii::AffineConstraints<double> *constraints = nullptr;
      double                                   thickness   = 1.;
      double   history_turn = std::numeric_limits<double>::infinity();
      MPI_Comm comm         = MPI_COMM_SELF;
    };
  } // namespace solver
} // namespace plyfrac

#endif
