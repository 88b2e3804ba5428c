#ifndef plyfrac_solver_model_parameters_h
#define plyfrac_solver_model_parameters_h

#include <plyfrac/contact/contact_parameters.h>
#include <plyfrac/discretization/discrete_region.h>
#include <plyfrac/geometry/geometry_parameters.h>
#include <plyfrac/interface/interface_parameters.h>
#include <plyfrac/material/material_parameters.h>
#include <plyfrac/material/plane_reduction.h>
#include <plyfrac/solver/loading.h>

#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /// Kinematics of the bulk cells (doc/theory/kinematics.md).
    enum class Kinematics
    {
      /// Linear strain sym(grad u), Cauchy stress (the default).
      small_strain,
      /// Total Lagrangian: Green-Lagrange strain, second Piola-Kirchhoff
      /// stress, the geometric tangent.
      finite
    };

    /// Which solver drives the model.
    enum class SolverType
    {
      static_implicit,
      explicit_dynamics
    };

    /// Parameters of subsection "Solver" (times in s).
    struct SolverParameters
    {
      SolverType type = SolverType::static_implicit;
      /// End time (s); for a static run the pseudo-time of the last step.
      double end_time = 1.;

      // Static.
      unsigned int load_steps       = 1;
      double       linear_tolerance = 1e-12;
      /// "auto", "CG" or "GMRES".
      std::string linear_solver = "auto";
      /// Krylov solvers: "AMG" or "two-level".
      std::string  preconditioner        = "AMG";
      unsigned int max_linear_iterations = 2000;
      /// Trilinos Amesos package of the direct solver.
      std::string direct_solver_package = "Amesos_Klu";
      /// Direct solver: GMRES iterations within which the last
      /// factorisation, as a preconditioner, must solve a later tangent
      /// before a new one is made (Factorisation reuse); 0 = a new
      /// factorisation for every tangent that changed.
      unsigned int factorisation_reuse_iterations = 0;
      /// Print every Newton residual, cut-back and branch change.
      bool         newton_log            = false;
      double       newton_tolerance      = 1e-9;
      unsigned int max_newton_iterations = 10;
      /// Halvings of a failed load increment before the run stops.
      unsigned int max_cutbacks = 8;
      /// Solver/Static/Contact sub-steps.
      unsigned int contact_substeps = 1024;
      /// Largest number of step halvings of the Newton line search.
      unsigned int line_search_halvings = 4;
      /// Crack-opening path following once a process zone exists.
      bool path_following = false;
      /// Displacement control of the loads (Path following = load point).
      bool load_point_control = false;
      /// Load point displacement at the last step (mm).
      double load_point_displacement = 0.;
      /// Mean opening growth of the process zone per increment (mm); 0 =
      /// automatic.
      double opening_increment = 0.;
      /// Crack-opening path following: the Newton iterations that the
      /// increments of a snap-back aim at (their opening grows or shrinks
      /// by target / iterations, within 0.5 to 2); 0 = kept as it is.
      unsigned int target_newton_iterations = 0;
      /// Spring of this fraction of each free DoF's elastic diagonal
      /// stiffness towards its last converged position (dimensionless);
      /// holds fragments that lost all supports. 0 = none.
      double stabilisation = 0.;

      // Explicit.
      /// Fixed time step (s); 0 = safety factor x estimated stable step.
      double       time_step        = 0.;
      double       safety_factor    = 0.9;
      unsigned int power_iterations = 60;
      /// Rayleigh damping C = alpha M + beta K (alpha in 1/s, beta in s).
      double rayleigh_alpha = 0.;
      double rayleigh_beta  = 0.;
      /// Bulk viscosity coefficients c_1 (linear) and c_2 (quadratic),
      /// dimensionless; 0 = none (solver::BulkViscosity).
      double bulk_viscosity_linear = 0., bulk_viscosity_quadratic = 0.;
      /// Warn when a cell rotates by more than this (degrees).
      double rotation_warning = 5.;
      /// Stop as unstable when the mechanical energy exceeds this factor
      /// times the energy put in (plus the initial energy).
      double energy_growth_limit = 10.;
      /// Solver/Explicit/Allow unstable time step.
      bool allow_unstable_time_step = false;
      /// Factor on the lumped masses (dimensionless, >= 1): explicit
      /// quasi-static runs; the stable step grows with its square root.
      double mass_scaling = 1.;
      /// Explicit displacement control of the loads: the load point
      /// (defined as for the static solver) reaches this displacement
      /// (mm) at End time; 0 = the loads follow their histories in time.
      double explicit_load_point_displacement = 0.;
      /// Time (s) over which the load point's velocity rises from zero to
      /// its constant value (no vibration is left in a mode of this
      /// period).
      double load_point_ramp_time = 0.;
      /// Explicit load-point control: the run ends as collapsed when the
      /// load falls below this fraction of its peak after the peak.
      double collapse_fraction = 0.02;
      /// Explicit load-point control: time constant (s) of the first-order
      /// low-pass filter of the load that finds its peak; 0 = none.
      double load_filter_time = 0.;
      /// Explicit load-point control: past the ramp, the run ends as a
      /// dynamic collapse when the kinetic energy exceeds this fraction of
      /// the internal energy; 0 = never.
      double kinetic_energy_limit = 0.25;

      // Refinement ahead of cracks (subsection Solver/Refinement).
      /// Cells whose largest pre-peak failure index reaches this are split
      /// (dimensionless, 1 = first yield); 0 = no refinement.
      double refinement_threshold = 0.;
      /// Steps between two refinement batches.
      unsigned int refinement_interval = 10;
      /// Levels a cell may be split beyond the initial mesh.
      unsigned int refinement_levels = 2;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// Everything a model needs to run (the io layer fills it).
    template <int dim>
    struct ModelParameters
    {
      material::PlaneAssumption assumption =
        (dim == 3 ? material::PlaneAssumption::three_dimensional
                  : material::PlaneAssumption::plane_stress);
      /// Top-level entry Kinematics.
      Kinematics kinematics = Kinematics::small_strain;
      /// Finite kinematics: a quadrature point whose det F falls below this
      /// (dimensionless) is an inverted cell and stops the run.
      double minimum_jacobian = 0.01;
      /**
       * Top-level entry Inverted cells = erode (explicit runs with finite
       * kinematics): a cell with a point below minimum_jacobian loses its
       * internal forces and its DE faces for the rest of the run, its mass
       * stays; false (stop): the run stops naming the cell.
       */
      bool                                      erode_inverted_cells = false;
      geometry::GeometryParameters              geometry;
      std::vector<material::MaterialParameters> materials;
      LoadingParameters<dim>                    loading;
      SolverParameters                          solver;
      discretization::DiscreteRegionParameters  discrete;
      /// Subsection "Discrete elements/Interlaminar".
      interface::InterlaminarParameters interlaminar;
      contact::ContactParameters<dim>   contact;
      unsigned int                      degree             = 1;
      unsigned int                      global_refinements = 0;
      /// Plies refined once more after the global refinements.
      std::vector<unsigned int>       refined_plies;
      std::vector<dealii::Point<dim>> probes;

      /// The ply of @p cell (its material id is the ply index).
      template <typename Iterator>
      const geometry::Ply &
      ply_of(const Iterator &cell) const
      {
        return geometry.laminate.plies[cell->material_id()];
      }

      /// True with Kinematics = finite.
      bool
      finite_kinematics() const
      {
        return kinematics == Kinematics::finite;
      }

      /// True if some cells are discrete elements (FE_DGQ).
      bool
      has_discrete_region() const
      {
        return discrete.region != discretization::RegionType::none;
      }
    };
  } // namespace solver
} // namespace plyfrac

#endif
