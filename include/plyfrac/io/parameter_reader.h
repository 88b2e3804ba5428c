#ifndef plyfrac_io_parameter_reader_h
#define plyfrac_io_parameter_reader_h

#include <plyfrac/solver/model_parameters.h>

#include <stdexcept>
#include <string>

namespace plyfrac
{
  namespace io
  {
    /// Parameters of subsection "Output".
    struct OutputParameters
    {
      std::string directory = "output";
      std::string base_name = "solution";
      /// Write fields every this many steps (0: only first and last).
      unsigned int field_interval = 0;
      /// Append a statistics line every this many steps.
      unsigned int statistics_interval = 1;
      /// Seconds of wall time between progress lines (0: none).
      double progress_interval = 10.;
      /// Print wall times and throughput at the end.
      bool print_timing = true;
      /// Run plyfrac-plot on the output folder at the end.
      bool plots = false;
      /// Write VTU/PVD files at all.
      bool write_fields = true;
      /// The fields written at the probe points (Output/Probe fields).
      std::vector<std::string> probe_fields = {"displacement"};
      /// Stop after this many steps (load steps or time steps), with a full
      /// report there (0: no limit; the command line's --steps N).
      unsigned int step_limit = 0;

      /// Steps between checkpoints (0: none).
      unsigned int checkpoint_interval = 0;

      /// Wall-clock minutes between checkpoints (0: none).
      double checkpoint_minutes = 0.;

      /// Set by --resume: the run continues from the checkpoint in this
      /// folder (empty: a new run).
      std::string resume_from;
    };

    /// A complete run: dimension, model and output, as read from a file.
    struct RunParameters
    {
      unsigned int dimension = 2;
      std::string  input_file;
      std::string  input_text;
      /// The complete parameter set (every entry) in .prm format.
      std::string                full_parameters;
      OutputParameters           output;
      solver::ModelParameters<2> model_2d;
      solver::ModelParameters<3> model_3d;
    };

    /**
     * Bad input: the message names the file, the line (when known) and the
     * entry, e.g. "case.prm, line 12, entry Geometry/Laminate/Length: ...".
     */
    struct InputFileError : public std::runtime_error
    {
      using std::runtime_error::runtime_error;
    };

    /// Read and check a parameter file. Throws InputFileError.
    RunParameters
    read_parameters(const std::string &filename);

    /// Same, from text; @p name stands for the file name in messages.
    RunParameters
    read_parameters_from_text(const std::string &text,
                              const std::string &name,
                              const std::string &input_directory = ".");

    /// Every entry with its documentation and default, as a valid .prm.
    std::string
    default_parameters();
  } // namespace io
} // namespace plyfrac

#endif
