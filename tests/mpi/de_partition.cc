// The DE region and its interlaminar faces give the same answer on 2 ranks
// as on 1 (issue 4, item 1: one canonical side per face, so ranks never
// disagree). Each case is solved on MPI_COMM_WORLD (2 ranks, faces between
// cells of different ranks) and on MPI_COMM_SELF (every rank alone):
//  1. 2-D cantilever, all DE, static: probe displacements and reactions
//     agree to 1e-8 (relative norm);
//  2. 3-D plate strip with a DE box, explicit: the same to 1e-8;
//  3. a [0/0] strip, all DE, bilinear interlaminar law, pulled apart in
//     mode I past complete separation: reactions at every step, the
//     delaminated area and the dissipated energy agree to 1e-8;
//  4. an asymmetric peel, explicit: the top ply of a [0/0] strip with a
//     1 mm starter crack at one end is pulled up at that end, and the
//     crack runs 2.6 mm along the strip; the interface points that have
//     failed (sorted locations) are the same on 1 and 2 ranks, as are the
//     reactions at every step (1e-8).
#include <algorithm>
#include <array>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  template <int dim>
  std::vector<double>
  solve(const std::string &text, MPI_Comm comm)
  {
    solver::SolidModel<dim> model(model_from_text<dim>(text), comm);
    model.setup();
    Recorder<dim> recorder(true);
    if (model.parameters.solver.type == solver::SolverType::static_implicit)
      solver::run_static(model, recorder);
    else
      solver::run_explicit(model, recorder);
    std::vector<double> values;
    for (const auto &r : recorder.reports)
      {
        for (const auto &p : r.probes)
          for (unsigned int d = 0; d < dim; ++d)
            values.push_back(p[d]);
        for (const auto &reaction : r.reactions)
          for (unsigned int d = 0; d < dim; ++d)
            values.push_back(reaction.second[d]);
      }
    values.push_back(recorder.reports.back().dissipated_energy);
    values.push_back(model.interface_statistics().delaminated_area);
    // Locations of the failed interface points, from every rank, sorted.
    std::vector<std::array<double, dim>> failed;
    for (const auto &p : model.interface_points())
      if (p.state.status == interface::InterfaceStatus::failed)
        {
          std::array<double, dim> x;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] = p.location[d];
          failed.push_back(x);
        }
    std::vector<std::array<double, dim>> all;
    for (const auto &part : dealii::Utilities::MPI::all_gather(comm, failed))
      all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end());
    values.push_back(all.size());
    for (const auto &x : all)
      values.insert(values.end(), x.begin(), x.end());
    values.push_back(all.size());
    return values;
  }

  template <int dim>
  std::vector<double>
  compare(const std::string &name, const std::string &text)
  {
    const auto parallel = solve<dim>(text, MPI_COMM_WORLD);
    const auto serial   = solve<dim>(text, MPI_COMM_SELF);
    double     diff = 0., norm = 0.;
    for (unsigned int i = 0; i < serial.size(); ++i)
      {
        diff += std::pow(parallel[i] - serial[i], 2);
        norm += std::pow(serial[i], 2);
      }
    check(name + ": " +
            std::to_string(
              dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)) +
            " ranks and 1 rank agree to 1e-8",
          parallel.size() == serial.size() && norm > 0. &&
            std::sqrt(diff / norm) < 1e-8);
    return serial;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  compare<2>("2-D cantilever, all DE, static",
             "set Dimension = 2\n"
             "subsection Geometry\n  set Stacking sequence = 0/90/0\n"
             "  set Ply thicknesses = 1\n  set Cells per ply = 2\n"
             "  subsection Laminate\n    set Length = 40\n"
             "    set Cells along length = 30\n  end\nend\n"
             "subsection Finite elements\n  set Degree = 2\nend\n"
             "subsection Discrete elements\n  set Region = all\nend\n"
             "subsection Boundary conditions\n  set Clamped = 0\nend\n"
             "subsection Loads\n  subsection Patch load\n"
             "    set Boundary id = 1\n    set Total force = 1, -10\n"
             "  end\nend\n"
             "subsection Output\n  set Probe points = 40, 1.5; 20, 0.3\nend\n");
  compare<3>("3-D strip, DE box, explicit",
             "set Dimension = 3\n"
             "subsection Geometry\n  set Stacking sequence = 0/90\n"
             "  set Ply thicknesses = 0.5\n  set Cells per ply = 1\n"
             "  set Width = 4\n  set Cells along width = 4\n"
             "  subsection Laminate\n    set Length = 20\n"
             "    set Cells along length = 20\n  end\nend\n"
             "subsection Finite elements\n  set Degree = 1\nend\n"
             "subsection Discrete elements\n  set Region = box\n"
             "  set Box min = 5, -1, -1\n  set Box max = 15, 5, 5\nend\n"
             "subsection Boundary conditions\n  set Clamped = 0\nend\n"
             "subsection Loads\n  subsection Patch load\n"
             "    set Boundary id = 5\n    set Patch center = 10, 2, 1\n"
             "    set Patch size = 4, 4, 1\n    set Total force = 0, 0, -100\n"
             "    set History = ramp(1e-6)\n  end\nend\n"
             "subsection Solver\n  set Type = explicit\n"
             "  set End time = 3e-6\nend\n"
             "subsection Output\n  set Probe points = 10, 2, 1; 18, 1, 0\n"
             "end\n");
  compare<2>("[0/0] strip, bilinear interlaminar law, mode I",
             "set Dimension = 2\nset Plane assumption = plane strain\n"
             "subsection Geometry\n  set Stacking sequence = 0/0\n"
             "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
             "  subsection Laminate\n    set Length = 4\n"
             "    set Cells along length = 8\n  end\nend\n"
             "subsection Finite elements\n  set Degree = 1\nend\n"
             "subsection Discrete elements\n  set Region = all\n"
             "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
             "subsection Boundary conditions\n  set Clamped = 2\n"
             "  set Prescribed displacement = 3:y:0.02:ramp(1)\nend\n"
             "subsection Solver\n  set Type = static\n"
             "  subsection Static\n    set Load steps = 100\n"
             "    set Max Newton iterations = 30\n  end\nend\n");
  const auto peel =
    compare<2>("asymmetric peel, explicit, crack growth",
               "set Dimension = 2\nset Plane assumption = plane strain\n"
               "subsection Geometry\n  set Stacking sequence = 0/0\n"
               "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
               "  set Width = 1\n  set End faces by ply = true\n"
               "  subsection Laminate\n    set Length = 6\n"
               "    set Cells along length = 24\n  end\nend\n"
               "subsection Finite elements\n  set Degree = 1\nend\n"
               "subsection Discrete elements\n  set Region = all\n"
               "  subsection Interlaminar\n    set Law = bilinear\n"
               "    set Initial crack min = 5, 0.2\n"
               "    set Initial crack max = 6, 0.3\n  end\nend\n"
               "subsection Boundary conditions\n  set Clamped = 2\n"
               "  set Prescribed displacement = 13:y:0.3:ramp(1e-4)\nend\n"
               "subsection Solver\n  set Type = explicit\n"
               "  set End time = 1e-4\nend\n");
  // The 1 mm starter crack holds 8 points (2 per 0.25 mm face): the crack
  // must have grown for the comparison to mean something.
  check_range(
    "asymmetric peel: failed interface points", peel.back(), 16., 48., 3);
  return failures();
}
