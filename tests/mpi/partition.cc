// 1 rank and 2 ranks give the same displacement (issue 2): each case is
// solved on MPI_COMM_WORLD (2 ranks, p4est partition) and on MPI_COMM_SELF
// (one rank, every rank solving alone); the displacements at 12 probe
// points and the reactions must agree to 1e-8 relative (static: CG to
// 1e-12; explicit: the same arithmetic up to summation order).
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  case_text(const unsigned int dim, const bool explicit_run)
  {
    std::ostringstream probes;
    for (unsigned int i = 0; i < 12; ++i)
      {
        const double x = 3. + 7.7 * i, y = 0.3 + 0.2 * (i % 12);
        probes << (i ? "; " : "") << x << ", "
               << (dim == 2 ? y : 1. + 0.6 * (i % 5));
        if (dim == 3)
          probes << ", " << y;
      }
    return "set Dimension = " + std::to_string(dim) +
           "\nsubsection Geometry\n  set Stacking sequence = 0/90/45\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 2\n"
           "  set Width = 4\n  set Cells along width = 3\n"
           "  subsection Laminate\n    set Length = 100\n"
           "    set Cells along length = " +
           (dim == 2 ? "60" : "30") +
           "\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Boundary conditions\n  set Clamped = 0\nend\n"
           "subsection Loads\n  subsection Patch load\n"
           "    set Boundary id = 1\n    set Total force = " +
           (dim == 2 ? "1, -10" : "1, 2, -10") +
           "\n    set History = ramp(1e-5)\n  end\nend\n"
           "subsection Solver\n  set Type = " +
           (explicit_run ? "explicit\n  set End time = 2e-6\n" : "static\n") +
           "end\nsubsection Output\n  set Probe points = " + probes.str() +
           "\nend\n";
  }

  template <int dim>
  std::vector<double>
  solve(const std::string &text, MPI_Comm comm)
  {
    auto parameters = model_from_text<dim>(text);
    if (dim == 2)
      for (auto &ply : parameters.geometry.laminate.plies)
        if (ply.angle == 45.)
          ply.angle = 0.;
    solver::SolidModel<dim> model(parameters, comm);
    model.setup();
    Recorder<dim> recorder;
    if (parameters.solver.type == solver::SolverType::static_implicit)
      solver::run_static(model, recorder);
    else
      solver::run_explicit(model, recorder);
    std::vector<double> values;
    for (const auto &p : recorder.reports.back().probes)
      for (unsigned int d = 0; d < dim; ++d)
        values.push_back(p[d]);
    for (const auto &r : recorder.reports.back().reactions)
      for (unsigned int d = 0; d < dim; ++d)
        values.push_back(r.second[d]);
    return values;
  }

  template <int dim>
  void
  compare(const bool explicit_run)
  {
    std::string text = case_text(dim, explicit_run);
    if (dim == 2)
      text.replace(text.find("0/90/45"), 7, "0/90/0");
    const auto parallel = solve<dim>(text, MPI_COMM_WORLD);
    const auto serial   = solve<dim>(text, MPI_COMM_SELF);
    double     diff = 0., norm = 0.;
    for (unsigned int i = 0; i < serial.size(); ++i)
      {
        diff += std::pow(parallel[i] - serial[i], 2);
        norm += std::pow(serial[i], 2);
      }
    const double       relative = std::sqrt(diff / norm);
    const unsigned int n_ranks =
      dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    check(std::to_string(dim) + "-D " + (explicit_run ? "explicit" : "static") +
            ": " + std::to_string(n_ranks) +
            " ranks and 1 rank agree to 1e-8 (relative norm)",
          relative < 1e-8 && norm > 0.);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  compare<2>(false);
  compare<3>(false);
  compare<2>(true);
  compare<3>(true);
  return failures();
}
