// What a run reports about itself (issue 23, item 3 and the cell data of
// item 4), checked through the application on 1 and 2 ranks:
//
//  1. Probes of the stress (Output/Probe fields = displacement, stress,
//     ply_stress) in a 3-D strip of one 30 degree carbon/epoxy ply under
//     uniaxial tension (x-rollers at both ends, 0.01 mm pulled over 10 mm;
//     pinned points take out the rigid modes and carry nothing). Closed
//     form: sigma_xx = E_x(30) u / L with 1/E_x = c^4/E1 + (1/G12 -
//     2 nu12/E1) s^2 c^2 + s^4/E2, the other global components zero, and in
//     the ply frame sigma_11 = sigma c^2, sigma_22 = sigma s^2, sigma_12 =
//     -sigma s c (Q1 is exact for this linear field; relative 1e-6, the
//     fields are written in single precision). The reaction at x = L is
//     sigma_xx times the section (1e-6), the pins' reactions vanish
//     (< 1e-8 N). The .vtu pieces hold the stress as VTK cell data
//     (zlib-compressed binary, as DataOut's arrays; decoded here): every
//     output cell of every piece carries sigma_xx (1e-6), the pieces' cell
//     counts add up to the model's cells and the .pvtu declares the array.
//  2. A pinned point that holds two DE cells (2-D, two 0 degree plies of
//     1 mm, all DE with the intact coupling; 20 mm long, x-rollers at
//     x = 0 and a pin at the plies' common corner (0, 1) : y; 10 N down at
//     x = 20): the pin carries the whole vertical load, reaction_pin0_y =
//     +10 N (the support's force on the body, as for boundaries; 1e-8),
//     and the rollers none of it along x (< 1e-8 N).
//  3. Areas per interface: three plies of 2 mm (1 x 1 mm, the plies 1 and
//     2 DE with the bilinear law, so ply 0 / ply 1 is an FE|DE transition
//     that never breaks) pulled apart through the thickness under
//     crack-opening path following until ply 1 / ply 2 has failed: the
//     summary lists that interface alone, its delaminated area is the
//     face, 1 mm^2 (x width 1 mm; 1e-9), and equals the run's total.
#include <plyfrac/io/application.h>

#include <deal.II/base/mpi.h>

