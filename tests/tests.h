// Shared helpers of plyfrac's test programs (not part of the library).
#ifndef plyfrac_tests_h
#define plyfrac_tests_h

#include <plyfrac/io/parameter_reader.h>
#include <plyfrac/solver/explicit_solver.h>
#include <plyfrac/solver/static_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace plyfrac_tests
{
  using namespace plyfrac;

  /// Counts failed checks; main() returns it.
  inline int &
  failures()
  {
    static int n = 0;
    return n;
  }

  inline bool
  root()
  {
    return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  /// Print "name: value (reference r, tolerance) ok|FAILED" on rank 0.
  inline void
  check_relative(const std::string &name,
                 const double       value,
                 const double       reference,
                 const double       tolerance,
                 const int          digits = 5)
  {
    const double error = std::abs(value - reference) / std::abs(reference);
    const bool   ok    = error <= tolerance;
    if (!ok)
      ++failures();
    if (root())
      std::cout << name << ": " << std::setprecision(digits) << value
                << " (reference " << reference << ", relative tolerance "
                << tolerance << ") " << (ok ? "ok" : "FAILED") << std::endl;
  }

  /// Print "name: within [lo, hi] ok|FAILED".
  inline void
  check_range(const std::string &name,
              const double       value,
              const double       lo,
              const double       hi,
              const int          digits = 5)
  {
    const bool ok = value >= lo && value <= hi;
    if (!ok)
      ++failures();
    if (root())
      std::cout << name << ": " << std::setprecision(digits) << value
                << " (expected in [" << lo << ", " << hi << "]) "
                << (ok ? "ok" : "FAILED") << std::endl;
  }

  /// Bending stiffness and Timoshenko shear compliance of a beam section.
  struct LayeredSection
  {
    /// EI (N mm^2).
    double bending_stiffness;
    /// int tau^2 / G b dy per unit shear force squared (mm/N per mm of
    /// beam): the shear deflection of a length L under V is c_s V L.
    double shear_compliance;
  };

  /**
   * The 3 mm [0/90/0] section of 1 mm layers (the cantilever; the bend's
   * four-ply groups) of width @p b (mm): Young's moduli along the beam
   * @p E0 and @p E90 (MPa) of the outer and middle layers, shear moduli
   * @p G0 and @p G90, the layered shear stress tau(y) = V Q(y) / (EI b)
   * integrated numerically (energy form).
   */
  inline LayeredSection
  three_layer_section(const double E0,
                      const double E90,
                      const double G0,
                      const double G90,
                      const double b)
  {
    const int           n  = 30000;
    const double        dy = 3. / n;
    std::vector<double> y(n), E(n), G(n);
    double              EI = 0.;
    for (int i = 0; i < n; ++i)
      {
        y[i]                = (i + 0.5) * dy;
        const bool zero_ply = (y[i] < 1. || y[i] > 2.);
        E[i]                = zero_ply ? E0 : E90;
        G[i]                = zero_ply ? G0 : G90;
        EI += b * E[i] * (y[i] - 1.5) * (y[i] - 1.5) * dy;
      }
    double first_moment = 0., c_s = 0.;
    for (int i = n - 1; i >= 0; --i)
      {
        first_moment += 0.5 * E[i] * (y[i] - 1.5) * dy;
        const double tau = first_moment / EI;
        c_s += b * tau * tau / G[i] * dy;
        first_moment += 0.5 * E[i] * (y[i] - 1.5) * dy;
      }
    return {EI, c_s};
  }

  /// Print "name: ok|FAILED" for a condition (value not printed).
  inline void
  check(const std::string &name, const bool ok)
  {
    if (!ok)
      ++failures();
    if (root())
      std::cout << name << ": " << (ok ? "ok" : "FAILED") << std::endl;
  }

  /// Time (s) at which the x displacement of probe @p p first reaches
  /// @p half (mm), interpolated linearly between the recorded steps; 0 if
  /// it never does (wave-arrival tests).
  template <typename RecorderType>
  double
  arrival(const RecorderType &recorder,
          const unsigned int  p,
          const double        half = 0.005)
  {
    for (unsigned int k = 1; k < recorder.reports.size(); ++k)
      {
        const double u0 = recorder.reports[k - 1].probes[p][0];
        const double u1 = recorder.reports[k].probes[p][0];
        if (u0 < half && u1 >= half)
          {
            const double t0 = recorder.reports[k - 1].time;
            const double t1 = recorder.reports[k].time;
            return t0 + (half - u0) / (u1 - u0) * (t1 - t0);
          }
      }
    return 0.;
  }

  /// An observer that records every step's report and writes nothing.
  template <int dim>
  class Recorder : public solver::StepObserver<dim>
  {
  public:
    explicit Recorder(const bool every_step = false)
        : every_step(every_step)
    {}
    bool
    wants_report(const unsigned int, const double, const bool last) override
    {
      return every_step || last;
    }
    void
    report(const solver::SolidModel<dim> &,
           const solver::StepReport<dim> &r,
           const solver::VectorType &,
           const solver::VectorType &) override
    {
      reports.push_back(r);
    }
    /// Increments of path following: recorded in order with the steps.
    void
    report_increment(const solver::SolidModel<dim> &,
                     const solver::StepReport<dim> &r) override
    {
      if (every_step)
        reports.push_back(r);
    }
    void
    message(const std::string &text) override
    {
      messages.push_back(text);
    }
    bool                                 every_step;
    std::vector<solver::StepReport<dim>> reports;
    std::vector<std::string>             messages;
  };

  /// Run the static solver; the message it stopped with, or "" if it
  /// reached its last step (the recorder keeps what was reported).
  template <int dim>
  std::string
  run_static_until_stop(solver::SolidModel<dim> &model, Recorder<dim> &recorder)
  {
    try
      {
        solver::run_static(model, recorder);
      }
    catch (const std::exception &e)
      {
        return e.what();
      }
    return "";
  }

  /// Model parameters of dimension dim from a parameter file's text.
  template <int dim>
  solver::ModelParameters<dim>
  model_from_text(const std::string &text)
  {
    const io::RunParameters run =
      io::read_parameters_from_text(text, "test.prm");
    if constexpr (dim == 2)
      return run.model_2d;
    else
      return run.model_3d;
  }
  /**
   * The bend of prm/bend_120.prm (T300/1034-C, Hoffman with the seed's
   * homothetic softening, Softening model = seed: these tests pin the seed
   * model; the smeared crack is tested in application/crack_bands,
   * inner radius 10 mm, 120 degrees, plane strain, width 10 mm, the whole
   * bend DE with the bilinear interlaminar law, base clamped, a patch
   * load of -1 N per unit t on the top end face, Q2 DG cells, one per
   * ply): @p stacking with plies of @p ply_thickness (mm), @p arc_cells
   * along the arc; @p solver is the text of subsection Solver.
   */
  inline std::string
  bend_text(const std::string &stacking,
            const std::string &ply_thickness,
            const unsigned int arc_cells,
            const std::string &solver)
  {
    return "set Dimension = 2\nset Plane assumption = plane strain\n"
           "subsection Geometry\n  set Type = bend\n"
           "  set Stacking sequence = " +
           stacking + "\n  set Ply thicknesses = " + ply_thickness +
           "\n  set Cells per ply = 1\n"
           "  set Width = 10\n  subsection Bend\n    set Inner radius = 10\n"
           "    set Arc angle = 120\n    set Cells along arc = " +
           std::to_string(arc_cells) +
           "\n  end\nend\n"
           "subsection Materials\n  subsection T300-1034C\n"
           "    set Model = Hoffman\n    set Softening model = seed\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
           "subsection Boundary conditions\n  set Clamped = 0\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 1\n    set Total force = 0, -1\n"
           "    set History = t\n  end\nend\n"
           "subsection Solver\n" +
           solver + "end\n";
  }

  /**
   * A coarse bend for solver comparisons: [0_4/90_4/0_4] with each group
   * of four plies one 1 mm discrete element (stacking [0/90/0]), 24 x 3
   * cells (bend_text()).
   */
  inline std::string
  coarse_bend_text(const std::string &solver)
  {
    return bend_text("[0/90/0]", "1", 24, solver);
  }

  /// The IM7/8552 ply material (MPa, t/mm^3) of the small DCB tests, as a
  /// Materials subsection.
  inline std::string
  im7_8552_text()
  {
    return "subsection Materials\n  set Names = IM7-8552\n"
           "  subsection IM7-8552\n    set E11 = 171420\n    set E22 = 9080\n"
           "    set E33 = 9080\n    set G12 = 5290\n    set G13 = 5290\n"
           "    set G23 = 2977\n    set nu12 = 0.32\n    set nu13 = 0.32\n"
           "    set nu23 = 0.525\n    set Density = 1.57e-9\n  end\nend\n";
  }

  /**
   * The small IM7/8552 DCB of mpi/dcb and application/dcb_hanging: two 1
   * mm arms (plane strain, width 1 mm), 30 mm long, starter crack a0 = 12
   * mm, Q2 DG cells of 0.25 x 0.5 mm, bilinear law, arm ends pulled apart
   * by 2 t mm, crack-opening path following with the direct solver, to
   * End time @p end_time in @p steps load steps; @p refined_plies goes to
   * Finite elements/Refined plies.
   */
  inline std::string
  small_dcb_text(const double       end_time,
                 const unsigned int steps,
                 const std::string &refined_plies = "",
                 const std::string &geometry      = "")
  {
    return "set Dimension = 2\nset Plane assumption = plane strain\n" +
           (geometry.empty()
              ? std::string(
                  "subsection Geometry\n  set Stacking sequence = 0/0\n"
                  "  set Ply thicknesses = 1\n  set Ply materials = IM7-8552\n"
                  "  set Cells per ply = 2\n  set Width = 1\n"
                  "  set End faces by ply = true\n"
                  "  subsection Laminate\n    set Length = 30\n"
                  "    set Cells along length = 120\n  end\nend\n")
              : geometry) +
           im7_8552_text() +
           "subsection Finite elements\n  set Degree = 2\n"
           "  set Refined plies = " +
           refined_plies +
           "\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n"
           "    set Initial crack min = 0, 0.9\n"
           "    set Initial crack max = 12, 1.1\n  end\nend\n"
           "subsection Boundary conditions\n  set Symmetry = 11:x, 13:x\n"
           "  set Prescribed displacement = 10:y:-1:t; 12:y:1:t\nend\n"
           "subsection Solver\n  set Type = static\n  set End time = " +
           dealii::Utilities::to_string(end_time) +
           "\n"
           "  subsection Static\n    set Load steps = " +
           std::to_string(steps) +
           "\n"
           "    set Max Newton iterations = 30\n"
           "    set Linear solver = direct\n"
           "    set Path following = crack opening\n  end\nend\n";
  }
} // namespace plyfrac_tests

#endif
