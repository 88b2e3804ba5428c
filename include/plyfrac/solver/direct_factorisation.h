#ifndef plyfrac_solver_direct_factorisation_h
#define plyfrac_solver_direct_factorisation_h

#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class Amesos_BaseSolver;
class Epetra_LinearProblem;

namespace plyfrac
{
  namespace solver
  {
    /**
     * A sparse direct factorisation of a Trilinos matrix by an Amesos
     * package ("Amesos_Klu" or "Amesos_Mumps") that keeps its symbolic
     * factorisation (ordering and elimination structure) while the
     * sparsity pattern stays the same: the tangents of successive Newton
     * iterations and load steps differ only in their values, so each
     * factorise() after the first redoes only the numeric factorisation.
     * The pattern is recognised by its size and a hash of every row's
     * column indices (a pass over the pattern, far cheaper than a
     * factorisation), not by the matrix object. A tangent whose values are
     * those of the last factorisation to the bit (an elastic model between
     * load steps) is not factorised again at all. Errors of Amesos are
     * returned as false (factorise) or thrown as std::runtime_error
     * (solve), naming the package and Amesos' code.
     */
    class DirectFactorisation
    {
    public:
      explicit DirectFactorisation(const std::string &package);
      ~DirectFactorisation();

      /// Factorise @p K (which must outlive the solves that follow):
      /// numeric only if the pattern is that of the last call. False if
      /// Amesos reports a failure (a singular or non-finite matrix).
      bool
      factorise(const dealii::TrilinosWrappers::SparseMatrix &K);

      /// x = K^-1 b with the last factorisation.
      void
      solve(dealii::LinearAlgebra::distributed::Vector<double>       &x,
            const dealii::LinearAlgebra::distributed::Vector<double> &b);

      /// Whether a factorisation exists whose sparsity pattern is that of
      /// @p K (a later tangent it can precondition).
      bool
      holds_pattern_of(const dealii::TrilinosWrappers::SparseMatrix &K) const;

      /**
       * Solve K x = b for a tangent @p K of the pattern of the last
       * factorisation but other values, by GMRES right-preconditioned
       * with that factorisation, from x = 0 to the residual |K x - b| <=
       * @p relative_tolerance |b|. Returns the iterations, or 0 if GMRES
       * did not get there within @p max_iterations (x is then undefined):
       * the tangent has moved too far from the factorisation.
       */
      unsigned int
      solve_preconditioned(
        const dealii::TrilinosWrappers::SparseMatrix             &K,
        dealii::LinearAlgebra::distributed::Vector<double>       &x,
        const dealii::LinearAlgebra::distributed::Vector<double> &b,
        const double       relative_tolerance,
        const unsigned int max_iterations);

      /// Solves by solve_preconditioned() that converged, and their GMRES
      /// iterations in all.
      unsigned int preconditioned_solves = 0, preconditioned_iterations = 0;

      /// Symbolic factorisations done so far (one per distinct pattern).
      unsigned int
      n_symbolic() const
      {
        return symbolic_count;
      }

      /// Numeric factorisations done so far.
      unsigned int
      n_numeric() const
      {
        return numeric_count;
      }

      /// Tangents that had the values of the last factorisation, which
      /// served them again.
      unsigned int
      n_reused() const
      {
        return reused_count;
      }

      /// Wall time (s) of the symbolic and numeric factorisations and of
      /// the solves so far.
      double symbolic_seconds = 0., numeric_seconds = 0., solve_seconds = 0.;

    private:
      /// Number of rows and nonzeros, and the hash of the column indices,
      /// over all ranks.
      struct Pattern
      {
        std::int64_t  rows = -1, nonzeros = -1;
        std::uint64_t hash = 0;
        bool
        operator==(const Pattern &other) const
        {
          return rows == other.rows && nonzeros == other.nonzeros &&
                 hash == other.hash;
        }
      };

      static Pattern
      pattern_of(const dealii::TrilinosWrappers::SparseMatrix &K);

      /// Whether @p K holds the values of the last numeric factorisation
      /// (all ranks); keeps its values for the next call.
      bool
      same_values(const dealii::TrilinosWrappers::SparseMatrix &K);

      std::string                                   package;
      std::unique_ptr<Epetra_LinearProblem>         problem;
      std::unique_ptr<Amesos_BaseSolver>            amesos;
      const dealii::TrilinosWrappers::SparseMatrix *matrix = nullptr;
      /// The Epetra matrix behind the last factorisation (a reinit of the
      /// deal.II matrix replaces it).
      const void *epetra_matrix = nullptr;
      Pattern     pattern;
      /// The locally owned values of the last factorised matrix.
      std::vector<double> factorised_values;
      unsigned int symbolic_count = 0, numeric_count = 0, reused_count = 0;
    };
  } // namespace solver
} // namespace plyfrac

#endif