#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "../pulled_plies.h"
#include "../statistics_file.h"
#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// A folder of this run (the same on every rank).
  std::string
  work_folder(const std::string &name)
  {
    const int pid =
      dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD, int(getpid()), 0);
    const auto folder =
      std::filesystem::temp_directory_path() /
      ("plyfrac_run_summary_" + name + "_" + std::to_string(pid));
    return folder.string();
  }

  /// Run @p text (its Output/Directory set to @p folder); the terminal.
  std::string
  run(const std::string &text, const std::string &folder)
  {
    const std::string with_output = text +
                                    "subsection Output\n"
                                    "  set Directory = " +
                                    folder +
                                    "\n  set Progress interval = 0\n"
                                    "  set Print timing = false\nend\n";
    std::ostringstream out, err;
    const int          code = io::run_case_text(
      with_output, "run_summary.prm", MPI_COMM_WORLD, out, err);
    check("run exits with 0" + (code == 0 ? std::string() : ": " + err.str()),
          code == 0);
    return dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD, out.str(), 0);
  }

  /// The last row's value of column @p name of folder/statistics.csv.
  double
  last_value(const std::string &folder, const std::string &name)
  {
    const StatisticsTable table = read_statistics(folder + "/statistics.csv");
    return table.column(name).back();
  }

  /// The whole text of a file.
  std::string
  text_of(const std::string &file)
  {
    std::ifstream     in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /**
   * The values of a VTK binary array of a zlib-compressed file (one block:
   * the base64 of the UInt32 header 1, size, last size, compressed size,
   * then the base64 of the compressed block).
   */
  std::vector<double>
  decode_compressed(const std::string &text)
  {
    const std::size_t header_chars = 24; // 16 bytes in base64
    const auto        header =
      dealii::Utilities::decode_base64(text.substr(0, header_chars));
    const auto packed =
      dealii::Utilities::decode_base64(text.substr(header_chars));
    std::uint32_t sizes[4];
    std::memcpy(sizes, header.data(), sizeof(sizes));
    std::vector<float> floats(sizes[1] / sizeof(float));
    uLongf             bytes = sizes[1];
    if (uncompress(reinterpret_cast<Bytef *>(floats.data()),
                   &bytes,
                   reinterpret_cast<const Bytef *>(packed.data()),
                   packed.size()) != Z_OK)
      return {};
    return std::vector<double>(floats.begin(), floats.end());
  }

  /**
   * The values of the cell data array @p name in a .vtu piece (ascii or
   * zlib-compressed binary), and its NumberOfCells.
   */
  std::pair<std::vector<double>, unsigned int>
  cell_array(const std::string &piece, const std::string &name)
  {
    const std::string text = text_of(piece);
    std::smatch       cells;
    std::regex_search(text, cells, std::regex("NumberOfCells=\"([0-9]+)\""));
    const std::size_t   data  = text.find("<CellData>");
    const std::size_t   start = text.find("Name=\"" + name + "\"", data);
    std::vector<double> values;
    if (data != std::string::npos && start != std::string::npos)
      {
        const std::size_t  open = text.find('>', start) + 1;
        std::istringstream in(
          text.substr(open, text.find("</DataArray>", start) - open));
        if (text.substr(start, open - start).find("format=\"binary\"") !=
            std::string::npos)
          {
            std::string encoded;
            in >> encoded;
            values = decode_compressed(encoded);
          }
        else
          {
            double x;
            while (in >> x)
              values.push_back(x);
          }
      }
    return {values, cells.empty() ? 0u : unsigned(std::stoul(cells[1]))};
  }

  void
  off_axis_strip()
  {
    const double      E1 = 146800., E2 = 9650., G12 = 4900., nu12 = 0.3;
    const double      L = 10., u = 0.01, W = 2., h = 1.;
    const std::string folder = work_folder("strip");
    const std::string text =
      "set Dimension = 3\n"
      "subsection Geometry\n  set Stacking sequence = 30\n"
      "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
      "  set Width = 2\n  set Cells along width = 2\n"
      "  set Ply materials = ply\n"
      "  subsection Laminate\n    set Length = 10\n"
      "    set Cells along length = 4\n  end\nend\n"
      "subsection Materials\n  set Names = ply\n  subsection ply\n"
      "    set E11 = 146800\n    set E22 = 9650\n    set E33 = 9650\n"
      "    set G12 = 4900\n    set G13 = 4900\n    set G23 = 3300\n"
      "    set nu12 = 0.3\n    set nu13 = 0.3\n    set nu23 = 0.45\n"
      "  end\nend\n"
      "subsection Finite elements\n  set Degree = 1\nend\n"
      "subsection Boundary conditions\n  set Symmetry = 0:x\n"
      "  set Prescribed displacement = 1:x:0.01:ramp(1)\n"
      "  set Pinned points = 0, 0, 0 : yz; 0, 2, 0 : z\nend\n"
      "subsection Solver\n  set Type = static\n"
      "  subsection Static\n    set Load steps = 1\n  end\nend\n"
      "subsection Output\n  set Probe points = 5, 1, 0.5\n"
      "  set Probe fields = displacement, stress, ply_stress\nend\n";
    // Output/Directory comes after the case's own Output subsection.
    run(text, folder);

    const double c = std::cos(M_PI / 6.), s = std::sin(M_PI / 6.);
    const double compliance = std::pow(c, 4) / E1 +
                              (1. / G12 - 2. * nu12 / E1) * s * s * c * c +
                              std::pow(s, 4) / E2;
    const double sigma = u / L / compliance;
    if (root())
      std::cout << "Strip: E_x(30 deg) = " << 1. / compliance << " MPa"
                << std::endl;
    check_relative("probe0_ux_mm (u / 2)",
                   last_value(folder, "probe0_ux_mm"),
                   u / 2.,
                   1e-6);
    check_relative("probe0_stress_xx_MPa",
                   last_value(folder, "probe0_stress_xx_MPa"),
                   sigma,
                   1e-6);
    double largest_other = 0.;
    for (const char *other :
         {"stress_yy", "stress_zz", "stress_xy", "stress_yz", "stress_zx"})
      largest_other =
        std::max(largest_other,
                 std::abs(last_value(folder,
                                     std::string("probe0_") + other + "_MPa")));
    // Round-off only (its value differs with the rank count).
    check("largest other global component below 1e-6 sigma_xx",
          largest_other < 1e-6 * sigma);
    check_relative("probe0_stress_11_MPa (sigma c^2)",
                   last_value(folder, "probe0_stress_11_MPa"),
                   sigma * c * c,
                   1e-6);
    check_relative("probe0_stress_22_MPa (sigma s^2)",
                   last_value(folder, "probe0_stress_22_MPa"),
                   sigma * s * s,
                   1e-6);
    // The fibres at +30 degrees from x towards y: sigma_12 = -sigma s c.
    check_relative("probe0_stress_12_MPa (-sigma s c)",
                   last_value(folder, "probe0_stress_12_MPa"),
                   -sigma * s * c,
                   1e-6);
    check_relative("reaction_1_x_N (sigma_xx W h)",
                   last_value(folder, "reaction_1_x_N"),
                   sigma * W * h,
                   1e-6);
    double pins = 0.;
    for (const char *pin :
         {"reaction_pin0_y_N", "reaction_pin0_z_N", "reaction_pin1_z_N"})
      pins = std::max(pins, std::abs(last_value(folder, pin)));
    check("the pinned reactions below 1e-8 N", pins < 1e-8);

    // The stress as VTK cell data, in every piece of the last output.
    const unsigned int n_ranks =
      dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    unsigned int cells = 0, valued = 0;
    double       error = 0.;
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        const auto array =
          cell_array(folder + "/solution_0001." + std::to_string(r) + ".vtu",
                     "stress_xx");
        cells += array.second;
        valued += array.first.size();
        for (const double x : array.first)
          error = std::max(error, std::abs(x - sigma) / sigma);
      }
    check("the pieces' output cells are the model's 8 cells", cells == 8);
    check("every output cell has stress_xx as cell data", valued == cells);
    check_range("largest relative error of the cell data stress_xx",
                error,
                0.,
                1e-6);
    const std::string pvtu = text_of(folder + "/solution_0001.pvtu");
    check("the .pvtu declares stress_xx and ply as cell data",
          pvtu.find("<PCellData>") != std::string::npos &&
            pvtu.find("Name=\"stress_xx\"", pvtu.find("<PCellData>")) !=
              std::string::npos &&
            pvtu.find("Name=\"ply\"", pvtu.find("<PCellData>")) !=
              std::string::npos);
  }

  void
  pinned_de_corner()
  {
    const std::string folder = work_folder("pin");
    const std::string text =
      "set Dimension = 2\nset Plane assumption = plane stress\n"
      "subsection Geometry\n  set Stacking sequence = 0/0\n"
      "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
      "  set Width = 1\n  subsection Laminate\n    set Length = 20\n"
      "    set Cells along length = 10\n  end\nend\n"
      "subsection Finite elements\n  set Degree = 1\nend\n"
      "subsection Discrete elements\n  set Region = all\nend\n"
      "subsection Boundary conditions\n  set Symmetry = 0:x\n"
      "  set Pinned points = 0, 1 : y\nend\n"
      "subsection Loads\n  subsection Patch load\n    set Boundary id = 1\n"
      "    set Total force = 0, -10\n  end\nend\n"
      "subsection Solver\n  set Type = static\n"
      "  subsection Static\n    set Load steps = 1\n  end\nend\n";
    const std::string terminal = run(text, folder);
    check_relative("pin at the DE corner (0, 1): reaction_pin0_y_N",
                   last_value(folder, "reaction_pin0_y_N"),
                   10.,
                   1e-8);
    check("rollers: |reaction_0_x_N| below 1e-8 N",
          std::abs(last_value(folder, "reaction_0_x_N")) < 1e-8);
    check("the summary prints the pinned point's reaction",
          terminal.find("Reaction at pinned point 0 (0 1) (N):") !=
            std::string::npos);
    const std::string json = text_of(folder + "/summary.json");
    check("summary.json lists the pinned point's reaction",
          json.find("\"pinned point 0\"") != std::string::npos);
  }

  void
  areas_per_interface()
  {
    const std::string folder = work_folder("areas");
    const std::string text =
      pulled_plies_text("0/0/0",
                        "  set Region = plies\n  set Plies = 1, 2\n",
                        "crack opening");
    const std::string terminal = run(text, folder);
    std::smatch       match;
    const bool        listed = std::regex_search(
      terminal,
      match,
      std::regex("  interface ply 1 / ply 2: delaminated ([0-9.e+-]+) mm\\^2"));
    check("the summary lists interface ply 1 / ply 2", listed);
    check("the summary lists no other interface",
          terminal.find("  interface ply 0 / ply 1") == std::string::npos);
    if (listed)
      check_relative("delaminated area of ply 1 / ply 2 (mm^2)",
                     std::stod(match[1]),
                     1.,
                     1e-9);
    check_relative("the run's delaminated area (mm^2)",
                   last_value(folder, "delaminated_area_mm2"),
                   1.,
                   1e-9);
    const std::string json = text_of(folder + "/summary.json");
    check("summary.json has the interface ply 1 / ply 2",
          json.find("\"ply 1 / ply 2\"") != std::string::npos);
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  off_axis_strip();
  pinned_de_corner();
  areas_per_interface();
  return failures() > 0 ? 1 : 0;
}
