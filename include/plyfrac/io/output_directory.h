#ifndef plyfrac_io_output_directory_h
#define plyfrac_io_output_directory_h

#include <string>

namespace plyfrac
{
  namespace io
  {
    /**
     * A run's hold on its output directory (Output/Directory), taken by
     * rank 0 before anything is written there:
     * - the directory is made if it is missing;
     * - it is locked against a second run: an exclusive flock() on
     *   DIR/.plyfrac.lock, which the operating system releases when the
     *   process ends, however it ends (so a killed run leaves no stale
     *   lock), and which holds between processes and between two runs of
     *   one process;
     * - the files an earlier run of the same Base name wrote there are
     *   removed (BASE.pvd, BASE_*.vtu, BASE_*.pvtu, BASE_*.pvd, BASE_*.csv,
     *   statistics.csv, summary.json, original.prm, parameters.prm and the
     *   PNGs of plyfrac-plot); nothing else is touched, and sub-directories
     *   are left alone.
     * The lock lasts as long as the object.
     */
    class OutputDirectory
    {
    public:
      OutputDirectory()                        = default;
      OutputDirectory(const OutputDirectory &) = delete;
      OutputDirectory &
      operator=(const OutputDirectory &) = delete;
      ~OutputDirectory();

      /**
       * Make, lock and clear @p directory for the files of @p base_name.
       * Returns an empty string on success, else why not (for an
       * InputError of Output/Directory); on failure nothing was removed.
       */
      std::string
      acquire(const std::string &directory,
              const std::string &base_name,
              const bool         clear_earlier_run = true);

      /// Files of an earlier run that acquire() removed.
      unsigned int
      n_removed() const
      {
        return removed;
      }

    private:
      int          lock_fd = -1;
      unsigned int removed = 0;
    };
  } // namespace io
} // namespace plyfrac

#endif
