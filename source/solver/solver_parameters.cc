#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/model_parameters.h>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    void
    SolverParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      prm.declare_entry("Type",
                        "static",
                        Patterns::Selection("static|explicit"),
                        "'static': implicit quasi-static load stepping with "
                        "Newton-Raphson and AMG-preconditioned CG; "
                        "'explicit': central-difference dynamics with a "
                        "lumped mass.");
      prm.declare_entry("End time",
                        "1",
                        Patterns::Double(0.),
                        "End time (s). For a static run the pseudo-time of "
                        "the last load step, at which the load histories are "
                        "evaluated.");
      prm.enter_subsection("Static");
      prm.declare_entry("Load steps",
                        "1",
                        Patterns::Integer(1),
                        "Number of equal load steps.");
      prm.declare_entry("Linear solver tolerance",
                        "1e-12",
                        Patterns::Double(0., 1.),
                        "The Krylov solver stops when the residual falls "
                        "below this fraction of the Newton residual "
                        "(dimensionless).");
      prm.declare_entry("Linear solver",
                        "auto",
                        Patterns::Selection("auto|CG|GMRES|direct"),
                        "Linear solver of the Newton steps: 'CG' (AMG-"
                        "preconditioned, symmetric tangent only), 'GMRES' "
                        "(AMG, right-preconditioned, accepts the unsymmetric "
                        "tangent of softening materials and interface laws), "
                        "'direct' (sparse LU, Trilinos Amesos KLU on one "
                        "process: robust for 2-D models of up to some 1e5 "
                        "DoFs whose slender cells defeat AMG, e.g. a DCB), "
                        "or 'auto': MUMPS (as direct with Direct solver "
                        "package = Amesos_Mumps) for models of up to 1e6 "
                        "DoFs in 2-D and 6e4 in 3-D, larger ones GMRES if "
                        "some ply material has history or an interlaminar "
                        "law is set, else CG.");
      prm.declare_entry(
        "Preconditioner",
        "AMG",
        Patterns::Selection("AMG|two-level"),
        "Preconditioner of the Krylov solvers (Linear solver = CG, GMRES, "
        "or auto above its direct limit): 'AMG' (ML smoothed aggregation "
        "on the tangent, near null space the rigid-body modes), or "
        "'two-level' (auxiliary space: the continuous Q1 space of the same "
        "mesh as the coarse level, its Galerkin operator P^T K P solved by "
        "ML AMG, and Chebyshev smoothing with the exact inverses of the "
        "tangent's cell blocks; meant for the DG laminates of thin, stiff "
        "plies whose cells defeat plain AMG). benchmarks/static_fede.sh "
        "prints the iterations of both.");
      prm.declare_entry("Direct solver package",
                        "Amesos_Klu",
                        Patterns::Selection("Amesos_Klu|Amesos_Mumps"),
                        "Trilinos Amesos package of Linear solver = direct: "
                        "'Amesos_Klu' (serial sparse LU) or 'Amesos_Mumps' "
                        "(MUMPS, parallel multifrontal LU, minimum degree "
                        "ordering; faster than KLU on the tangents of the "
                        "bend and the DCB, which benchmarks/static_fede.sh "
                        "times with both). Either keeps its symbolic "
                        "factorisation while the sparsity pattern of the "
                        "tangent stays the same, and reuses its numeric "
                        "one for a tangent that did not change.");
      prm.declare_entry(
        "Factorisation reuse",
        "0",
        Patterns::Integer(0, 100),
        "Linear solver = direct: 0 factorises every tangent that changed. "
        "N > 0 keeps the last factorisation as the preconditioner of GMRES "
        "on the tangents that follow (load steps and Newton iterations, "
        "while the sparsity pattern stays), to a linear residual of 1e-10 "
        "of the right-hand side; a new factorisation is made when GMRES "
        "needs more than N iterations, and for the next tangent when it "
        "needed more than N/2. Each iteration costs one solve with the "
        "factorisation and one product with the tangent, far less than a "
        "factorisation when the tangent changes in a few cells or "
        "interface points (a delamination front); the Newton iterates "
        "agree with those of exact solves to round-off. Typical: 8 "
        "(dimensionless).");
      prm.declare_entry("Max linear iterations",
                        "2000",
                        Patterns::Integer(1),
                        "Krylov iteration limit per Newton step.");
      prm.declare_entry("Newton tolerance",
                        "1e-9",
                        Patterns::Double(0., 1.),
                        "Newton stops when |f_ext - f_int| on free DoFs falls "
                        "below this fraction of the largest force norm "
                        "(dimensionless).");
      prm.declare_entry("Max Newton iterations",
                        "10",
                        Patterns::Integer(1),
                        "Newton iteration limit per load step.");
      prm.declare_entry("Line search",
                        "4",
                        Patterns::Integer(0, 20),
                        "Backtracking line search of the Newton update: the "
                        "step length is halved, at most this many times, "
                        "while the residual norm does not decrease (0 = full "
                        "Newton steps). Damps the cycling of Newton where "
                        "interface points switch between loading, unloading "
                        "and contact. With Kinematics = finite a step is "
                        "halved only where it fails (a failed return map, "
                        "an inverted cell, NaN).");
      prm.declare_entry(
        "Path following",
        "none",
        Patterns::Selection("none|crack opening|load point"),
        "'none': the load factor (pseudo-time) follows the load steps. "
        "'crack opening': once some interface point softens, each "
        "increment prescribes the growth of the mean opening (mm) of the "
        "process zone (the softening interface points, along their jumps) "
        "and the load factor becomes an unknown of Newton (bordered "
        "system), so the run follows a snap-back (the load factor falls "
        "while the crack opens). Statistics and fields are still written "
        "at the nominal load steps. It follows first loading only: load "
        "steps in which the load level (the sum of |history| over the "
        "loads) stays at or below its earlier maximum (unloading, closing "
        "into contact, reloading) are load controlled, so a history may "
        "open, close and reopen a crack if each turn falls on the end of a "
        "load step. 'load point': displacement control of "
        "the loads: each load step advances the load point's displacement "
        "(the mean displacement of the loaded faces along the load, the "
        "work-conjugate of its total) by Load point displacement / Load "
        "steps, and the load factor t is solved for (bordered Newton), so "
        "a spread load follows the structure through its peak and the "
        "load drops after it. The loads' histories must be monotonic in t "
        "(linear, e.g. 't', is best); Load steps still counts the "
        "reports.");
      prm.declare_entry("Load point displacement",
                        "0",
                        Patterns::Double(),
                        "Path following = load point: displacement (mm) of "
                        "the load point along the load at the last step "
                        "(negative to move against the load).");
      prm.declare_entry("Opening increment",
                        "0",
                        Patterns::Double(0.),
                        "Path following: growth of the process zone's mean "
                        "opening per nominal load step (mm; a strain for "
                        "crack bands); 0 = automatic. Crack opening: a "
                        "twentieth of the zone's softening range at first, "
                        "then adapted so that stable increments are about "
                        "one load step long, within 1/200 to 1/5 of the "
                        "range. Load point: the zone's opening per load "
                        "point move along the increment before, times one "
                        "step, then adapted so that the load point moves "
                        "about one step, within 1/200 to 1/20 of the "
                        "zone's scale.");
      prm.declare_entry(
        "Target Newton iterations",
        "0",
        Patterns::Integer(0, 50),
        "Path following = crack opening: the Newton iterations the "
        "increments of a snap-back (those along which the load factor "
        "falls) aim at. 0 keeps the opening of such an increment for the "
        "next one; N > 0 scales it by N / (the iterations the increment "
        "took), within 0.5 to 2 and the automatic limits of Opening "
        "increment, so that a snap-back through which Newton converges in "
        "one or two iterations is crossed in fewer, longer increments. "
        "Typical: 4 (dimensionless).");
      prm.declare_entry(
        "Stabilisation",
        "0",
        Patterns::Double(0., 1.),
        "Fragments and plies that have lost all their supports make the "
        "tangent singular. With a value s > 0 every free DoF i gets a "
        "spring s K_ii (K_ii its elastic diagonal stiffness, N/mm, from the "
        "first assembly) towards its position at the last converged "
        "increment: a free fragment stays where it was, a supported part "
        "feels a force of order s times its load per increment. "
        "Dimensionless; 0 = none. The springs are stiff against a slender "
        "structure (on a 20 mm cantilever ply s = 1e-8 changed the tip "
        "deflection by 2e-4, s = 1e-10 by less than 1e-6): keep s at 1e-10 "
        "or below. The largest spring force over the load is reported.");
      prm.declare_entry("Newton log",
                        "false",
                        Patterns::Bool(),
                        "Diagnostic: print every Newton residual (N), "
                        "cut-back, path-following increment (mm) and branch "
                        "change of the static solver on the terminal.");
      prm.declare_entry("Max cut-backs",
                        "8",
                        Patterns::Integer(0),
                        "A load increment whose Newton, Krylov or return-map "
                        "solve fails is undone and halved, at most this "
                        "many times in a row; increments grow back to the "
                        "nominal step after quick convergence.");
      prm.declare_entry(
        "Contact sub-steps",
        "1024",
        Patterns::Integer(1),
        "An increment in which failed interlaminar points close into "
        "contact or open again is redone in halves down to the nominal step "
        "/ this number (dimensionless): the work of the loads and of the "
        "internal forces over a step is the trapezoidal rule, which is "
        "exact only where the stiffness does not change within the step. "
        "1 = off.");
      prm.leave_subsection();
      prm.enter_subsection("Explicit");
      prm.declare_entry("Time step",
                        "0",
                        Patterns::Double(0.),
                        "Fixed time step (s); 0 = Safety factor times the "
                        "stable step estimated by power iteration on "
                        "M^-1 K. A fixed step above that estimate is an "
                        "input error (see Allow unstable time step).");
      prm.declare_entry("Safety factor",
                        "0.9",
                        Patterns::Double(0., 2.),
                        "Fraction of the estimated stable time step used "
                        "(dimensionless, > 0).");
      prm.declare_entry("Power iterations",
                        "60",
                        Patterns::Integer(5),
                        "Power iterations for the largest eigenvalue of "
                        "M^-1 K.");
      prm.declare_entry("Rayleigh alpha",
                        "0",
                        Patterns::Double(0.),
                        "Mass-proportional damping (1/s).");
      prm.declare_entry("Rayleigh beta",
                        "0",
                        Patterns::Double(0.),
                        "Stiffness-proportional damping (s).");
      prm.declare_entry(
        "Bulk viscosity linear",
        "0",
        Patterns::Double(0.),
        "Linear bulk viscosity c_1 (dimensionless; 0.06 is common): where a "
        "point is compressed at the volumetric strain rate r < 0 (1/s) it "
        "carries the pressure q = rho l (c_2 l r^2 - c_1 c r) (MPa), l the "
        "cell's characteristic length (mm), c its material's fastest wave "
        "speed (mm/s). It damps the ringing behind shock fronts, shortens "
        "the stable step as a damping ratio c_1 does, and its work counts as "
        "damping work (mJ). 0 = none.");
      prm.declare_entry("Bulk viscosity quadratic",
                        "0",
                        Patterns::Double(0.),
                        "Quadratic bulk viscosity c_2 (dimensionless; 1.5 is "
                        "common; see Bulk viscosity linear). It acts in "
                        "strong compression only and is not in the stable "
                        "step estimate. 0 = none.");
      prm.declare_entry("Rotation warning",
                        "5",
                        Patterns::Double(0.),
                        "Warn when a cell rotates by more than this (degrees): "
                        "the kinematics are small-strain.");
      prm.declare_entry(
        "Allow unstable time step",
        "false",
        Patterns::Bool(),
        "A Time step above the stable step estimated at the start (power "
        "iteration on M^-1 K, contact included) is an input error unless "
        "this is true; the run then only warns, and stops once the energy "
        "grows past Energy growth limit.");
      prm.declare_entry("Energy growth limit",
                        "10",
                        Patterns::Double(1.),
                        "Stop as unstable when kinetic plus internal energy "
                        "exceeds this factor times the work put in "
                        "(dimensionless).");
      prm.enter_subsection("Quasi-static");
      prm.declare_entry("Mass scaling",
                        "1",
                        Patterns::Double(1.),
                        "Factor on every lumped mass (dimensionless, >= 1). "
                        "For explicit quasi-static runs: the stable time "
                        "step grows with its square root, and so do the "
                        "natural periods, so a load that is slow against "
                        "them stays quasi-static in fewer steps of a given "
                        "load duration. The kinetic energy is reported with "
                        "the scaled masses; keep it a small fraction of the "
                        "internal energy.");
      prm.declare_entry("Load point displacement",
                        "0",
                        Patterns::Double(),
                        "Explicit displacement control of the loads (mm): "
                        "the load point (the mean displacement of the "
                        "loaded faces along the load, as for Solver/Static/"
                        "Path following = load point) is moved to this "
                        "value at End time, and at every step the load "
                        "factor t of the loads' histories (which should be "
                        "linear in t) is the one that puts the load point "
                        "exactly on its path; the load then falls by itself "
                        "after the peak. 0 = the loads follow their "
                        "histories in time.");
      prm.declare_entry("Ramp time",
                        "0",
                        Patterns::Double(0.),
                        "Load point displacement: time (s) over which the "
                        "load point's velocity rises linearly from zero to "
                        "its constant value. A ramp as long as the first "
                        "natural period leaves no vibration in that mode.");
      prm.declare_entry("Collapse fraction",
                        "0.02",
                        Patterns::Double(0., 1.),
                        "Load point displacement: the run ends as collapsed "
                        "when, after the peak, the load falls below this "
                        "fraction of the peak load (dimensionless; 0 = run "
                        "to End time).");
      prm.declare_entry("Load filter time",
                        "0",
                        Patterns::Double(0.),
                        "Load point displacement: time constant (s) of the "
                        "first-order low-pass filter applied to the load "
                        "before its peak is taken (the load factor that "
                        "holds the load point on its path carries the "
                        "stress waves that reach the loaded faces); 0 = no "
                        "filter. The statistics keep the unfiltered load.");
      prm.declare_entry("Kinetic energy limit",
                        "0.25",
                        Patterns::Double(0.),
                        "Load point displacement: after the ramp, the run "
                        "ends as a dynamic collapse once the kinetic energy "
                        "exceeds this fraction of the internal energy "
                        "(dimensionless; a quasi-static run stays at a few "
                        "per cent). The peak load is taken while the run is "
                        "quasi-static. 0 = never.");
      prm.leave_subsection();
      prm.leave_subsection();
      prm.enter_subsection("Refinement");
      prm.declare_entry("Failure index threshold",
                        "0",
                        Patterns::Double(0.),
                        "Cells in which a ply material point reaches this "
                        "pre-peak failure index (dimensionless, 1 = first "
                        "yield) are split by refinement, so the mesh is "
                        "fine where a crack arrives; 0 = never refine. "
                        "Solution and material history move to the new "
                        "cells; cells are never coarsened.");
      prm.declare_entry("Interval",
                        "10",
                        Patterns::Integer(1),
                        "Load or time steps between two refinement "
                        "batches.");
      prm.declare_entry("Levels",
                        "2",
                        Patterns::Integer(0, 10),
                        "How many times a cell of the initial mesh may be "
                        "split.");
      prm.leave_subsection();
      prm.leave_subsection();
    }



    void
    SolverParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      type     = prm.get("Type") == "static" ? SolverType::static_implicit
                                             : SolverType::explicit_dynamics;
      end_time = prm.get_double("End time");
      if (!(end_time > 0.))
        throw InputError("Solver", "End time", "must be positive (s)");
      prm.enter_subsection("Static");
      load_steps            = prm.get_integer("Load steps");
      linear_tolerance      = prm.get_double("Linear solver tolerance");
      linear_solver         = prm.get("Linear solver");
      direct_solver_package = prm.get("Direct solver package");
      preconditioner        = prm.get("Preconditioner");
      factorisation_reuse_iterations = prm.get_integer("Factorisation reuse");
      if (factorisation_reuse_iterations > 0 && linear_solver != "direct" &&
          linear_solver != "auto")
        throw InputError("Solver/Static",
                         "Factorisation reuse",
                         "keeps a factorisation of the direct solver: set "
                         "Linear solver = direct or auto, or Factorisation "
                         "reuse = 0");
      newton_log              = prm.get_bool("Newton log");
      max_linear_iterations   = prm.get_integer("Max linear iterations");
      newton_tolerance        = prm.get_double("Newton tolerance");
      max_newton_iterations   = prm.get_integer("Max Newton iterations");
      max_cutbacks            = prm.get_integer("Max cut-backs");
      contact_substeps        = prm.get_integer("Contact sub-steps");
      line_search_halvings    = prm.get_integer("Line search");
      path_following          = prm.get("Path following") == "crack opening";
      load_point_control      = prm.get("Path following") == "load point";
      load_point_displacement = prm.get_double("Load point displacement");
      if (load_point_control && load_point_displacement == 0.)
        throw InputError("Solver/Static",
                         "Load point displacement",
                         "must not be zero with Path following = load point "
                         "(mm)");
      opening_increment        = prm.get_double("Opening increment");
      target_newton_iterations = prm.get_integer("Target Newton iterations");
      if (target_newton_iterations > 0 && !path_following)
        throw InputError("Solver/Static",
                         "Target Newton iterations",
                         "sizes the increments of Path following = crack "
                         "opening: set that, or Target Newton iterations = "
                         "0");
      stabilisation = prm.get_double("Stabilisation");
      prm.leave_subsection();
      prm.enter_subsection("Refinement");
      refinement_threshold = prm.get_double("Failure index threshold");
      refinement_interval  = prm.get_integer("Interval");
      refinement_levels    = prm.get_integer("Levels");
      prm.leave_subsection();
      prm.enter_subsection("Explicit");
      time_step     = prm.get_double("Time step");
      safety_factor = prm.get_double("Safety factor");
      if (!(safety_factor > 0.))
        throw InputError("Solver/Explicit",
                         "Safety factor",
                         "must be > 0 (the fraction of the estimated stable "
                         "time step taken; 0.9 is the default)");
      power_iterations         = prm.get_integer("Power iterations");
      rayleigh_alpha           = prm.get_double("Rayleigh alpha");
      rayleigh_beta            = prm.get_double("Rayleigh beta");
      bulk_viscosity_linear    = prm.get_double("Bulk viscosity linear");
      bulk_viscosity_quadratic = prm.get_double("Bulk viscosity quadratic");
      rotation_warning         = prm.get_double("Rotation warning");
      energy_growth_limit      = prm.get_double("Energy growth limit");
      allow_unstable_time_step = prm.get_bool("Allow unstable time step");
      prm.enter_subsection("Quasi-static");
      mass_scaling = prm.get_double("Mass scaling");
      explicit_load_point_displacement =
        prm.get_double("Load point displacement");
      load_point_ramp_time = prm.get_double("Ramp time");
      collapse_fraction    = prm.get_double("Collapse fraction");
      load_filter_time     = prm.get_double("Load filter time");
      kinetic_energy_limit = prm.get_double("Kinetic energy limit");
      if (load_point_ramp_time >= end_time)
        throw InputError("Solver/Explicit/Quasi-static",
                         "Ramp time",
                         "must be shorter than Solver/End time (s)");
      prm.leave_subsection();
      prm.leave_subsection();
      prm.leave_subsection();
    }
  } // namespace solver
} // namespace plyfrac
