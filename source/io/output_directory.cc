#include <plyfrac/io/output_directory.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace plyfrac
{
  namespace io
  {
    namespace
    {
      bool
      starts_with(const std::string &s, const std::string &prefix)
      {
        return s.compare(0, prefix.size(), prefix) == 0;
      }

      bool
      ends_with(const std::string &s, const std::string &suffix)
      {
        return s.size() >= suffix.size() &&
               s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
      }

      /// Whether @p name is a file plyfrac writes for @p base_name.
      bool
      is_run_file(const std::string &name, const std::string &base_name)
      {
        for (const char *file : {"statistics.csv",
                                 "summary.json",
                                 "original.prm",
                                 "parameters.prm",
                                 "load_displacement.png",
                                 "energies.png",
                                 "areas.png",
                                 "cscan.png",
                                 "fracture_map.png"})
          if (name == file)
            return true;
        if (name == base_name + ".pvd")
          return true;
        if (!starts_with(name, base_name + "_"))
          return false;
        for (const char *suffix : {".vtu", ".pvtu", ".pvd", ".csv"})
          if (ends_with(name, suffix))
            return true;
        return false;
      }
    } // namespace



    OutputDirectory::~OutputDirectory()
    {
      if (lock_fd >= 0)
        close(lock_fd); // releases the flock
    }



    std::string
    OutputDirectory::acquire(const std::string &directory,
                             const std::string &base_name,
                             const bool         clear_earlier_run)
    {
      namespace fs = std::filesystem;
      std::error_code error;
      fs::create_directories(directory, error);
      if (error || !fs::is_directory(directory))
        return "cannot make the output directory '" + directory + "'" +
               (error ? ": " + error.message()
                      : ": a file of that name exists");

      const std::string lock_name = directory + "/.plyfrac.lock";
      lock_fd = open(lock_name.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (lock_fd < 0)
        return "cannot write the lock file '" + lock_name +
               "': " + std::strerror(errno);
      if (flock(lock_fd, LOCK_EX | LOCK_NB) != 0)
        {
          const int   why = errno;
          std::string holder;
          std::ifstream(lock_name) >> holder;
          close(lock_fd);
          lock_fd = -1;
          if (why == EWOULDBLOCK)
            return "the output directory '" + directory +
                   "' is in use by another plyfrac run (it holds " + lock_name +
                   (holder.empty() ? std::string()
                                   : ", taken by process " + holder) +
                   "): wait for it to end, or choose another Directory";
          return "cannot lock '" + lock_name + "': " + std::strerror(why);
        }
      // The holder's process id, for the message of a second run.
      const std::string pid = std::to_string(getpid()) + "\n";
      if (ftruncate(lock_fd, 0) != 0 ||
          write(lock_fd, pid.data(), pid.size()) !=
            static_cast<ssize_t>(pid.size()))
        {
          // The lock holds without the id.
        }

      removed = 0;
      if (!clear_earlier_run)
        return "";
      // An earlier run's checkpoints would resume that run.
      for (const char *folder :
           {"checkpoint", "checkpoint.new", "checkpoint.old"})
        if (fs::exists(directory + "/" + folder, error))
          {
            fs::remove_all(directory + "/" + folder, error);
            ++removed;
          }
      for (const auto &entry : fs::directory_iterator(directory, error))
        if (entry.is_regular_file(error) &&
            is_run_file(entry.path().filename().string(), base_name) &&
            fs::remove(entry.path(), error))
          ++removed;
      return "";
    }
  } // namespace io
} // namespace plyfrac
