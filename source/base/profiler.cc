#include <plyfrac/base/profiler.h>

namespace plyfrac
{
  namespace
  {
    constexpr unsigned int n_phases =
      static_cast<unsigned int>(Profiler::Phase::output) + 1;
  }



  Profiler::Profiler()
      : timer(std::make_unique<dealii::TimerOutput>(
          sink,
          dealii::TimerOutput::never,
          dealii::TimerOutput::wall_times))
  {
    // Every phase exists on every rank (print() reduces them over ranks).
    for (unsigned int p = 0; p < n_phases; ++p)
      {
        timer->enter_subsection(name(static_cast<Phase>(p)));
        timer->leave_subsection(name(static_cast<Phase>(p)));
      }
  }



  const char *
  Profiler::name(const Phase phase)
  {
    static const char *const names[n_phases] = {"bulk plies",
                                                "DE faces",
                                                "tied surfaces",
                                                "contact search",
                                                "contact forces",
                                                "commit",
                                                "crack insertion",
                                                "assembly",
                                                "linear solve",
                                                "stable time step",
                                                "refinement",
                                                "output"};
    return names[static_cast<unsigned int>(phase)];
  }



  dealii::TimerOutput::Scope
  Profiler::scope(const Phase phase)
  {
    return dealii::TimerOutput::Scope(*timer, name(phase));
  }



  void
  Profiler::start(const Phase phase)
  {
    const unsigned int bit = 1u << static_cast<unsigned int>(phase);
    if ((running & bit) == 0)
      timer->enter_subsection(name(phase));
    running |= bit;
  }



  void
  Profiler::stop(const Phase phase)
  {
    const unsigned int bit = 1u << static_cast<unsigned int>(phase);
    if ((running & bit) != 0)
      timer->leave_subsection(name(phase));
    running &= ~bit;
  }



  std::vector<std::pair<std::string, double>>
  Profiler::max_wall_times(const MPI_Comm comm) const
  {
    const auto times =
      timer->get_summary_data(dealii::TimerOutput::total_wall_time);
    std::vector<std::pair<std::string, double>> result;
    for (unsigned int p = 0; p <= static_cast<unsigned int>(Phase::output); ++p)
      {
        const std::string section = name(static_cast<Phase>(p));
        const auto        found   = times.find(section);
        result.emplace_back(section,
                            dealii::Utilities::MPI::max(
                              found == times.end() ? 0. : found->second, comm));
      }
    return result;
  }



  void
  Profiler::print(const MPI_Comm comm, std::ostream &out) const
  {
    sink.str("");
    timer->print_wall_time_statistics(comm);
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      out << "Wall time per phase (s):" << sink.str();
  }
} // namespace plyfrac
