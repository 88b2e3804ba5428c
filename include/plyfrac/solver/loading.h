#ifndef plyfrac_solver_loading_h
#define plyfrac_solver_loading_h

#include <plyfrac/solver/time_function.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <memory>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /// A displacement component prescribed on a boundary: u_c = a f(t).
    struct PrescribedDisplacement
    {
      dealii::types::boundary_id boundary  = 0;
      unsigned int               component = 0;
      /// Amplitude a (mm).
      double       amplitude = 0.;
      TimeFunction history;
    };

    /// A force (N) on the mesh vertex nearest to a point (mm).
    template <int dim>
    struct PointLoad
    {
      dealii::Point<dim>     position;
      dealii::Tensor<1, dim> force;
      TimeFunction           history;
      /// Its subsection, for messages ("Loads/<kind>" or "Loads/<kind> N").
      std::string section;
    };

    /// A total force (N) spread uniformly over the faces of a boundary id
    /// whose centres lie in a box (centre and size in mm).
    template <int dim>
    struct PatchLoad
    {
      /// -1 = none.
      int                    boundary = -1;
      dealii::Point<dim>     center;
      dealii::Tensor<1, dim> size;
      dealii::Tensor<1, dim> force;
      TimeFunction           history;
      /// Its subsection, for messages ("Loads/<kind>" or "Loads/<kind> N").
      std::string section;
    };

    /// A traction (MPa): dim expressions in x, y (, z) (mm) on the faces
    /// of a boundary id, scaled by the history.
    template <int dim>
    struct TractionLoad
    {
      /// -1 = none.
      int                                          boundary = -1;
      std::shared_ptr<dealii::FunctionParser<dim>> traction;
      TimeFunction                                 history;
      /// Its subsection, for messages ("Loads/<kind>" or "Loads/<kind> N").
      std::string section;
    };

    /// A body force density (N/mm^3).
    template <int dim>
    struct BodyForce
    {
      dealii::Tensor<1, dim> density;
      TimeFunction           history;
      /// Its subsection, for messages ("Loads/<kind>" or "Loads/<kind> N").
      std::string section;
    };

    /**
     * How many loads of each kind a parameter file gives: "Loads/Point
     * load" is the first point load, "Loads/Point load 2", "Point load
     * 3", ... the further ones (likewise for "Patch load", "Boundary
     * traction" and "Body force"). Found by LoadCounts::scan() in the
     * text of the file, before the parameters are declared.
     */
    struct LoadCounts
    {
      unsigned int point = 1, patch = 1, traction = 1, body = 1;

      /// The largest number N of every "subsection <kind> N" line of
      /// @p text (at least 1 per kind). Throws std::invalid_argument naming
      /// the line for N < 2 or N > 100.
      static LoadCounts
      scan(const std::string &text);
    };

    /**
     * Boundary conditions and loads: subsections "Boundary conditions" and
     * "Loads". Forces are totals in N (in 2-D over the model's width). Any
     * number of loads of each kind, each with its own history.
     */
    template <int dim>
    struct LoadingParameters
    {
      std::vector<dealii::types::boundary_id> clamped;
      /// Symmetry (roller) planes: boundary id and the normal component
      /// that is held at zero.
      std::vector<std::pair<dealii::types::boundary_id, unsigned int>> symmetry;
      std::vector<PrescribedDisplacement> prescribed;
      /// Pinned points: a location (mm) and a component held at zero at
      /// every node there (to remove a rigid-body mode).
      std::vector<std::pair<dealii::Point<dim>, unsigned int>> pinned;

      /// The loads of each kind that act (a zero force, a boundary id -1 or
      /// a zero density gives none).
      std::vector<PointLoad<dim>>    point_loads;
      std::vector<PatchLoad<dim>>    patch_loads;
      std::vector<TractionLoad<dim>> traction_loads;
      std::vector<BodyForce<dim>>    body_forces;

      /// Initial velocity (mm/s): dim expressions in x, y (, z) (mm) of
      /// subsection "Initial conditions"; null = at rest.
      std::shared_ptr<dealii::FunctionParser<dim>> initial_velocity;

      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const LoadCounts         &counts = LoadCounts());
      /// Throws InputError naming the entry.
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const LoadCounts         &counts = LoadCounts());

      /**
       * Path following solves for the load factor t, which may fall in a
       * snap-back: the state is then a function of the loads only if each
       * history is monotonic in t. Throws InputError naming the first load
       * or prescribed displacement whose history rises and falls over [0,
       * @p end_time] (s); @p mode names the Solver/Static/Path following
       * choice in the message.
       */
      void
      check_monotonic_histories(const double       end_time,
                                const std::string &mode) const;

      /**
       * The load level L(t) = sum of |h(t)| over the histories of every
       * load and prescribed displacement (dimensionless): what crack-opening
       * path following watches to tell first loading from unloading.
       */
      double
      load_level(const double t) const;

      /**
       * For each load step k = 1 ... @p load_steps of [0, @p end_time]
       * (entry k - 1): true if the step is first loading (the load level
       * rises over it and stays at or above every level reached before),
       * false if it stays at or below the earlier maximum (unloading,
       * closing, reloading). Throws InputError naming Solver/Static/Load
       * steps if a step is neither: the histories turn, or pass their
       * earlier maximum, inside it.
       */
      std::vector<bool>
      first_loading_steps(const double       end_time,
                          const unsigned int load_steps) const;

      /// "Point load", "Point load 2", ...: the subsection of load @p k
      /// (from 0) of a kind.
      static std::string
      section_name(const std::string &kind, const unsigned int k);

    private:
      void
      parse_pinned_points(const std::string &text);
      /// dim expressions in x, y (, z) separated by ';'; throws
      /// InputError naming @p section / @p entry.
      static std::shared_ptr<dealii::FunctionParser<dim>>
      parse_vector_field(const std::string &text,
                         const std::string &section,
                         const std::string &entry);
    };
  } // namespace solver
} // namespace plyfrac

#endif
