#ifndef plyfrac_io_statistics_columns_h
#define plyfrac_io_statistics_columns_h

#include <plyfrac/solver/step_observer.h>

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

namespace plyfrac
{
  namespace io
  {
    /**
     * One field of a statistics.csv row: empty (the row's report does not
     * have it, e.g. the probes of a path-following increment), a real
     * number or a count.
     */
    using StatisticsValue = std::variant<std::monostate, double, std::uint64_t>;

    /// A column of statistics.csv.
    template <int dim>
    struct StatisticsColumn
    {
      /// The header's name (with the unit as suffix, e.g. time_s).
      std::string header;
      /// The unit, for documentation and help texts ("": a count).
      std::string                                                     unit;
      std::function<StatisticsValue(const solver::StepReport<dim> &)> get;
    };

    /**
     * The columns of statistics.csv of a run, from the table in
     * source/io/statistics_columns.cc. Columns that depend on the run
     * (reactions per boundary id, probes, cracked area per ply, the load
     * point, contact) are generated from @p first, the report that writes
     * the header (the run's first); every row has all of them, empty where
     * the row's report lacks the value. Adding a column is one entry of
     * that table.
     */
    template <int dim>
    std::vector<StatisticsColumn<dim>>
    statistics_columns(const solver::StepReport<dim> &first);

    /// The header line (names separated by commas, no newline).
    template <int dim>
    void
    write_statistics_header(std::ostream                             &out,
                            const std::vector<StatisticsColumn<dim>> &columns);

    /// The row of @p report (values separated by commas, no newline).
    template <int dim>
    void
    write_statistics_row(std::ostream                             &out,
                         const std::vector<StatisticsColumn<dim>> &columns,
                         const solver::StepReport<dim>            &report);
  } // namespace io
} // namespace plyfrac

#endif
