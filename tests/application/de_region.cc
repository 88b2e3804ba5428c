// Intact coupling of the discrete-element region reproduces the continuum
// (issue 4, item 2): FE_DGQ cells coupled by symmetric interior penalty
// with the elastic stiffness (doc/theory/de_faces.md).
//
//  1. Patch test, distorted [0/90/0] mesh (that of tests/unit/patch_test,
//     whose FE solution is exact): with the DE region a box over the middle
//     of the strip (transition faces FE|DE inside the patch) and with the
//     whole strip as DE, every cell's stress equals the exact (FE) one to
//     1e-10 of sigma_xx, 2-D plane stress Q1 and Q2 and 3-D Q1.
//  2. Cantilever of the default case (2-D plane stress, Q2): the tip
//     deflection with the whole structure as DE, and with a DE box, equals
//     the FE one within 1e-4 and the beam + shear reference 1.0527 mm within
//     0.5 % (the FE tolerance of tests/application/cantilever).
//  3. Wave speed along the fibres (2-D plane stress Q1 bar, all DE, lumped
//     DG mass): sqrt(E11/rho) = 9.7319e6 mm/s within 0.3 %; the stable time
//     step (power iteration) is at least 1/3 of the FE one on the same mesh.
//  4. A Hoffman bar with a DE box over one column of cells warns once that
//     the 6 FE cells reached the failure criterion; all DE: no warning.
#include <iomanip>
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  region(const std::string &type)
  {
    return "subsection Discrete elements\n  set Region = " + type +
           "\n  set Box min = 1.2, -1, -1\n  set Box max = 2.9, 5, 5\nend\n";
  }

  std::string
  box_2d(const std::string &text)
  {
    // 2-D boxes need two coordinates.
    std::string t = text;
    t.replace(t.find("1.2, -1, -1"), 11, "1.2, -1");
    t.replace(t.find("2.9, 5, 5"), 9, "2.9, 5");
    return t;
  }

  std::string
  patch_text(const unsigned int dim, const unsigned int degree)
  {
    return "set Dimension = " + std::to_string(dim) +
           "\nsubsection Geometry\n  set Stacking sequence = " +
           (dim == 2 ? "0/90/0" : "0/0/0") +
           "\n  set Ply thicknesses = 0.5, 1, 0.7\n  set Cells per ply = 3\n"
           "  set Width = 2\n  set Cells along width = 3\n"
           "  subsection Laminate\n    set Length = 4\n"
           "    set Cells along length = 6\n    set Distortion = 0.3\n"
           "  end\nend\nsubsection Finite elements\n  set Degree = " +
           std::to_string(degree) +
           "\nend\nsubsection Boundary conditions\n  set Symmetry = 0:x, " +
           (dim == 2 ? std::string("2:y") : std::string("2:y, 4:z")) +
           "\n  set Prescribed displacement = 1:x:0.004:constant\nend\n";
  }

  template <int dim>
  struct Solution
  {
    solver::CellFields                  fields;
    std::vector<dealii::Tensor<1, dim>> probes;
    unsigned int                        n_dofs = 0;
  };

  template <int dim>
  Solution<dim>
  solve_static(const std::string &text)
  {
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    struct FieldRecorder : public Recorder<dim>
    {
      void
      report(const solver::SolidModel<dim> &m,
             const solver::StepReport<dim> &r,
             const solver::VectorType      &u,
             const solver::VectorType      &v) override
      {
        Recorder<dim>::report(m, r, u, v);
        fields = m.cell_fields(u);
      }
      solver::CellFields fields;
    } recorder;
    solver::run_static(model, recorder);
    return {recorder.fields,
            recorder.reports.back().probes,
            static_cast<unsigned int>(model.space->dof_handler.n_dofs())};
  }

  template <int dim>
  void
  patch(const unsigned int degree)
  {
    const std::string fe_text = patch_text(dim, degree);
    const auto        fe      = solve_static<dim>(fe_text);
    for (const std::string type : {"box", "all"})
      {
        std::string text = fe_text + region(type);
        if (dim == 2)
          text = box_2d(text);
        const auto de    = solve_static<dim>(text);
        double     error = 0., scale = 0.;
        for (unsigned int c = 0; c < fe.fields.stress.size(); ++c)
          for (unsigned int k = 0; k < 6; ++k)
            {
              error = std::max(error,
                               std::abs(de.fields.stress[c][k] -
                                        fe.fields.stress[c][k]));
              scale = std::max(scale, std::abs(fe.fields.stress[c][k]));
            }
        check(std::to_string(dim) + "-D Q" + std::to_string(degree) +
                " patch test, DE region " + type + " (" +
                std::to_string(de.n_dofs) + " DoFs, FE " +
                std::to_string(fe.n_dofs) +
                "): stress error below 1e-10 of sigma_xx",
              error < 1e-10 * scale && de.n_dofs > fe.n_dofs);
      }
  }

  void
  cantilever()
  {
    const std::string fe_text =
      "set Dimension = 2\nset Plane assumption = plane stress\n"
      "subsection Geometry\n  set Stacking sequence = 0/90/0\n"
      "  set Ply thicknesses = 1\n  set Cells per ply = 2\n"
      "  set Width = 10\n  subsection Laminate\n    set Length = 100\n"
      "    set Cells along length = 100\n  end\nend\n"
      "subsection Finite elements\n  set Degree = 2\nend\n"
      "subsection Boundary conditions\n  set Clamped = 0\nend\n"
      "subsection Loads\n  subsection Patch load\n    set Boundary id = 1\n"
      "    set Total force = 0, -10\n  end\nend\n"
      "subsection Output\n  set Probe points = 100, 1.5\nend\n";
    const double fe_tip = -solve_static<2>(fe_text).probes[0][1];
    for (const std::string type : {"all", "box"})
      {
        std::string text = fe_text + region(type);
        text.replace(text.find("1.2, -1, -1"), 11, "30, -1");
        text.replace(text.find("2.9, 5, 5"), 9, "70, 5");
        const double tip = -solve_static<2>(text).probes[0][1];
        check_relative("cantilever tip, DE region " + type +
                         ", against the FE tip (mm)",
                       tip,
                       fe_tip,
                       1e-4);
        check_relative("cantilever tip, DE region " + type +
                         ", against beam + shear theory (mm)",
                       tip,
                       1.0527,
                       0.005);
      }
  }

  std::string
  bar_text()
  {
    return "set Dimension = 2\nset Plane assumption = plane stress\n"
           "subsection Geometry\n  set Stacking sequence = 0\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
           "  set Width = 1\n  subsection Laminate\n    set Length = 200\n"
           "    set Cells along length = 800\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Boundary conditions\n"
           "  set Prescribed displacement = 0:x:0.01:smoothstep(2e-6)\nend\n"
           "subsection Solver\n  set Type = explicit\n"
           "  set End time = 1.8e-5\nend\n"
           "subsection Output\n  set Probe points = 50, 0.5; 150, 0.5\nend\n" +
           region("all");
  }

  void
  waves()
  {
    std::string           text = box_2d(bar_text());
    solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<2> recorder(true);
    solver::run_explicit(model, recorder);
    const double speed = 100. / (arrival(recorder, 1) - arrival(recorder, 0));
    check_relative("wave speed along the fibres, all DE (mm/s)",
                   speed,
                   std::sqrt(146800. / 1.55e-9),
                   0.003);

    const double dt_de = solver::estimate_critical_time_step(model, 200);
    text.replace(text.find("Region = all"), 12, "Region = none");
    solver::SolidModel<2> fe(model_from_text<2>(text), MPI_COMM_WORLD);
    fe.setup();
    const double dt_fe = solver::estimate_critical_time_step(fe, 200);
    check_range("stable time step DE / FE on the same mesh",
                dt_de / dt_fe,
                1. / 3.,
                1.,
                2);
  }

  /**
   * Item 9: a Hoffman bar (90 degree ply, 4 x 2 cells) stretched past its
   * peak with a DE box over its first column of cells only: the 6 FE cells
   * reach the failure criterion and the run warns once that the DE region
   * is too small; with the whole bar DE (run just past the peak) it does
   * not warn.
   */
  void
  fe_failure_warning()
  {
    const std::string bar =
      "set Dimension = 2\nset Plane assumption = plane stress\n"
      "subsection Geometry\n  set Stacking sequence = 90\n"
      "  set Ply thicknesses = 0.25\n  set Cells per ply = 2\n"
      "  set Width = 1\n  subsection Laminate\n    set Length = 1\n"
      "    set Cells along length = 4\n  end\nend\n"
      "subsection Materials\n  subsection T300-1034C\n"
      "    set Model = Hoffman\n    set Softening model = seed\n  end\nend\n"
      "subsection Finite elements\n  set Degree = 1\nend\n"
      "subsection Discrete elements\n  set Region = box\n"
      "  set Box min = 0, 0\n  set Box max = 0.3, 1\nend\n"
      "subsection Boundary conditions\n  set Symmetry = 0:x, 2:y\n"
      "  set Prescribed displacement = 1:x:0.012:ramp(1)\nend\n"
      "subsection Solver\n  set Type = static\n"
      "  subsection Static\n    set Load steps = 60\n"
      "    set Max Newton iterations = 20\n  end\nend\n";
    const auto count_warnings = [](const std::string &text) {
      solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
      model.setup();
      Recorder<2> recorder;
      solver::run_static(model, recorder);
      unsigned int warnings = 0;
      for (const auto &m : recorder.messages)
        if (m.find("6 cell(s) of the FE region reached the failure") !=
            std::string::npos)
          ++warnings;
      return std::make_pair(warnings, recorder.messages.size());
    };
    std::cout << "# Warning when FE cells reach the failure criterion"
              << std::endl;
    const auto box = count_warnings(bar);
    check("DE box too small: one warning naming the 6 FE cells",
          box.first == 1 && box.second == 1);
    std::string all = bar;
    all.replace(all.find("Region = box"), 12, "Region = all");
    // Up to just past the peak (t = 0.49 s): beyond it the uniformly
    // softening DG cells bifurcate and Newton fails.
    all.replace(all.find("set Type = static"),
                17,
                "set Type = static\n  set End time = 0.55");
    const auto whole = count_warnings(all);
    check("whole bar DE: no warning", whole.second == 0);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  patch<2>(1);
  patch<2>(2);
  patch<3>(1);
  cantilever();
  waves();
  fe_failure_warning();
  return failures();
}
