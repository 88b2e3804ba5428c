// Profiling built in (Output/Print timing): the wall time of each phase of a
// run (base/profiler.h), checked where users meet it:
//  - a Profiler times a 50 ms sleep in one phase: its wall time lies in
//    [0.05, 1] s (the sleep's length; the upper bound leaves room for a
//    loaded machine), the other phases stay near zero (< 0.05 s);
//  - a static run of a small cantilever through the application prints the
//    table of every phase at its end, with the bulk plies, the assembly and
//    the linear solve timed more than once (their pre-created section plus
//    the run's calls); with Print timing = false it prints none.
#include <plyfrac/base/profiler.h>
#include <plyfrac/io/application.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// The line of the wall-time table that names @p phase ("" if none).
  std::string
  table_line(const std::string &table, const std::string &phase)
  {
    std::istringstream in(table);
    std::string        line;
    while (std::getline(in, line))
      if (line.find("| " + phase + " ") != std::string::npos)
        return line;
    return "";
  }

  /// The numbers of a table line, in order.
  std::vector<double>
  numbers(const std::string &line)
  {
    std::vector<double> values;
    std::string         cleaned;
    for (const char c : line)
      cleaned +=
        (std::isdigit(c) || c == '.' || c == 'e' || c == '-' || c == '+') ? c
                                                                          : ' ';
    std::istringstream in(cleaned);
    std::string        token;
    while (in >> token)
      try
        {
          values.push_back(std::stod(token));
        }
      catch (...)
        {}
    return values;
  }

  const char *const case_text = R"(
set Dimension = 2
subsection Geometry
  set Stacking sequence = 0/90/0
  set Ply thicknesses   = 1
  set Cells per ply     = 1
  set Width             = 10
  subsection Laminate
    set Length             = 20
    set Cells along length = 10
  end
end
subsection Boundary conditions
  set Clamped = 0
end
subsection Loads
  subsection Patch load
    set Boundary id = 1
    set Total force = 0, -10
  end
end
subsection Solver
  subsection Static
    set Load steps = 2
  end
end
subsection Output
  set Directory    = profiler_output
  set Write fields = false
  set Print timing = TIMING
end
)";

  std::string
  with_timing(const bool timing)
  {
    std::string text = case_text;
    text.replace(text.find("TIMING"), 6, timing ? "true" : "false");
    return text;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  {
    plyfrac::Profiler profiler;
    {
      const auto timing = profiler.scope(plyfrac::Profiler::Phase::bulk);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::ostringstream out;
    profiler.print(MPI_COMM_WORLD, out);
    const std::vector<double> bulk =
      numbers(table_line(out.str(), "bulk plies"));
    const std::vector<double> faces =
      numbers(table_line(out.str(), "DE faces"));
    // Columns: calls, then min, average, max times (and ranks).
    check("a 50 ms sleep in 'bulk plies': 0.05 s <= its wall time <= 1 s",
          bulk.size() >= 2 && bulk[1] >= 0.05 && bulk[1] <= 1.);
    check("'DE faces' stays below 0.05 s",
          faces.size() >= 2 && faces[1] < 0.05);
  }

  for (const bool timing : {true, false})
    {
      std::filesystem::remove_all("profiler_output");
      std::ostringstream out, err;
      const int          code = plyfrac::io::run_case_text(
        with_timing(timing), "case.prm", MPI_COMM_WORLD, out, err);
      check(std::string("Print timing = ") + (timing ? "true" : "false") +
              ": the run succeeds",
            code == 0);
      const std::string text = out.str();
      if (!timing)
        {
          check("Print timing = false: no wall-time table",
                text.find("Wall time per phase") == std::string::npos);
          continue;
        }
      bool all = text.find("Wall time per phase") != std::string::npos;
      for (unsigned int p = 0;
           p <= static_cast<unsigned int>(plyfrac::Profiler::Phase::output);
           ++p)
        all = all && !table_line(text,
                                 plyfrac::Profiler::name(
                                   static_cast<plyfrac::Profiler::Phase>(p)))
                        .empty();
      check("Print timing = true: the table lists every phase", all);
      for (const std::string phase : {"bulk plies", "assembly", "linear solve"})
        {
          const std::vector<double> values = numbers(table_line(text, phase));
          check("'" + phase + "' timed in the run",
                !values.empty() && values[0] >= 2.);
        }
    }
  std::filesystem::remove_all("profiler_output");
  return failures();
}
