#ifndef plyfrac_io_application_h
#define plyfrac_io_application_h

#include <mpi.h>

#include <iosfwd>
#include <string>

namespace plyfrac
{
  namespace io
  {
    /**
     * The plyfrac command line: `plyfrac case.prm`, `plyfrac --help`,
     * `plyfrac --print-parameters`. MPI must be initialised. Returns the
     * process exit code: 0 success, 1 bad input, 2 failed run, 3 internal
     * error.
     */
    int
    run_application(int argc, char **argv, MPI_Comm comm);

    /// Run the case described by a parameter file's text (used by tests).
    int
    run_case_text(const std::string &text,
                  const std::string &name,
                  MPI_Comm           comm,
                  std::ostream      &out,
                  std::ostream      &err);
  } // namespace io
} // namespace plyfrac

#endif
