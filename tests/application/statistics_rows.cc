// statistics.csv has one table of columns (source/io/statistics_columns.cc;
// issue 24, item 2): header and rows come from the same entries, so every
// row has every column. The rows of path-following increments (between two
// full reports) used to lack the probe columns; now they have them, with
// their values, and the column `increment` marks them (0 in the report of
// a load step, k in its k-th increment before it).
//
// The snap-back of application/path_following (two 2 mm plies, 1 x 1 mm,
// the extrinsic bilinear interlaminar law, the top pulled through the
// thickness, crack-opening path following in 100 load steps) with a probe
// at the top, written through io::OutputWriter (statistics only) and read
// back. Checks: every row has as many fields as the header; there are
// increment rows (a step number repeated, increment > 0); the last row of
// each step is its report (increment 0), 101 of them (steps 0 to 100);
// every row has its probe fields; and (issue 22) the static run prints a
// progress line with the step's Newton iterations and the time left at
// every step after the first (Progress interval 1e-12 s).
#include <plyfrac/io/output_writer.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../pulled_plies.h"
#include "../statistics_file.h"

using namespace plyfrac_tests;


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::filesystem::path              folder =
    std::filesystem::temp_directory_path() /
    ("plyfrac_statistics_rows_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);

  const std::string text =
    pulled_plies_text("0/0", "  set Region = all\n", "crack opening") +
    "subsection Output\n  set Probe points = 0.5, 4\nend\n";
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();

  io::OutputParameters output = statistics_only_output(folder);
  // Progress lines at every step (issue 22: static runs print them too).
  output.progress_interval = 1e-12;
  std::ostringstream terminal;
  {
    io::OutputWriter<2> writer(output, MPI_COMM_WORLD, terminal);
    solver::run_static(model, writer);
  }

  std::ifstream            csv((folder / "statistics.csv").string());
  std::string              line;
  std::vector<std::string> header;
  if (std::getline(csv, line))
    header = csv_fields(line);
  const auto column = [&](const std::string &name) {
    unsigned int c = 0;
    while (c < header.size() && header[c] != name)
      ++c;
    return c;
  };
  const unsigned int probe = column("probe0_ux_mm");
  const unsigned int mark  = column("increment");
  // (step, increment, whether the probe fields are set) of the rows of
  // full width.
  struct Row
  {
    std::string step, increment;
    bool        probed;
  };
  unsigned int     rows = 0, other_width = 0;
  std::vector<Row> steps;
  while (std::getline(csv, line))
    {
      const auto fields = csv_fields(line);
      ++rows;
      if (fields.size() != header.size())
        ++other_width;
      else if (probe < header.size() && mark < header.size())
        steps.push_back({fields[0], fields[mark], !fields[probe].empty()});
    }
  // The last row of a step is its full report; the rows before it with the
  // same step number are increments.
  unsigned int increments = 0, full = 0, misplaced = 0, unprobed = 0;
  for (unsigned int k = 0; k < steps.size(); ++k)
    {
      const bool last_of_step =
        k + 1 == steps.size() || steps[k + 1].step != steps[k].step;
      if (last_of_step)
        ++full;
      else
        ++increments;
      if ((steps[k].increment == "0") != last_of_step)
        ++misplaced;
      if (!steps[k].probed)
        ++unprobed;
    }

  std::cout << "# statistics.csv of a snap-back traced by path following"
            << std::endl;
  std::cout << "header: " << header.size() << " fields" << std::endl;
  check("the header has the probe and increment columns",
        probe + 1 < header.size() && mark < header.size());
  std::cout << "rows with a different number of fields: " << other_width
            << std::endl;
  check("every row has as many fields as the header",
        rows > 0 && other_width == 0);
  std::cout << "full-report rows: " << full << std::endl;
  check("increment rows inside the load steps", increments > 0);
  check("increment 0 in the last row of each step (its report), > 0 in "
        "the rows before it",
        misplaced == 0);
  check("probe fields set in every row", unprobed == 0);
  check("101 full reports (steps 0 to 100)", full == 101);

  // Every step after the first prints one line with its Newton iterations
  // and the time left.
  unsigned int       progress_lines = 0;
  std::istringstream printed(terminal.str());
  for (std::string text; std::getline(printed, text);)
    if (text.find("  step ") == 0 &&
        text.find("Newton iterations") != std::string::npos &&
        text.find("s left") != std::string::npos)
      ++progress_lines;
  std::cout << "progress lines: " << progress_lines << std::endl;
  check("a progress line with the Newton iterations for each of steps 2 to "
        "100",
        progress_lines == 99);
  std::filesystem::remove_all(folder);
  return failures();
}
