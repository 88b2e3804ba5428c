#include <plyfrac/solver/direct_factorisation.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_Map.h>
#include <Epetra_Vector.h>

#include <Teuchos_ParameterList.hpp>
#include <chrono>
#include <stdexcept>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      /// The factorisation of DirectFactorisation as a preconditioner.
      struct FactorisationPreconditioner
      {
        DirectFactorisation *factorisation;

        void
        vmult(LinearAlgebra::distributed::Vector<double>       &dst,
              const LinearAlgebra::distributed::Vector<double> &src) const
        {
          factorisation->solve(dst, src);
        }
      };

      /// Seconds since @p start.
      double
      seconds_since(const std::chrono::steady_clock::time_point start)
      {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                             start)
          .count();
      }
    } // namespace



    DirectFactorisation::DirectFactorisation(const std::string &package)
        : package(package)
        , problem(std::make_unique<Epetra_LinearProblem>())
    {}



    DirectFactorisation::~DirectFactorisation() = default;



    DirectFactorisation::Pattern
    DirectFactorisation::pattern_of(const TrilinosWrappers::SparseMatrix &K)
    {
      const Epetra_CrsMatrix &A = K.trilinos_matrix();
      // FNV-1a over (row, number of entries, global column indices).
      std::uint64_t hash = 1469598103934665603ull;
      const auto    mix  = [&hash](const std::uint64_t x) {
        hash = (hash ^ x) * 1099511628211ull;
      };
      // The global indices of the row and column maps, read once (a call
      // of GRID64()/GCID64() per entry cost more than the hash).
      std::vector<std::uint64_t> row_gids(A.NumMyRows()),
        column_gids(A.NumMyCols());
      for (int i = 0; i < A.NumMyRows(); ++i)
        row_gids[i] = static_cast<std::uint64_t>(A.RowMap().GID64(i));
      for (int i = 0; i < A.NumMyCols(); ++i)
        column_gids[i] = static_cast<std::uint64_t>(A.ColMap().GID64(i));
      for (int row = 0; row < A.NumMyRows(); ++row)
        {
          int  n       = 0;
          int *columns = nullptr;
          A.Graph().ExtractMyRowView(row, n, columns);
          mix(row_gids[row]);
          mix(static_cast<std::uint64_t>(n));
          for (int k = 0; k < n; ++k)
            mix(column_gids[columns[k]]);
        }
      const MPI_Comm comm = K.get_mpi_communicator();
      Pattern        p;
      p.rows     = A.NumGlobalRows64();
      p.nonzeros = A.NumGlobalNonzeros64();
      // The ranks' hashes combined in rank order.
      const auto hashes = Utilities::MPI::all_gather(comm, hash);
      p.hash            = 0;
      for (const std::uint64_t h : hashes)
        p.hash = (p.hash ^ h) * 1099511628211ull;
      return p;
    }



    bool
    DirectFactorisation::same_values(const TrilinosWrappers::SparseMatrix &K)
    {
      const Epetra_CrsMatrix &A     = K.trilinos_matrix();
      bool                    same  = true;
      std::size_t             index = 0;
      std::vector<double>     values;
      values.reserve(A.NumMyNonzeros());
      for (int row = 0; row < A.NumMyRows(); ++row)
        {
          int     n     = 0;
          double *entry = nullptr;
          A.ExtractMyRowView(row, n, entry);
          for (int k = 0; k < n; ++k, ++index)
            {
              same = same && index < factorised_values.size() &&
                     factorised_values[index] == entry[k];
              values.push_back(entry[k]);
            }
        }
      same = same && index == factorised_values.size();
      factorised_values.swap(values);
      return Utilities::MPI::min(same ? 1 : 0, K.get_mpi_communicator()) == 1;
    }



    bool
    DirectFactorisation::factorise(const TrilinosWrappers::SparseMatrix &K)
    {
      const Pattern now = pattern_of(K);
      matrix            = &K;
      bool fresh        = false;
      if (!amesos || !(now == pattern) ||
          epetra_matrix != static_cast<const void *>(&K.trilinos_matrix()))
        {
          const auto start = std::chrono::steady_clock::now();
          problem->SetOperator(
            const_cast<Epetra_CrsMatrix *>(&K.trilinos_matrix()));
          Amesos factory;
          amesos.reset(factory.Create(package.c_str(), *problem));
          if (!amesos)
            throw std::runtime_error("the Amesos package " + package +
                                     " is not available in this Trilinos");
          // MUMPS: the approximate minimum degree ordering (ICNTL(7) = 0).
          // On the DG tangents of the bend (2-D and 3-D) it factorised 1.5
          // and 5.8 times faster than with MUMPS' own choice (ICNTL(7) =
          // 7), measured by hand on 2026-12-25 (issue 20's note);
          // benchmarks/static_fede.sh times it against KLU.
          Teuchos::ParameterList parameters;
          if (package == "Amesos_Mumps")
            parameters.sublist("mumps").set("ICNTL(7)", 0);
          amesos->SetParameters(parameters);
          pattern       = Pattern();
          epetra_matrix = &K.trilinos_matrix();
          if (amesos->SymbolicFactorization() != 0)
            {
              amesos.reset();
              return false;
            }
          pattern = now;
          ++symbolic_count;
          symbolic_seconds += seconds_since(start);
          fresh = true;
        }
      // The values of the last factorisation: it serves again.
      if (same_values(K) && !fresh)
        {
          ++reused_count;
          return true;
        }
      const auto start = std::chrono::steady_clock::now();
      const int  error = amesos->NumericFactorization();
      numeric_seconds += seconds_since(start);
      ++numeric_count;
      if (error != 0)
        {
          // The next call starts afresh.
          amesos.reset();
          factorised_values.clear();
          return false;
        }
      return true;
    }



    void
    DirectFactorisation::solve(
      LinearAlgebra::distributed::Vector<double>       &x,
      const LinearAlgebra::distributed::Vector<double> &b)
    {
      if (!amesos)
        throw std::runtime_error("the direct solver (" + package +
                                 ") has no factorisation");
      const auto              start = std::chrono::steady_clock::now();
      const Epetra_CrsMatrix &A     = matrix->trilinos_matrix();
      Epetra_Vector           X(View, A.DomainMap(), x.begin());
      Epetra_Vector B(View, A.RangeMap(), const_cast<double *>(b.begin()));
      problem->SetLHS(&X);
      problem->SetRHS(&B);
      const int error = amesos->Solve();
      problem->SetLHS(nullptr);
      problem->SetRHS(nullptr);
      solve_seconds += seconds_since(start);
      if (error != 0)
        throw std::runtime_error("the direct solver (" + package +
                                 ") failed in its solve, Amesos error " +
                                 std::to_string(error));
    }



    bool
    DirectFactorisation::holds_pattern_of(
      const TrilinosWrappers::SparseMatrix &K) const
    {
      return amesos &&
             epetra_matrix == static_cast<const void *>(&K.trilinos_matrix()) &&
             pattern_of(K) == pattern;
    }



    unsigned int
    DirectFactorisation::solve_preconditioned(
      const TrilinosWrappers::SparseMatrix             &K,
      LinearAlgebra::distributed::Vector<double>       &x,
      const LinearAlgebra::distributed::Vector<double> &b,
      const double                                      relative_tolerance,
      const unsigned int                                max_iterations)
    {
      using Vector      = LinearAlgebra::distributed::Vector<double>;
      x                 = 0.;
      const double norm = b.l2_norm();
      if (norm == 0.)
        return 1;
      // Right preconditioning: GMRES measures the true residual.
      SolverControl control(max_iterations, relative_tolerance * norm);
      control.log_history(false);
      SolverGMRES<Vector> gmres(
        control,
        typename SolverGMRES<Vector>::AdditionalData(max_iterations + 2, true));
      try
        {
          gmres.solve(K, x, b, FactorisationPreconditioner{this});
        }
      catch (const SolverControl::NoConvergence &)
        {
          return 0;
        }
      ++preconditioned_solves;
      preconditioned_iterations += std::max(control.last_step(), 1u);
      return std::max(control.last_step(), 1u);
    }
  } // namespace solver
} // namespace plyfrac
