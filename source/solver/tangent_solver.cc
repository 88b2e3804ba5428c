#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/tangent_solver.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <cmath>
#include <sstream>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      /**
       * Linear solver = auto: the largest model (DoFs) that is solved by
       * MUMPS (a sparse direct solve of the DG laminates whose slender
       * cells defeat AMG); larger ones by AMG-preconditioned Krylov
       * solvers, whose memory grows linearly.
       */
      types::global_dof_index
      auto_direct_limit(const int dim)
      {
        return dim == 2 ? 1000000 : 60000;
      }
    } // namespace



    template <int dim>
    TangentSolver<dim>::TangentSolver(const SolverParameters &parameters,
                                      const bool              unsymmetric,
                                      MPI_Comm                comm)
        : parameters(parameters)
        , comm(comm)
        , unsymmetric(unsymmetric)
    {}



    template <int dim>
    void
    TangentSolver<dim>::setup(const SolidModel<dim> &model)
    {
      degree = model.parameters.degree;
      modes  = rigid_body_modes(model.space->mapping, model.space->dof_handler);
      const bool by_size =
        parameters.linear_solver == "auto" &&
        model.space->dof_handler.n_dofs() <= auto_direct_limit(dim);
      use_direct     = parameters.linear_solver == "direct" || by_size;
      direct_package = by_size ? std::string("Amesos_Mumps")
                               : parameters.direct_solver_package;
      use_gmres =
        !use_direct && (parameters.linear_solver == "GMRES" ||
                        (parameters.linear_solver == "auto" && unsymmetric));
      two_level.reset();
      if (!use_direct && parameters.preconditioner == "two-level")
        two_level =
          std::make_unique<TwoLevelPreconditioner<dim>>(*model.space, comm);
    }



    template <int dim>
    std::string
    TangentSolver<dim>::name() const
    {
      if (use_direct)
        return direct_package == "Amesos_Klu" ? "direct (KLU)"
                                              : "direct (MUMPS)";
      return std::string(use_gmres ? "GMRES" : "CG") +
             (two_level ? " (two-level)" : "");
    }



    template <int dim>
    void
    TangentSolver<dim>::factorise_direct()
    {
      // A factorisation that fails (Amesos reports a singular or
      // non-finite matrix by an error code) is the same failure as a
      // singular solve, with its cause, and leads to a cut-back like it.
      kept_factorisation    = false;
      refresh_factorisation = false;
      if (!direct_solver->factorise(*matrix))
        throw RunError(
          "the direct solver (" + direct_package +
          ") could not factorise the tangent: it is singular or has "
          "entries that are not finite; if some part of the model (a "
          "fragment or a ply whose interfaces all failed) has lost all "
          "its supports, set Solver/Static/Stabilisation (e.g. 1e-10) "
          "to hold it");
    }



    template <int dim>
    void
    TangentSolver<dim>::factorise(const TrilinosWrappers::SparseMatrix &K)
    {
      matrix = &K;
      if (use_direct)
        {
          if (!direct_solver)
            direct_solver =
              std::make_unique<DirectFactorisation>(direct_package);
          // Factorisation reuse: the last factorisation serves this
          // tangent too (through GMRES in solve()) unless it is due.
          if (parameters.factorisation_reuse_iterations > 0 &&
              !refresh_factorisation && direct_solver->holds_pattern_of(K))
            {
              kept_factorisation = true;
              return;
            }
          factorise_direct();
          return;
        }
      if (two_level)
        {
          two_level->initialize(K);
          return;
        }
      amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
      initialize_rigid_body_amg<dim>(*amg, K, modes, degree);
    }



    template <int dim>
    void
    TangentSolver<dim>::refine_direct_solution(VectorType       &x,
                                               const VectorType &b)
    {
      // A direct solve of a singular tangent (a part without supports
      // under a force that does not vanish) gives no solution: the linear
      // residual K x - b stays above 1e-4 of b after two steps of iterative
      // refinement (which remove the round-off of a merely ill-conditioned
      // tangent, e.g. a stabilised fragment), or x is not finite.
      VectorType misfit(b), correction(b);
      double     relative = 0.;
      for (unsigned int k = 0; k < 3; ++k)
        {
          matrix->vmult(misfit, x);
          misfit.sadd(-1., b);
          relative = misfit.l2_norm() / std::max(b.l2_norm(), 1e-300);
          if (!std::isfinite(relative) || relative < 1e-10 || k == 2)
            break;
          direct_solver->solve(correction, misfit);
          x += correction;
        }
      if (!std::isfinite(relative) || relative > 1e-4)
        throw RunError(
          "the direct solver found the tangent singular (linear residual " +
          std::to_string(relative) +
          " of the right-hand side): some part of the model (a fragment "
          "or a ply whose interfaces all failed) has lost all its "
          "supports; set Solver/Static/Stabilisation (e.g. 1e-10) to hold "
          "it");
    }



    template <int dim>
    unsigned int
    TangentSolver<dim>::solve(VectorType        &x,
                              const VectorType  &b,
                              const double       norm,
                              const bool         refine,
                              const unsigned int step,
                              const unsigned int iteration)
    {
      if (use_direct)
        {
          // The linear residual iterative refinement reaches on an exact
          // factorisation (refine_direct_solution()).
          constexpr double kept_tolerance = 1e-10;
          if (kept_factorisation)
            {
              const unsigned int allowance =
                parameters.factorisation_reuse_iterations;
              const unsigned int n = direct_solver->solve_preconditioned(
                *matrix, x, b, kept_tolerance, allowance);
              if (n > 0)
                {
                  refresh_factorisation = (2 * n > allowance);
                  return n;
                }
              // The tangent has moved too far: factorise it.
              x = 0.;
              factorise_direct();
            }
          try
            {
              direct_solver->solve(x, b);
            }
          catch (const std::runtime_error &e)
            {
              throw RunError(e.what());
            }
          if (refine)
            refine_direct_solution(x, b);
          return 1;
        }
      SolverControl control(parameters.max_linear_iterations,
                            parameters.linear_tolerance * norm);
      try
        {
          if (use_gmres)
            {
              // Right preconditioning: GMRES measures the true residual.
              SolverGMRES<VectorType> gmres(
                control,
                typename SolverGMRES<VectorType>::AdditionalData(100, true));
              if (two_level)
                gmres.solve(*matrix, x, b, *two_level);
              else
                gmres.solve(*matrix, x, b, *amg);
            }
          else
            {
              SolverCG<VectorType> cg(control);
              if (two_level)
                cg.solve(*matrix, x, b, *two_level);
              else
                cg.solve(*matrix, x, b, *amg);
            }
        }
      catch (const SolverControl::NoConvergence &e)
        {
          std::ostringstream s;
          s << (use_gmres ? "GMRES" : "CG") << " did not converge at load step "
            << step << ", Newton iteration " << iteration << ": " << e.last_step
            << " iterations, residual " << e.last_residual << " N (tolerance "
            << parameters.linear_tolerance * norm << " N)";
          throw RunError(s.str());
        }
      return control.last_step();
    }



    template class TangentSolver<2>;
    template class TangentSolver<3>;
  } // namespace solver
} // namespace plyfrac
