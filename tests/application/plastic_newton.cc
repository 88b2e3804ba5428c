// The global implicit Newton with the consistent tangent D_ct of the
// Hoffman material (issue 3, items 3 and 6): quadratic convergence in the
// asymptotic range on a single 3-D element and on a 3-D plate, both loaded
// beyond first yield into softening, solved with AMG-preconditioned GMRES
// (the tangent is unsymmetric while softening; set explicitly: Linear
// solver = auto picks MUMPS at these sizes, GMRES for large models).
//
// Convergence order: with e_k the free residual of Newton iteration k over
// that of iteration 0, p_k = log(e_{k+1}/e_k) / log(e_k/e_{k-1}) is 1 for
// linear and 2 for quadratic convergence. The check takes the step with the
// most plastic points and p_k of its last triple of iterates above
// round-off (e_{k+1} > 1e-13): it must be >= 1.8. A wrong (e.g. elastic or
// continuum) tangent gives p close to 1 and fails.
//
// Part 3, closed form: a 2-D plane-stress bar (90-degree ply, perfect
// plasticity) pulled to twice its yield strain carries Yt = 66.5 MPa
// (1e-6) and has dissipated Yt * (eps - Yt/E2) * volume (1e-6).
//
// Part 4, cut-back (issue 6, item 5): the single element's whole load in
// one increment with at most 8 Newton iterations is cut back, recovers,
// and ends at the reaction of a 64-step run (0.5 %).
#include <iomanip>
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// The order estimate of the last triple of iterates above round-off
  /// (see above); 0 if there is none.
  double
  convergence_order(const std::vector<double> &r)
  {
    double order = 0.;
    for (unsigned int k = 1; k + 1 < r.size(); ++k)
      {
        const double e0 = r[k - 1] / r[0], e1 = r[k] / r[0],
                     e2 = r[k + 1] / r[0];
        if (e2 > 1e-13 && e1 < e0 && e2 < e1)
          order = std::log(e2 / e1) / std::log(e1 / e0);
      }
    return order;
  }

  template <int dim>
  void
  newton_case(const std::string &name, const std::string &text)
  {
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<dim> recorder(true);
    const auto    summary = solver::run_static(model, recorder);
    // The step with the most plastic points (ties: the later one).
    const solver::StepReport<dim> *step = nullptr;
    for (const auto &r : recorder.reports)
      if (r.step > 0 && (!step || r.plastic_points >= step->plastic_points))
        step = &r;
    std::cout << "# " << name << ": " << model.space->dof_handler.n_dofs()
              << " DoFs, " << summary.steps << " load steps, "
              << summary.newton_iterations << " Newton iterations, "
              << summary.linear_solver << std::endl;
    std::cout << "  load step " << step->step << ": " << step->plastic_points
              << " plastic points, residual / first residual:" << std::endl;
    for (unsigned int k = 0; k < step->newton_residuals.size(); ++k)
      std::printf("    iteration %u  %.1e\n",
                  k,
                  step->newton_residuals[k] / step->newton_residuals[0]);
    check("  plastic points in that step", step->plastic_points > 0);
    check("  unsymmetric Krylov solver (GMRES)",
          summary.linear_solver == "GMRES");
    check("  energy dissipated by the ply material",
          recorder.reports.back().dissipated_energy > 0.);
    check_range("  asymptotic convergence order (quadratic = 2)",
                convergence_order(step->newton_residuals),
                1.8,
                3.5,
                1);
  }

  std::string
  single_element()
  {
    // A unit cube, one 30-degree ply, clamped at z = 0 and pulled along z
    // on its top face (free to move in x and y) into transverse tension
    // and 2-3 shear softening.
    return "set Dimension = 3\n"
           "subsection Geometry\n  set Stacking sequence = 30\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
           "  set Width = 1\n  set Cells along width = 1\n"
           "  subsection Laminate\n    set Length = 1\n"
           "    set Cells along length = 1\n  end\nend\n"
           "subsection Materials\n  subsection T300-1034C\n"
           "    set Model = Hoffman\n    set Softening model = seed\n  end\nend\n"
           "subsection Boundary conditions\n  set Clamped = 4\n"
           "  set Prescribed displacement = 5:z:0.008:ramp(1); "
           "5:x:0.004:ramp(1)\nend\n"
           "subsection Solver\n  set Type = static\n"
           "  subsection Static\n    set Load steps = 8\n"
           "    set Newton tolerance = 1e-14\n"
           "    set Linear solver = GMRES\n"
           "    set Linear solver tolerance = 1e-14\n"
           "    set Max Newton iterations = 30\n  end\nend\n";
  }

  std::string
  plate()
  {
    // A 4 x 4 x 1 mm [0/90]s plate (Q1, 0.5 mm cells) clamped at x = 0
    // and bent by a prescribed deflection of its far edge: points near the
    // clamp yield and soften (Yc = 26.8 MPa in transverse compression).
    return "set Dimension = 3\n"
           "subsection Geometry\n  set Stacking sequence = [0/90]s\n"
           "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
           "  set Width = 4\n  set Cells along width = 8\n"
           "  subsection Laminate\n    set Length = 4\n"
           "    set Cells along length = 8\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Materials\n  subsection T300-1034C\n"
           "    set Model = Hoffman\n    set Softening model = seed\n  end\nend\n"
           "subsection Boundary conditions\n  set Clamped = 0\n"
           "  set Prescribed displacement = 1:z:-0.1:ramp(1)\nend\n"
           "subsection Solver\n  set Type = static\n"
           "  subsection Static\n    set Load steps = 4\n"
           "    set Newton tolerance = 1e-12\n"
           "    set Linear solver = GMRES\n"
           "    set Linear solver tolerance = 1e-11\n"
           "    set Max Newton iterations = 30\n  end\nend\n";
  }

  void
  plane_stress_bar()
  {
    const double       Yt = 66.5, E2 = 11400., L = 10., eps = 2. * Yt / E2;
    std::ostringstream s;
    s << std::setprecision(17)
      << "set Dimension = 2\nset Plane assumption = plane stress\n"
      << "subsection Geometry\n  set Stacking sequence = 90\n"
      << "  set Ply thicknesses = 1\n  set Cells per ply = 2\n"
      << "  set Width = 1\n  subsection Laminate\n    set Length = " << L
      << "\n    set Cells along length = 6\n  end\nend\n"
      << "subsection Materials\n  subsection T300-1034C\n"
      << "    set Model = Hoffman\n    set Softening = false\n  end\nend\n"
      << "subsection Boundary conditions\n  set Symmetry = 0:x, 2:y\n"
      << "  set Prescribed displacement = 1:x:" << eps * L << ":ramp(1)\nend\n"
      << "subsection Solver\n  set Type = static\n"
      << "  subsection Static\n    set Load steps = 4\n"
      << "    set Newton tolerance = 1e-12\n"
      << "    set Max Newton iterations = 20\n  end\nend\n";
    solver::SolidModel<2> model(model_from_text<2>(s.str()), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder;
    solver::run_static(model, recorder);
    const auto &last = recorder.reports.back();
    std::cout << "# 2-D plane-stress bar, perfect plasticity" << std::endl;
    check_relative("  stress plateau = Yt (MPa)",
                   -last.reactions.at(0)[0] / (1. * 1.),
                   Yt,
                   1e-6);
    check_relative("  dissipated energy Yt (eps - Yt/E2) V (mJ)",
                   last.dissipated_energy,
                   Yt * (eps - Yt / E2) * L * 1. * 1.,
                   1e-6,
                   10);
  }
  /**
   * The single element's load in one step with at most 8 Newton iterations:
   * Newton cannot converge from the unloaded state in one increment, so
   * the increment is cut back and regrown; the run must still end at the
   * full load, with the reaction of a 64-step run (the softening return
   * map is path dependent: 0.5 %).
   */
  void
  cut_back_case()
  {
    const auto run = [](const std::string &steps) {
      std::string text = single_element();
      text.replace(text.find("Load steps = 8"), 14, "Load steps = " + steps);
      text.replace(text.find("Newton tolerance = 1e-14"),
                   24,
                   "Newton tolerance = 1e-12");
      text.replace(text.find("Max Newton iterations = 30"),
                   26,
                   "Max Newton iterations = 8");
      solver::SolidModel<3> model(model_from_text<3>(text), MPI_COMM_WORLD);
      model.setup();
      Recorder<3> recorder;
      const auto  summary = solver::run_static(model, recorder);
      return std::make_pair(summary, recorder.reports.back());
    };
    const auto one = run("1"), fine = run("64");
    std::cout << "# single element, whole load in one step, at most 8 "
                 "Newton iterations"
              << std::endl;
    check("  the increment is cut back", one.first.cutbacks > 0);
    check("  the run ends at the full load (t = 1 s)",
          std::abs(one.second.time - 1.) < 1e-12);
    check_relative("  reaction along z against 64 load steps (N)",
                   one.second.reactions.at(5)[2],
                   fine.second.reactions.at(5)[2],
                   0.005,
                   3);
  }

} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  newton_case<3>("single 3-D element, Hoffman with softening",
                 single_element());
  newton_case<3>("3-D [0/90]s plate, Hoffman with softening", plate());
  plane_stress_bar();
  cut_back_case();
  return failures();
}
