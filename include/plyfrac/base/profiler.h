#ifndef plyfrac_base_profiler_h
#define plyfrac_base_profiler_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace plyfrac
{
  /**
   * Wall time of each phase of a run (deal.II TimerOutput sections), for the
   * summary at the end of every run (Output/Timing summary) and for the
   * benchmarks. The phases are fixed and exist on every rank from the start,
   * so that print() can reduce them over the ranks (min, mean, max). Sections
   * do not nest: a phase is timed where nothing else is.
   */
  class Profiler
  {
  public:
    /// The timed phases of a step.
    enum class Phase : unsigned int
    {
      /// Stresses, return maps and forces of the ply points.
      bulk,
      /// DE faces: interior penalty, interlaminar laws, transition faces.
      faces,
      /// Tied surfaces.
      ties,
      /// Global contact search (R-tree, rank boxes).
      contact_search,
      /// Contact and friction forces.
      contact_forces,
      /// Accepting a converged step (material and face states).
      commit,
      /// Crack tracking and opening of DE faces.
      crack_insertion,
      /// Tangent stiffness assembly (static).
      assembly,
      /// Linear solves (static).
      linear_solve,
      /// Stable time step (power iteration; explicit).
      stable_time_step,
      /// Refinement ahead of cracks and transfer of the state.
      refinement,
      /// Writing fields and statistics.
      output
    };

    Profiler();

    /// The name of @p phase in the summary.
    static const char *
    name(const Phase phase);

    /// Times @p phase until the returned object goes out of scope.
    dealii::TimerOutput::Scope
    scope(const Phase phase);

    /// Start timing @p phase (if it is not running).
    void
    start(const Phase phase);

    /// Stop timing @p phase (if it is running).
    void
    stop(const Phase phase);

    /**
     * Print the wall time of every phase (min, mean and max over the ranks
     * of @p comm; s) on @p out of rank 0. Collective.
     */
    void
    print(const MPI_Comm comm, std::ostream &out) const;

    /// The wall time (s) of every phase, the largest over the ranks of
    /// @p comm, in the order of Phase. Collective.
    std::vector<std::pair<std::string, double>>
    max_wall_times(const MPI_Comm comm) const;

  private:
    mutable std::ostringstream           sink;
    std::unique_ptr<dealii::TimerOutput> timer;
    /// Phases running by start() (bit per Phase).
    unsigned int running = 0;
  };
} // namespace plyfrac

#endif
