#ifndef plyfrac_interface_interface_registry_h
#define plyfrac_interface_interface_registry_h

#include <plyfrac/interface/interface_law.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>

#include <array>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace plyfrac
{
  namespace interface
  {
    /**
     * History of one face with a law (canonical side) per quadrature point:
     * converged and trial states, the branch held in the current load step,
     * and the area (mm^2), location (mm) and normal each point stands for.
     */
    template <int dim>
    struct FaceRecord
    {
      std::vector<InterfaceState> committed, trial;
      /// Branch held in the current load step (static solver).
      std::vector<SofteningBranch> held;
      /// Branch changes of each point in the current step.
      std::vector<unsigned char>          changes;
      std::vector<double>                 area;
      std::vector<dealii::Point<dim>>     location;
      std::vector<dealii::Tensor<1, dim>> normal;
      /// An intra-ply face opened by a crack: its points start failed and
      /// follow the crack law.
      bool crack = false;
      /// A tied face (Contact/Tied surfaces), not a face the cells share.
      bool tied = false;
      /// Open in the committed state (a crack face, or all points failed;
      /// not tied): with Contact/Opened DE faces its contact comes from the
      /// search, not from its law.
      bool open = false;

      /// Held branches = those of the committed states (softening points
      /// keep theirs, the others are automatic); no changes yet.
      void
      restore_held_branches();

      /// open from the committed states: a crack face, or an interlaminar
      /// face whose points all failed (not tied).
      void
      update_open();

      /**
       * Trial states = committed ones, held branches restored, and the
       * area (mm^2; times @p thickness_scale, the width in 2-D), location
       * and normal of each point from the face values @p side of the
       * canonical side.
       */
      void
      fill(const dealii::FEFaceValuesBase<dim> &side,
           const double                         thickness_scale);
    };

    /**
     * Sums over the points of the faces with a history (all ranks). Areas
     * in mm^2 (times the width in 2-D), energy in mJ.
     */
    struct InterfaceStatistics
    {
      /// Number of interface points.
      double n_points = 0.;
      /// Delaminated: interlaminar area whose points have failed (damage 1;
      /// contact and friction only).
      double delaminated_area = 0.;
      /// Damaged: interlaminar area whose points are past onset and still
      /// soften (0 <= damage < 1, the process zone).
      double damaged_area = 0.;
      /// Energy dissipated by the laws and by friction (mJ).
      double dissipated_energy = 0.;
      /// Area of the crack faces opened inside plies.
      double opened_crack_area = 0.;
    };

    /**
     * The registry of interface points: the interlaminar law and the law of
     * opened crack faces, and the record of every face with a history,
     * keyed by (active cell index, face number) of its canonical side. It
     * commits and resets the states of a step, holds the softening points
     * on a branch within a load step (an active set, static solver) and
     * sums the statistics of the interface points.
     */
    template <int dim>
    class InterfaceRegistry
    {
    public:
      using Key     = std::pair<unsigned int, unsigned int>;
      using Records = std::map<Key, FaceRecord<dim>>;

      /**
       * Forget every record and make the laws: @p interlaminar_law (a
       * registered law name, or "intact" for none) for the interlaminar
       * faces, and with @p open_cracked_faces the brittle law's failed
       * state (contact and friction) for crack faces; both with
       * @p parameters. No law is made without a DE region.
       */
      void
      setup(const MPI_Comm             comm,
            const bool                 discrete_region,
            const std::string         &interlaminar_law,
            const bool                 open_cracked_faces,
            const InterfaceParameters &parameters);

      /// The interlaminar law, or null ("intact" or no DE region).
      const InterfaceLaw *
      interlaminar_law() const
      {
        return interlaminar.get();
      }

      /// The law of opened crack faces, or null.
      const InterfaceLaw *
      crack_law() const
      {
        return crack.get();
      }

      /// The law of a face with a history.
      const InterfaceLaw &
      law(const FaceRecord<dim> &record) const
      {
        return record.crack ? *crack : *interlaminar;
      }

      /// @name The records
      /// @{
      typename Records::iterator
      begin()
      {
        return records.begin();
      }
      typename Records::iterator
      end()
      {
        return records.end();
      }
      typename Records::const_iterator
      begin() const
      {
        return records.begin();
      }
      typename Records::const_iterator
      end() const
      {
        return records.end();
      }
      typename Records::iterator
      find(const Key &key)
      {
        return records.find(key);
      }
      typename Records::const_iterator
      find(const Key &key) const
      {
        return records.find(key);
      }
      FaceRecord<dim> &
      at(const Key &key)
      {
        return records.at(key);
      }
      const FaceRecord<dim> &
      at(const Key &key) const
      {
        return records.at(key);
      }
      /// The record of @p key, created empty if there is none.
      FaceRecord<dim> &
      operator[](const Key &key)
      {
        return records[key];
      }
      std::size_t
      count(const Key &key) const
      {
        return records.count(key);
      }
      bool
      empty() const
      {
        return records.empty();
      }
      void
      clear()
      {
        records.clear();
      }
      /// @}

      /**
       * Accept the trial states: points that reached onset in the
       * converged state start their law (InterfaceLaw::initiate_pending()),
       * held branches restart from the committed states, and each record's
       * open flag is renewed.
       */
      void
      commit();

      /// Go back to the committed states.
      void
      reset();

      /**
       * Active-set check after a converged Newton iteration (see
       * solver::SolidModel::update_held_branches()); returns the number of
       * points changed on all ranks. With @p log, each point held on the
       * unloading branch is printed on the standard error. Collective.
       */
      unsigned int
      update_held_branches(const double tolerance, const bool log);

      /**
       * Number of interface points on all ranks, failed in the committed
       * state, that are in contact (closed: stick or slip, with a pressure
       * above 1e-3 of the law's normal strength) in the trial state but
       * not in the committed one, or the other way round: the contact
       * closures and openings of the increment being solved (points that
       * fail in it are not counted). Collective.
       */
      unsigned int
      contact_changes() const;

      /**
       * Sums over the interface points of all ranks (see
       * InterfaceStatistics). Collective.
       */
      InterfaceStatistics
      statistics() const;

      /**
       * Per active cell: bit f set if face f of the (locally owned) cell is
       * open in the committed state (a crack face, or an interlaminar face
       * all of whose points failed; tied faces are not). Both sides of such
       * a face have the bit. Entries of other cells are unspecified.
       * Collective.
       */
      std::vector<unsigned int>
      opened_face_masks(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation,
        const dealii::DoFHandler<dim> &dof_handler) const;

      /// Open faces (see opened_face_masks()), counted once per face, over
      /// all ranks. Collective.
      std::uint64_t
      n_opened_faces() const;

    private:
      MPI_Comm                            comm = MPI_COMM_SELF;
      std::unique_ptr<const InterfaceLaw> interlaminar, crack;
      Records                             records;
    };
  } // namespace interface
} // namespace plyfrac

#endif
