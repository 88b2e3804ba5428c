#ifndef plyfrac_io_output_writer_h
#define plyfrac_io_output_writer_h

#include <plyfrac/io/interface_output.h>
#include <plyfrac/io/parameter_reader.h>
#include <plyfrac/io/probe_fields.h>
#include <plyfrac/io/statistics_columns.h>
#include <plyfrac/solver/step_observer.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <exception>
#include <fstream>
#include <memory>
#include <utility>
#include <vector>

namespace plyfrac
{
  namespace io
  {
    /// Thrown by OutputWriter::report() after the report of the step limit
    /// (OutputParameters::step_limit): the run ends there, on purpose.
    struct StepLimitReached : std::exception
    {
      const char *
      what() const noexcept override
      {
        return "the step limit was reached";
      }
    };

    /**
     * Writes what a driver reports: .vtu/.pvtu/.pvd fields for ParaView
     * (the tables of output_fields.h: displacement, velocity, global and
     * ply-frame stress, fibre direction, ply, MPI rank, material history),
     * statistics.csv (the table of statistics_columns.h: time, energies,
     * loads, reactions per boundary id, probe displacements, iterations;
     * one row per full report and per path-following increment, every row
     * with every column) and a progress line on the terminal. On the field
     * steps at which the model has interface points (on some rank), the
     * interface faces are written too (InterfaceOutput: `<base
     * name>_interfaces.pvd`), with the same step number as the field files.
     */
    template <int dim>
    class OutputWriter : public solver::StepObserver<dim>
    {
    public:
      OutputWriter(const OutputParameters &parameters,
                   MPI_Comm                comm,
                   std::ostream           &terminal);

      bool
      wants_report(const unsigned int step,
                   const double       t,
                   const bool         last) override;

      /// Fields are wanted on the steps that write VTU files.
      bool
      wants_fields() const override
      {
        return fields_due;
      }

      void
      report(const solver::SolidModel<dim> &model,
             const solver::StepReport<dim> &report,
             const solver::VectorType      &displacement,
             const solver::VectorType      &velocity) override;

      void
      after_step(const solver::StepReport<dim> &report) override;

      /// A statistics line for the increment (path following).
      void
      report_increment(const solver::SolidModel<dim> &model,
                       const solver::StepReport<dim> &report) override;

      void
      message(const std::string &text) override;

      /// Output/Checkpoint interval, Checkpoint minutes, or a stop signal
      /// (collective).
      bool
      checkpoint_due(const unsigned int step, const double t) override;

      /// Directory/checkpoint.new/model, the folder made empty.
      std::string
      begin_checkpoint() override;

      /// state.txt with the solver's and the writer's state and the input
      /// into checkpoint.new, which then replaces Directory/checkpoint.
      bool
      finish_checkpoint(StateRecord &state) override;

      /// What a checkpoint holds of the input: its file name and text.
      void
      set_input(const std::string &file, const std::string &text)
      {
        input_file = file;
        input_text = text;
      }

      /// A resumed run: the series, the peak, the report count, and
      /// statistics.csv cut to the checkpoint's rows, to be continued.
      void
      resume(const StateRecord &state);

      /// The fields of the probes (select_probe_fields(); default: the
      /// displacement only).
      void
      set_probe_fields(const ProbeFields<dim> &selection)
      {
        probe_fields = selection;
      }

      /// The last report (of a load step or of an increment inside one),
      /// for the run's summary.
      const solver::StepReport<dim> &
      last_report() const
      {
        return last;
      }

      /// True once a step has been reported (a run that fails in its
      /// first step has none).
      bool
      has_report() const
      {
        return n_reports > 0;
      }

      /// The largest load over the reports: the magnitude (N) of the
      /// applied load or of a reaction, which it was, and the report.
      struct Peak
      {
        double       load = 0.;
        std::string  what;
        double       time = 0.;
        unsigned int step = 0, increment = 0;
        bool         has_load_point          = false;
        double       load_point_displacement = 0.;
      };

      const Peak &
      peak() const
      {
        return largest;
      }

    private:
      /// Keep @p r in peak() if its load is the largest so far.
      void
      track_peak(const solver::StepReport<dim> &r);

      Peak largest;

      void
      write_fields(const solver::SolidModel<dim> &model,
                   const solver::StepReport<dim> &report,
                   const solver::VectorType      &displacement,
                   const solver::VectorType      &velocity);
      void
      write_statistics(const solver::StepReport<dim> &report);


      /**
       * <base>_fracture_<counter>.csv (rank 0, all ranks' points): one line
       * per softening ply point with its location (mm), ply, failure mode,
       * fracture indicator, whether it cracked and its crack area (mm^2);
       * written with the fields once some point softens, for maps of the
       * fracture pattern (doc/cases/fracture_map.gp).
       */
      void
      write_fracture_points(const solver::SolidModel<dim> &model,
                            const unsigned int             counter) const;

      /// `<base>_delamination_NNNN.csv`: location, damage, status and area
      /// of every interlaminar point past its onset (the C-scan view: plot
      /// x, y coloured by damage).
      void
      write_delamination_map(const solver::SolidModel<dim> &model,
                             const unsigned int             counter) const;

      OutputParameters                            parameters;
      MPI_Comm                                    comm;
      dealii::ConditionalOStream                  out;
      bool                                        fields_due     = false;
      bool                                        statistics_due = false;
      bool                                        limit_due      = false;
      std::vector<std::pair<double, std::string>> pvd_records;
      InterfaceOutput<dim>                        interface_output;
      std::unique_ptr<std::ofstream>              statistics;
      /// The columns of statistics.csv, from the run's first report.
      std::vector<StatisticsColumn<dim>> statistics_table;
      dealii::Timer                      wall;
      double                             last_progress = 0.;
      /// Wall time (s) and progress at the first step: the time left is
      /// estimated from the steps' own pace, not the setup's.
      double                  first_step_wall = -1., first_step_progress = 0.;
      solver::StepReport<dim> last;
      unsigned int            n_reports    = 0;
      ProbeFields<dim>        probe_fields = {true, false, {}};

      std::string input_file, input_text;
      /// Wall time (s) of the last checkpoint; a stop signal was received.
      double last_checkpoint_wall = 0.;
      bool   stop_requested       = false;
      /// A resumed run appends to statistics.csv without a header.
      bool resumed_statistics = false;
    };
  } // namespace io
} // namespace plyfrac

#endif
