// Issue 4, items 6 and 10: DE faces opened by the crack direction.
// A 10 x 10 x 0.5 mm T300/1034-C ply (Hoffman with softening, Yc = Zc =
// 268 MPa), 17 x 17 x 1 Q1 DG hexahedra written as a Gmsh file, the whole
// ply DE; its centre cell is a second "ply" of the same angle with half the
// transverse and shear strengths (the flaw the crack starts from; its faces
// to the ply are interlaminar, brittle law). Rollers at x = 0 and z = 0,
// u_x at x = 10 mm grows at 250 mm/s to 0.1125 mm (explicit, density 100
// times the real one so that 4.5e-4 s is quasi-static: about 1800 steps).
//  - 90 degree ply (fibres along y, the mesh aligned with them): every
//    opened face has its normal along x (the in-plane transverse
//    direction, to 1e-6 in the cosine), and they form one straight crack
//    along the fibres: one column of faces holds at least 15 of the 17
//    rows.
//  - 45 degree ply (fibres at 45 degrees to the mesh): the cracks are
//    tracked (Crack tracking, the default): each grows as a plane along
//    the fibres from the cell that starts it, and opens the faces between
//    the cells on either side of it, so the opened faces zig-zag (normals
//    x and y only, in numbers within 20 %) and their principal axis lies
//    within 10 degrees of the fibres (issue 4, item 10).
//  - No opened face carries tension (normal traction <= 0).
//  - Energy: the internal work at the end is at least the energy the ply
//    material and the interfaces dissipated (what is left is stored; it
//    was 3 mJ short with the explicit face flux before, doc/user_guide.md).
// PLYFRAC_FIGURE_DATA=1 writes the opened faces for the doc's figure.
#include <set>

#include "../crack_plate.h"

using namespace plyfrac_tests;

namespace
{
  struct OpenedFace
  {
    dealii::Point<3>     center;
    dealii::Tensor<1, 3> normal;
    double               area = 0.;
  };

  /// Run the specimen; its opened crack faces (area-weighted centres).
  std::vector<OpenedFace>
  run(const std::string &angle, double &max_tension, double &stored)
  {
    solver::SolidModel<3> model(model_from_text<3>(plate_text(angle)),
                                MPI_COMM_WORLD);
    model.setup();
    Recorder<3> recorder(false);
    solver::run_explicit(model, recorder);
    // Internal work less the dissipated energy: what the faces and cells
    // store at the end, never negative.
    stored = recorder.reports.back().internal_energy -
             recorder.reports.back().dissipated_energy;

    std::map<std::pair<unsigned int, unsigned int>, OpenedFace> faces;
    max_tension = -1e300;
    for (const auto &p : model.interface_points())
      if (p.crack)
        {
          OpenedFace &f = faces[{p.cell, p.face}];
          for (unsigned int d = 0; d < 3; ++d)
            f.center[d] += p.area * p.location[d];
          f.normal = p.normal;
          f.area += p.area;
          max_tension = std::max(max_tension, p.state.traction[0]);
        }
    std::vector<OpenedFace> result;
    for (auto &f : faces)
      {
        f.second.center /= f.second.area;
        result.push_back(f.second);
      }
    return result;
  }

