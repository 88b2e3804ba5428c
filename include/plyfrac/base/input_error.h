#ifndef plyfrac_base_input_error_h
#define plyfrac_base_input_error_h

#include <stdexcept>
#include <string>

namespace plyfrac
{
  /**
   * A user input error: which entry of the parameter file is wrong and why.
   * The io layer adds the file name and line of the entry before reporting.
   */
  struct InputError : public std::runtime_error
  {
    /**
     * @param subsection Path of the subsection, e.g. "Geometry/Laminate"
     *   (empty for the top level).
     * @param entry Entry name as written in the file, e.g. "Length".
     * @param message What is wrong, in plain words.
     */
    InputError(const std::string &subsection,
               const std::string &entry,
               const std::string &message)
        : std::runtime_error(message)
        , subsection(subsection)
        , entry(entry)
    {}

    /// The entry's path, "Subsection/Subsubsection/Entry".
    std::string
    path() const
    {
      return subsection.empty() ? entry : subsection + "/" + entry;
    }

    std::string subsection;
    std::string entry;
  };

  /**
   * A failure during a run (solver divergence, non-converged return map,
   * unstable time step). The run stops with this message and a non-zero exit.
   */
  struct RunError : public std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };
} // namespace plyfrac

#endif
