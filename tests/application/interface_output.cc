// ParaView output of the interface faces (issue 4, item 9): the mode-I
// model of delamination.cc (two 0.25 mm plies, all DE, the extrinsic
// bilinear interlaminar law), here 1 mm long in 4 cells and 2 mm wide,
// pulled apart far past failure (u_y = 0.02 mm; the interface fails at
// some 0.012 mm) with a small slide of the top (u_x = 0.001 mm), which
// also keeps the top ply from drifting along x once it is free. The interface
// files are written with io::InterfaceOutput at a step before onset and at the
// last step, then read back (the test parses the written VTU, PVTU and PVD
// files).
//
// Checks: one line cell per interlaminar face (4), all at the interface
// y = 0.25 mm, their lengths summing to the interface area / width; before
// onset damage 0, status bonded, closed; after failure damage 1, status
// failed, open, zero normal traction, and the normal gap equal to the
// prescribed opening minus the elastic stretch of the plies, which is zero
// since the failed interface carries no load (1e-6 relative), and the
// slip equal to the prescribed slide (same reason). The PVTU lists one piece
// per rank and the PVD both steps with their times. A 3-D version (2 x 2 faces,
// one load step) checks that the faces are quadrilaterals in VTK order: their
// areas (computed from the diagonals, zero for a self-crossing order) sum to
// length x width.
#include <plyfrac/io/interface_output.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  std::string
  read_text(const std::string &name)
  {
    std::ifstream      in(name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// The numbers of the DataArray called @p name of a VTU file's text.
  std::vector<double>
  data_array(const std::string &xml, const std::string &name)
  {
    const auto where = xml.find("Name=\"" + name + "\"");
    if (where == std::string::npos)
      return {};
    const auto          begin = xml.find('>', where) + 1;
    const auto          end   = xml.find("</DataArray>", begin);
    std::istringstream  in(xml.substr(begin, end - begin));
    std::vector<double> values;
    double              v;
    while (in >> v)
      values.push_back(v);
    return values;
  }

  /// How often @p what occurs in @p text.
  unsigned int
  count(const std::string &text, const std::string &what)
  {
    unsigned int n = 0;
    for (auto p = text.find(what); p != std::string::npos;
         p      = text.find(what, p + 1))
      ++n;
    return n;
  }

  double
  max_of(const std::vector<double> &v)
  {
    return v.empty() ? 0. : *std::max_element(v.begin(), v.end());
  }

  double
  min_of(const std::vector<double> &v)
  {
    return v.empty() ? 0. : *std::min_element(v.begin(), v.end());
  }

  /// Writes the interface files at the chosen steps and keeps the reports.
  template <int dim>
  class InterfaceWriter : public solver::StepObserver<dim>
  {
  public:
    InterfaceWriter(const std::string               &directory,
                    const std::vector<unsigned int> &steps)
        : output(directory, "solution", MPI_COMM_WORLD)
        , steps(steps)
    {}
    bool
    wants_report(const unsigned int step, const double, const bool) override
    {
      return std::find(steps.begin(), steps.end(), step) != steps.end();
    }
    void
    report(const solver::SolidModel<dim> &model,
           const solver::StepReport<dim> &r,
           const solver::VectorType &,
           const solver::VectorType &) override
    {
      pvtu.push_back(output.write(model, r.time, reports.size()));
      reports.push_back(r);
    }
    void
    message(const std::string &) override
    {}
    io::InterfaceOutput<dim>             output;
    std::vector<unsigned int>            steps;
    std::vector<std::string>             pvtu;
    std::vector<solver::StepReport<dim>> reports;
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::filesystem::path              folder =
    std::filesystem::temp_directory_path() /
    ("plyfrac_interface_output_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);

  const double width = 2., length = 1., thickness = 0.25, u_end = 0.02,
               u_slide = 0.001;
  const std::string text =
    "set Dimension = 2\nset Plane assumption = plane strain\n"
    "subsection Geometry\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
    "  set Width = 2\n  subsection Laminate\n    set Length = 1\n"
    "    set Cells along length = 4\n  end\nend\n"
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Discrete elements\n  set Region = all\n"
    "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
    "subsection Boundary conditions\n  set Clamped = 2\n"
    "  set Prescribed displacement = 3:y:0.02:t; 3:x:0.001:t\nend\n"
    "subsection Solver\n  set Type = static\n"
    "  subsection Static\n    set Load steps = 200\n"
    "    set Max Newton iterations = 30\n  end\nend\n";
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();
  InterfaceWriter<2> writer(folder.string(), {10, 200});
  solver::run_static(model, writer);

  std::cout << "# Mode I, 4 interlaminar faces: output at t = "
            << writer.reports[0].time << " (before onset) and "
            << writer.reports[1].time << " (after failure)" << std::endl;
  const std::string pvtu = read_text((folder / writer.pvtu[1]).string());
  check("PVTU lists one piece per rank",
        count(pvtu, "<Piece ") ==
          dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD));
  const std::string pvd =
    read_text((folder / "solution_interfaces.pvd").string());
  check("PVD lists both steps with their times",
        count(pvd, "<DataSet ") == 2 &&
          pvd.find("timestep=\"0.05\"") != std::string::npos &&
          pvd.find("file=\"solution_interfaces_0001.pvtu\"") !=
            std::string::npos);

  for (unsigned int k = 0; k < 2; ++k)
    {
      const std::string xml =
        read_text((folder / writer.output.piece_name(k, 0)).string());
      const auto points = data_array(xml, "Points");
      const auto cells  = data_array(xml, "connectivity");
      const auto types  = data_array(xml, "types");
      const auto damage = data_array(xml, "damage");
      const auto status = data_array(xml, "status");
      const auto open   = data_array(xml, "open");
      const auto gap    = data_array(xml, "normal_gap_mm");
      const auto slip   = data_array(xml, "slip_mm");
      const auto tn     = data_array(xml, "normal_traction_MPa");
      const auto type   = data_array(xml, "interface_type");
      const auto rank   = data_array(xml, "rank");
      std::cout << (k == 0 ? "# Before onset" : "# After failure") << std::endl;
      check_relative("face cells = interlaminar faces", damage.size(), 4, 0.);
      check("cells are lines (VTK type 3), interface_type 1, rank 0",
            types.size() == 4 && min_of(types) == 3 && max_of(types) == 3 &&
              min_of(type) == 1 && max_of(type) == 1 && max_of(rank) == 0 &&
              cells.size() == 8);
      double total_length = 0., y_error = 0.;
      for (unsigned int c = 0; c + 1 < cells.size(); c += 2)
        {
          const unsigned int a = cells[c], b = cells[c + 1];
          total_length += std::hypot(points[3 * b] - points[3 * a],
                                     points[3 * b + 1] - points[3 * a + 1]);
          y_error = std::max({y_error,
                              std::abs(points[3 * a + 1] - thickness),
                              std::abs(points[3 * b + 1] - thickness)});
        }
      check_range(
        "faces at the interface: |y - 0.25 mm| (mm)", y_error, 0., 1e-12, 1);
      if (k == 0)
        {
          check_range("damage", max_of(damage), 0., 0., 1);
          check_range("status (0 bonded)", max_of(status), 0., 0., 1);
          check_range("open", max_of(open), 0., 0., 1);
          // An extrinsic law holds no traction before onset (the intact
          // coupling carries the face); the jump of the interior penalty is
          // small (some 1e-6 mm) against the 0.009 mm final opening.
          check_range("normal traction of the law (MPa)",
                      std::max(std::abs(min_of(tn)), std::abs(max_of(tn))),
                      0.,
                      0.,
                      1);
          check_range("|normal gap| (mm)",
                      std::max(std::abs(min_of(gap)), std::abs(max_of(gap))),
                      0.,
                      1e-5,
                      1);
          check_relative("sum of face lengths = length (mm)",
                         total_length,
                         length,
                         1e-12);
        }
      else
        {
          const auto &r = writer.reports[1];
          check_range("|reaction| after failure (N)",
                      r.reactions.at(3).norm(),
                      0.,
                      1e-8,
                      1);
          check_range("damage", min_of(damage), 1., 1., 1);
          check_range("status (2 failed)", min_of(status), 2., 2., 1);
          check_range("open", min_of(open), 1., 1., 1);
          check_range("|normal traction| (MPa)",
                      std::max(std::abs(min_of(tn)), std::abs(max_of(tn))),
                      0.,
                      1e-8,
                      1);
          // Ply stretch u = R h / (E2 A) with R = 0: no stretch.
          check_relative("smallest normal gap = prescribed opening (mm)",
                         min_of(gap),
                         u_end,
                         1e-6);
          check_relative("largest normal gap = prescribed opening (mm)",
                         max_of(gap),
                         u_end,
                         1e-6);
          check_relative("smallest slip = prescribed slide (mm)",
                         min_of(slip),
                         u_slide,
                         1e-6);
          check_relative("largest slip = prescribed slide (mm)",
                         max_of(slip),
                         u_slide,
                         1e-6);
          check_relative("sum of face lengths = interface area / width (mm)",
                         total_length,
                         r.delaminated_area / width,
                         1e-12);
        }
    }

  // 3-D: 2 x 2 interlaminar faces of 0.5 x 0.25 mm, one load step.
  {
    const std::string text3 =
      "set Dimension = 3\n"
      "subsection Geometry\n  set Stacking sequence = 0/90\n"
      "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
      "  set Width = 0.5\n  set Cells along width = 2\n"
      "  subsection Laminate\n    set Length = 1\n"
      "    set Cells along length = 2\n  end\nend\n"
      "subsection Finite elements\n  set Degree = 1\nend\n"
      "subsection Discrete elements\n  set Region = all\n"
      "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
      "subsection Boundary conditions\n  set Clamped = 4\n"
      "  set Prescribed displacement = 5:z:0.001:t\nend\n"
      "subsection Solver\n  set Type = static\n"
      "  subsection Static\n    set Load steps = 1\n  end\nend\n";
    solver::SolidModel<3> model3(model_from_text<3>(text3), MPI_COMM_WORLD);
    model3.setup();
    InterfaceWriter<3> writer3((folder / "3d").string(), {1});
    std::filesystem::create_directories(folder / "3d");
    solver::run_static(model3, writer3);
    const std::string xml =
      read_text((folder / "3d" / writer3.output.piece_name(0, 0)).string());
    const auto points = data_array(xml, "Points");
    const auto cells  = data_array(xml, "connectivity");
    const auto types  = data_array(xml, "types");
    std::cout << "# 3-D, 4 interlaminar faces" << std::endl;
    check("cells are quadrilaterals (VTK type 9)",
          types.size() == 4 && min_of(types) == 9 && max_of(types) == 9 &&
            cells.size() == 16);
    double area = 0., z_error = 0.;
    for (unsigned int c = 0; c + 3 < cells.size(); c += 4)
      {
        dealii::Tensor<1, 3> p[4];
        for (unsigned int v = 0; v < 4; ++v)
          for (unsigned int d = 0; d < 3; ++d)
            p[v][d] = points[3 * cells[c + v] + d];
        area += 0.5 * dealii::cross_product_3d(p[2] - p[0], p[3] - p[1]).norm();
        for (unsigned int v = 0; v < 4; ++v)
          z_error = std::max(z_error, std::abs(p[v][2] - thickness));
      }
    check_range(
      "faces at the interface: |z - 0.25 mm| (mm)", z_error, 0., 1e-12, 1);
    check_relative("sum of quadrilateral areas = length x width (mm^2)",
                   area,
                   0.5,
                   1e-12);
  }

  std::filesystem::remove_all(folder);
  return failures();
}
