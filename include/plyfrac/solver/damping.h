#ifndef plyfrac_solver_damping_h
#define plyfrac_solver_damping_h

#include <plyfrac/discretization/force_term.h>
#include <plyfrac/solver/model_parameters.h>

#include <memory>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    template <int dim>
    class BulkPlies;
    template <int dim>
    class SolidModel;

    /**
     * Bulk viscosity of explicit runs, a force term of Mode::damping: at
     * each ply point whose volumetric strain rate r = tr(eps(v)) (1/s) is
     * negative, the pressure q = rho l (c_2 l r^2 - c_1 c r) (MPa) with l
     * the cell's characteristic length (mm), c = sqrt(C_max / rho) the
     * fastest wave speed of its material (mm/s; C_max the largest diagonal
     * entry of the rotated stiffness) and the coefficients c_1 (linear),
     * c_2 (quadratic; dimensionless) of Solver/Explicit; stress -q I. It
     * damps the ringing behind compressive fronts and does no work in
     * expansion (doc/theory/foundation.md, "Explicit solver").
     */
    template <int dim>
    class BulkViscosity : public discretization::ForceTerm<dim>
    {
    public:
      BulkViscosity(const BulkPlies<dim> &bulk,
                    const double          linear,
                    const double          quadratic);

      /// f += the viscous forces (N) at the velocity Evaluation::v.
      void
      add(const discretization::Evaluation &evaluation) override;

      Profiler::Phase
      phase() const override
      {
        return Profiler::Phase::bulk;
      }

    private:
      const BulkPlies<dim> &bulk;
      const double          linear, quadratic;
    };

    /**
     * Rayleigh damping of explicit runs, a force term of Mode::damping:
     * f = alpha M v + beta K_elastic v (N) with the lumped (scaled) mass M
     * (t) and the elastic operator of the model.
     */
    template <int dim>
    class RayleighDamping : public discretization::ForceTerm<dim>
    {
    public:
      /// @p mass is the driver's lumped mass vector, read at each add().
      RayleighDamping(const SolidModel<dim>            &model,
                      const discretization::VectorType &mass,
                      const double                      alpha,
                      const double                      beta);

      void
      add(const discretization::Evaluation &evaluation) override;

      Profiler::Phase
      phase() const override
      {
        return Profiler::Phase::bulk;
      }

    private:
      const SolidModel<dim>            &model;
      const discretization::VectorType &mass;
      const double                      alpha, beta;
      discretization::VectorType        stiffness_force;
    };

    /**
     * The damping forces of an explicit run, in order: the bulk viscosity,
     * then Rayleigh damping, each if its Solver/Explicit coefficients are
     * positive.
     */
    template <int dim>
    class ExplicitDamping
    {
    public:
      ExplicitDamping(const SolidModel<dim>            &model,
                      const SolverParameters           &parameters,
                      const discretization::VectorType &mass);

      /// f = C v (N) at the velocity @p v (mm/s; locally owned values, the
      /// ghosts are updated here and zeroed again).
      void
      force(discretization::VectorType &v, discretization::VectorType &f);

    private:
      std::vector<std::unique_ptr<discretization::ForceTerm<dim>>> terms;
    };
  } // namespace solver
} // namespace plyfrac

#endif
