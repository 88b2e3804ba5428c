#ifndef plyfrac_solver_step_observer_h
#define plyfrac_solver_step_observer_h

#include <plyfrac/base/state_record.h>
#include <plyfrac/solver/solid_model.h>

#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /// What a driver knows after a step (energies in mJ = N mm, forces N).
    template <int dim>
    struct StepReport
    {
      unsigned int step = 0;
      /// 0: the report of load step (or time step) `step`; k > 0: the k-th
      /// path-following increment inside that load step, before its
      /// report (static).
      unsigned int increment      = 0;
      double       time           = 0.;
      double       time_step      = 0.;
      double       kinetic_energy = 0.;
      /// Work of the internal forces (mJ): stored elastic energy plus the
      /// ply material's dissipation.
      double                 internal_energy = 0.;
      double                 external_work   = 0.;
      double                 damping_work    = 0.;
      dealii::Tensor<1, dim> applied_load;
      std::map<dealii::types::boundary_id, dealii::Tensor<1, dim>> reactions;
      /// Reaction (N) at each pinned point (SolidModel::pinned_points()).
      std::vector<dealii::Tensor<1, dim>> pinned_reactions;
      std::vector<dealii::Tensor<1, dim>> probes;
      /// Further probe fields (Output/Probe fields), filled by the io
      /// layer's observer: (statistics.csv header, value) per component and
      /// probe.
      std::vector<std::pair<std::string, double>> probe_fields;
      /// Energy dissipated by the ply material (mJ), part of the internal
      /// work internal_energy.
      double dissipated_energy = 0.;
      /// Delaminated: area of failed interlaminar faces, contact and
      /// friction only (mm^2; x width in 2-D).
      double delaminated_area = 0.;
      /// Damaged: area of interlaminar faces past onset that still soften
      /// (the process zone; mm^2; x width in 2-D).
      double damaged_area = 0.;
      /// Area of the crack faces opened inside plies (mm^2; x width in
      /// 2-D; Discrete elements/Open faces of cracked cells).
      double opened_crack_area = 0.;
      /**
       * Explicit runs with Inverted cells = erode: cells eroded so far and
       * the elastic energy they held at erosion (mJ), part of
       * internal_energy.
       */
      unsigned int eroded_cells  = 0;
      double       eroded_energy = 0.;
      /// Cracked area of each ply (mm^2): the crack areas of its ply
      /// points past the crack limit; empty without a softening material.
      std::vector<double> cracked_area;
      /// Static runs with Path following = load point: the load point's
      /// displacement along the load (mm); else not set.
      bool   has_load_point          = false;
      double load_point_displacement = 0.;
      /// Material points on the plastic or softening branch in the step.
      unsigned int plastic_points    = 0;
      unsigned int newton_iterations = 0;
      unsigned int linear_iterations = 0;
      /// Static: norm of the free residual (N) before each Newton iteration.
      std::vector<double> newton_residuals;
      /// Cell-averaged fields, when the observer asked for them
      /// (wants_fields()) or at the last step; else null.
      std::shared_ptr<const CellFields> fields;
      /// Fraction of the run done (0..1), for progress reports.
      double progress = 0.;
      bool   last     = false;

      /// Contact (Contact subsection, explicit): energy taken by the
      /// contact forces, i.e. stored penalty energy plus friction
      /// dissipation (mJ), and the kinetic energy at t = 0 (initial
      /// velocity, impactor; mJ); the impactor's kinetic energy is part of
      /// kinetic_energy.
      double contact_energy = 0.;
      double initial_energy = 0.;
      /// Contact figures (full reports of runs with contact).
      bool   has_contact          = false;
      double friction_dissipation = 0.;
      std::map<dealii::types::boundary_id, dealii::Tensor<1, dim>>
                             contact_forces;
      dealii::Tensor<1, dim> impactor_force;
      dealii::Point<dim>     impactor_center;
      unsigned int           contact_searches   = 0;
      std::uint64_t          contact_pairs      = 0;
      std::uint64_t          late_contact_pairs = 0;
      std::uint64_t          contact_points     = 0;
      std::uint64_t          slipping_points    = 0;
      std::uint64_t          tied_points        = 0;

      /// |E_kin + E_int + W_damp + E_contact - W_ext - E_0| (mJ).
      double
      energy_error() const
      {
        return std::abs(kinetic_energy + internal_energy + damping_work +
                        contact_energy - external_work - initial_energy);
      }
    };

    /**
     * Receives the steps of a driver (the io layer writes files from it).
     */
    /// Thrown by a solver after the checkpoint that a stop signal asked
    /// for: the run ends cleanly, to be resumed.
    struct RunStopped : std::exception
    {
      const char *
      what() const noexcept override
      {
        return "stopped by a signal after a checkpoint";
      }
    };

    /**
     * What a solver resumes from (issue 22): the scalar state of the
     * solver and of the observer, and the solver's vectors, read by the
     * model from the checkpoint (SolidModel::setup_from_checkpoint()).
     */
    struct RestartData
    {
      StateRecord             state;
      std::vector<VectorType> vectors;
    };

    template <int dim>
    class StepObserver
    {
    public:
      virtual ~StepObserver() = default;

      /// Whether step @p step at time @p t wants a full report.
      virtual bool
      wants_report(const unsigned int step,
                   const double       t,
                   const bool         last) = 0;

      /**
       * Called after wants_report() returned true: whether that report
       * should carry the cell fields (stresses, rotations), which cost one
       * pass over the cells.
       */
      virtual bool
      wants_fields() const
      {
        return false;
      }

      /// A full report, with the displacement and velocity (ghosted).
      virtual void
      report(const SolidModel<dim> &model,
             const StepReport<dim> &report,
             const VectorType      &displacement,
             const VectorType      &velocity) = 0;

      /**
       * A converged increment inside a load step of the static solver's
       * path following (between two reports; no fields, no probes).
       */
      virtual void
      report_increment(const SolidModel<dim> &model,
                       const StepReport<dim> &report)
      {
        (void)model;
        (void)report;
      }

      /// Called after every step (cheap; e.g. a progress line).
      virtual void
      after_step(const StepReport<dim> &report)
      {
        (void)report;
      }

      /// A warning or information line.
      virtual void
      message(const std::string &text) = 0;

      /**
       * Checkpoints (issue 22): true if the state at the end of @p step
       * (time @p t, s) is to be saved, the same answer on every rank
       * (Output/Checkpoint interval, Checkpoint minutes, a stop signal).
       * Collective.
       */
      virtual bool
      checkpoint_due(const unsigned int step, const double t)
      {
        (void)step;
        (void)t;
        return false;
      }

      /// The file name (no suffix) for SolidModel::save_checkpoint(), in an
      /// empty folder of its own. Collective.
      virtual std::string
      begin_checkpoint()
      {
        return "";
      }

      /**
       * Complete the checkpoint begun by begin_checkpoint(): the observer
       * adds its own state to the solver's @p state, writes it and puts
       * the checkpoint in place of the previous one (atomically). Returns
       * true if the run is to stop now (a signal asked for it).
       * Collective.
       */
      virtual bool
      finish_checkpoint(StateRecord &state)
      {
        (void)state;
        return false;
      }
    };
  } // namespace solver
} // namespace plyfrac

#endif