  /// Angle (degrees, 0..180) of the principal axis of the area-weighted
  /// face centres in the x-y plane.
  double
  principal_angle(const std::vector<OpenedFace> &faces)
  {
    double a = 0., mx = 0., my = 0.;
    for (const auto &f : faces)
      {
        a += f.area;
        mx += f.area * f.center[0];
        my += f.area * f.center[1];
      }
    mx /= a;
    my /= a;
    double sxx = 0., syy = 0., sxy = 0.;
    for (const auto &f : faces)
      {
        const double dx = f.center[0] - mx, dy = f.center[1] - my;
        sxx += f.area * dx * dx;
        syy += f.area * dy * dy;
        sxy += f.area * dx * dy;
      }
    double angle = 0.5 * std::atan2(2. * sxy, sxx - syy) * 180. / M_PI;
    return angle < 0. ? angle + 180. : angle;
  }
  /**
   * With PLYFRAC_FIGURE_DATA set: the opened faces of the ply at @p angle
   * as gnuplot line segments in seg<angle>.dat (x, y in mm; the data of
   * doc/figures/crack_faces.gp).
   */
  void
  write_segments(const std::vector<OpenedFace> &faces, const std::string &angle)
  {
    if (std::getenv("PLYFRAC_FIGURE_DATA") == nullptr)
      return;
    const double  h = 0.5 * 10. / n_cells;
    std::ofstream out("seg" + angle + ".dat");
    for (const auto &f : faces)
      {
        const bool   normal_x = std::abs(f.normal[0]) > 0.5;
        const double dx = normal_x ? 0. : h, dy = normal_x ? h : 0.;
        out << f.center[0] - dx << ' ' << f.center[1] - dy << '\n'
            << f.center[0] + dx << ' ' << f.center[1] + dy << "\n\n";
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::setprecision(4);
  write_plate_mesh("plate.msh");

  double max_tension = 0., stored = 0.;
  {
    const auto faces = run("90", max_tension, stored);
    write_segments(faces, "90");
    // Opened faces per column x (to 1e-6 mm) with their rows.
    std::map<long, std::set<long>> columns;
    unsigned int                   along = 0;
    for (const auto &f : faces)
      {
        along += (std::abs(f.normal[0]) >= 1. - 1e-6);
        columns[std::lround(f.center[0] * 1e6)].insert(
          std::lround(f.center[1] * n_cells / 10. - 0.5));
      }
    std::size_t longest = 0;
    for (const auto &c : columns)
      longest = std::max(longest, c.second.size());
    std::cout << "# 90 degree ply: " << faces.size() << " faces opened"
              << std::endl;
    check("90 degree ply: every opened face has its normal across the "
          "fibres (x)",
          faces.size() > 0 && along == faces.size());
    check_range("90 degree ply: rows (of 17) of the longest straight crack",
                longest,
                15,
                17,
                2);
    check("90 degree ply: no opened face carries tension", max_tension <= 0.);
    check_range("90 degree ply: internal work less dissipated energy at the "
                "end (mJ; stored, >= 0)",
                stored,
                0.,
                1e300,
                2);
  }
  {
    const auto faces = run("45", max_tension, stored);
    write_segments(faces, "45");
    unsigned int normal_x = 0, normal_y = 0;
    for (const auto &f : faces)
      {
        normal_x += (std::abs(f.normal[0]) >= 1. - 1e-6);
        normal_y += (std::abs(f.normal[1]) >= 1. - 1e-6);
      }
    std::cout << "# 45 degree ply: " << faces.size() << " faces opened, "
              << normal_x << " with normal x, " << normal_y
              << " with normal y; principal axis of their centres at "
              << std::setprecision(2) << principal_angle(faces)
              << " degrees (fibres at 45)" << std::setprecision(4) << std::endl;
    // A staircase along 45 degrees has as many faces of each normal, less
    // those at the plate's edges, where a cell has no neighbour to open.
    check("45 degree ply: the opened faces zig-zag (only normals x and y, "
          "their numbers within 20 % of each other)",
          normal_x > 0 && normal_y > 0 && normal_x + normal_y == faces.size() &&
            std::abs(double(normal_x) - double(normal_y)) <=
              0.2 * std::max(normal_x, normal_y));
    check_range("45 degree ply: principal axis of the opened faces (degrees; "
                "the fibres at 45, issue 4 asks for 10)",
                principal_angle(faces),
                35.,
                55.,
                2);
    check("45 degree ply: no opened face carries tension", max_tension <= 0.);
    check_range("45 degree ply: internal work less dissipated energy at the "
                "end (mJ; stored, >= 0)",
                stored,
                0.,
                1e300,
                2);
  }
  return failures();
}
