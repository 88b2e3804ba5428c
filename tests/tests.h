// Shared helpers of plyfrac's test programs (not part of the library).
#ifndef plyfrac_tests_h
#define plyfrac_tests_h

#include <plyfrac/io/parameter_reader.h>
#include <plyfrac/solver/explicit_solver.h>
#include <plyfrac/solver/static_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace plyfrac_tests
{
  using namespace plyfrac;

  /// Counts failed checks; main() returns it.
  inline int &
  failures()
  {
    static int n = 0;
    return n;
  }

  inline bool
  root()
  {
    return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  /// Print "name: value (reference r, tolerance) ok|FAILED" on rank 0.
  inline void
  check_relative(const std::string &name,
                 const double       value,
                 const double       reference,
                 const double       tolerance,
                 const int          digits = 5)
  {
    const double error = std::abs(value - reference) / std::abs(reference);
    const bool   ok    = error <= tolerance;
    if (!ok)
      ++failures();
    if (root())
      std::cout << name << ": " << std::setprecision(digits) << value
                << " (reference " << reference << ", relative tolerance "
                << tolerance << ") " << (ok ? "ok" : "FAILED") << std::endl;
  }

  /// Print "name: within [lo, hi] ok|FAILED".
  inline void
  check_range(const std::string &name,
              const double       value,
              const double       lo,
              const double       hi,
              const int          digits = 5)
  {
    const bool ok = value >= lo && value <= hi;
    if (!ok)
      ++failures();
    if (root())
      std::cout << name << ": " << std::setprecision(digits) << value
                << " (expected in [" << lo << ", " << hi << "]) "
                << (ok ? "ok" : "FAILED") << std::endl;
  }

  /// Print "name: ok|FAILED" for a condition (value not printed).
  inline void
  check(const std::string &name, const bool ok)
  {
    if (!ok)
      ++failures();
    if (root())
      std::cout << name << ": " << (ok ? "ok" : "FAILED") << std::endl;
  }

  /// An observer that records every step's report and writes nothing.
  template <int dim>
  class Recorder : public solver::StepObserver<dim>
  {
  public:
    explicit Recorder(const bool every_step = false)
        : every_step(every_step)
    {}
    bool
    wants_report(const unsigned int, const double, const bool last) override
    {
      return every_step || last;
    }
    void
    report(const solver::SolidModel<dim> &,
           const solver::StepReport<dim> &r,
           const solver::VectorType &,
           const solver::VectorType &) override
    {
      reports.push_back(r);
    }
    /// Increments of path following: recorded in order with the steps.
    void
    report_increment(const solver::SolidModel<dim> &,
                     const solver::StepReport<dim> &r) override
    {
      if (every_step)
        reports.push_back(r);
    }
    void
    message(const std::string &text) override
    {
      messages.push_back(text);
    }
    bool                                 every_step;
    std::vector<solver::StepReport<dim>> reports;
    std::vector<std::string>             messages;
  };

  /// Model parameters of dimension dim from a parameter file's text.
  template <int dim>
  solver::ModelParameters<dim>
  model_from_text(const std::string &text)
  {
    const io::RunParameters run =
      io::read_parameters_from_text(text, "test.prm");
    if constexpr (dim == 2)
      return run.model_2d;
    else
      return run.model_3d;
  }
} // namespace plyfrac_tests

#endif
