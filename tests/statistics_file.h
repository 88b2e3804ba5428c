// A model run through io::OutputWriter (statistics.csv only, no fields),
// and the file read back as a table: for the tests that check what a user
// plots from statistics.csv.
#ifndef plyfrac_tests_statistics_file_h
#define plyfrac_tests_statistics_file_h

#include <plyfrac/io/output_writer.h>
#include <plyfrac/solver/run.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests.h"

namespace plyfrac_tests
{
  /// The fields of one CSV line (empty ones included).
  inline std::vector<std::string>
  csv_fields(const std::string &line)
  {
    std::vector<std::string> fields;
    std::istringstream       in(line);
    std::string              field;
    while (std::getline(in, field, ','))
      fields.push_back(field);
    if (!line.empty() && line.back() == ',')
      fields.emplace_back();
    return fields;
  }

  /// statistics.csv as read back: the header, the rows, and how many rows
  /// have another number of fields than the header.
  struct StatisticsTable
  {
    std::vector<std::string>              header;
    std::vector<std::vector<std::string>> rows;
    unsigned int                          other_width = 0;

    /// Column @p name of every row of full width, as numbers (empty
    /// fields as NaN); throws if there is no such column.
    std::vector<double>
    column(const std::string &name) const
    {
      unsigned int c = 0;
      while (c < header.size() && header[c] != name)
        ++c;
      if (c == header.size())
        throw std::runtime_error("statistics.csv has no column " + name);
      std::vector<double> values;
      for (const auto &row : rows)
        if (row.size() == header.size())
          values.push_back(row[c].empty() ? std::nan("") : std::stod(row[c]));
      return values;
    }
  };

  inline StatisticsTable
  read_statistics(const std::string &file)
  {
    StatisticsTable table;
    std::ifstream   csv(file);
    std::string     line;
    if (std::getline(csv, line))
      table.header = csv_fields(line);
    while (std::getline(csv, line))
      {
        table.rows.push_back(csv_fields(line));
        if (table.rows.back().size() != table.header.size())
          ++table.other_width;
      }
    return table;
  }

  /// Output settings that write statistics.csv only, into @p folder (made
  /// here), and print nothing.
  inline io::OutputParameters
  statistics_only_output(const std::filesystem::path &folder)
  {
    std::filesystem::create_directories(folder);
    io::OutputParameters output;
    output.directory         = folder.string();
    output.write_fields      = false;
    output.progress_interval = 0.;
    output.print_timing      = false;
    return output;
  }

  /// Runs @p model (set up) with statistics.csv written by io::OutputWriter
  /// into a temporary folder, returns the file's table and removes the
  /// folder.
  template <int dim>
  StatisticsTable
  run_with_statistics(solver::SolidModel<dim> &model)
  {
    const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("plyfrac_statistics_" + std::to_string(getpid()) + "_" +
       std::to_string(
         dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD)));
    const io::OutputParameters output = statistics_only_output(folder);
    std::ostringstream         terminal;
    {
      io::OutputWriter<dim> writer(output, MPI_COMM_WORLD, terminal);
      solver::run(model, writer);
    }
    StatisticsTable table;
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      table = read_statistics((folder / "statistics.csv").string());
    std::filesystem::remove_all(folder);
    return table;
  }

  /// The check every test of statistics.csv makes: rows, each with as many
  /// fields as the header.
  inline void
  check_statistics_rows(const StatisticsTable &table)
  {
    if (!root())
      return;
    std::cout << "  statistics.csv: " << table.rows.size() << " rows, "
              << table.other_width << " with another number of fields than "
              << "the header's " << table.header.size() << std::endl;
    check("  every row of statistics.csv has the header's number of fields",
          !table.rows.empty() && table.other_width == 0);
  }
} // namespace plyfrac_tests

#endif
