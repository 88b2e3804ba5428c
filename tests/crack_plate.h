#ifndef plyfrac_tests_crack_plate_h
#define plyfrac_tests_crack_plate_h

// The flawed single-ply plate of application/crack_faces and
// mpi/crack_faces: 10 x 10 x 0.5 mm, 17 x 17 x 1 Q1 DG hexahedra written
// as a Gmsh file, the whole ply DE with crack faces opening, its centre
// cell a weaker "ply" of the same angle (brittle interlaminar law around
// it), rollers at x = 0 and z = 0, u_x at x = 10 mm growing at 250 mm/s to
// 0.1125 mm at 4.5e-4 s (explicit, density 100 times the real one).
#include <fstream>
#include <sstream>

#include "tests.h"

namespace plyfrac_tests
{
  constexpr unsigned int n_cells = 17; // along x and y; odd: a centre cell

  /**
   * A 10 x 10 x 0.5 mm plate of 17 x 17 x 1 hexahedra as a Gmsh 2.2 file:
   * the centre cell in physical group 2 (the weak ply), the others in 1;
   * boundary faces x = 0, x = 10, y = 0, y = 10, z = 0, z = 0.5 in the
   * groups 10 .. 15.
   */
  inline void
  write_plate_mesh(const std::string &file_name)
  {
    // One rank writes, all read.
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        const unsigned int n = n_cells + 1;
        const double       h = 10. / n_cells;
        const auto node = [&](unsigned int i, unsigned int j, unsigned int k) {
          return 1 + i + n * (j + n * k);
        };
        std::ofstream out(file_name);
        out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n"
            << 2 * n * n << "\n";
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int j = 0; j < n; ++j)
            for (unsigned int i = 0; i < n; ++i)
              out << node(i, j, k) << ' ' << i * h << ' ' << j * h << ' '
                  << 0.5 * k << "\n";
        std::ostringstream elements;
        unsigned int       count = 0;
        const auto         quad  = [&](unsigned int tag,
                              unsigned int a,
                              unsigned int b,
                              unsigned int c,
                              unsigned int d) {
          elements << ++count << " 3 2 " << tag << ' ' << tag << ' ' << a << ' '
                   << b << ' ' << c << ' ' << d << "\n";
        };
        for (unsigned int j = 0; j < n_cells; ++j)
          for (unsigned int i = 0; i < n_cells; ++i)
            {
              const unsigned int tag =
                (i == n_cells / 2 && j == n_cells / 2) ? 2 : 1;
              elements << ++count << " 5 2 " << tag << ' ' << tag;
              for (unsigned int k = 0; k < 2; ++k)
                elements << ' ' << node(i, j, k) << ' ' << node(i + 1, j, k)
                         << ' ' << node(i + 1, j + 1, k) << ' '
                         << node(i, j + 1, k);
              elements << "\n";
              quad(14,
                   node(i, j, 0),
                   node(i + 1, j, 0),
                   node(i + 1, j + 1, 0),
                   node(i, j + 1, 0));
              quad(15,
                   node(i, j, 1),
                   node(i + 1, j, 1),
                   node(i + 1, j + 1, 1),
                   node(i, j + 1, 1));
            }
        for (unsigned int m = 0; m < n_cells; ++m)
          {
            quad(10,
                 node(0, m, 0),
                 node(0, m + 1, 0),
                 node(0, m + 1, 1),
                 node(0, m, 1));
            quad(11,
                 node(n_cells, m, 0),
                 node(n_cells, m + 1, 0),
                 node(n_cells, m + 1, 1),
                 node(n_cells, m, 1));
            quad(12,
                 node(m, 0, 0),
                 node(m + 1, 0, 0),
                 node(m + 1, 0, 1),
                 node(m, 0, 1));
            quad(13,
                 node(m, n_cells, 0),
                 node(m + 1, n_cells, 0),
                 node(m + 1, n_cells, 1),
                 node(m, n_cells, 1));
          }
        out << "$EndNodes\n$Elements\n"
            << count << "\n"
            << elements.str() << "$EndElements\n";
      }
    MPI_Barrier(MPI_COMM_WORLD);
  }

  inline std::string
  plate_text(const std::string &angle)
  {
    return "set Dimension = 3\n"
           "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = " +
           angle + "/" + angle +
           "\n  set Ply thicknesses = 0.5\n"
           "  set Ply materials = T300-1034C, weak\n"
           "  subsection Gmsh\n    set Mesh file = plate.msh\n"
           "    set Ply physical groups = 1, 2\n  end\nend\n"
           "subsection Materials\n  set Names = T300-1034C, weak\n"
           "  subsection T300-1034C\n"
           "    set Model = Hoffman\n    set Softening model = seed\n    set Density = 1.5e-7\n"
           "    subsection Strengths\n      set Yc = 268\n"
           "      set Zc = 268\n    end\n  end\n"
           "  subsection weak\n"
           "    set Model = Hoffman\n    set Softening model = seed\n    set Density = 1.5e-7\n"
           "    subsection Strengths\n      set Yt = 33\n      set Zt = 33\n"
           "      set Yc = 268\n      set Zc = 268\n      set S12 = 67\n"
           "      set S23 = 67\n      set S31 = 67\n    end\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  set Open faces of cracked cells = true\n"
           "  subsection Interlaminar\n    set Law = brittle\n  end\nend\n"
           "subsection Boundary conditions\n"
           "  set Symmetry = 10:x, 14:z\n"
           "  set Pinned points = 0, 0, 0 : y\n"
           "  set Prescribed displacement = 11:x:250:t\n"
           "end\n"
           "subsection Solver\n  set Type = explicit\n"
           "  set End time = 4.5e-4\n"
           "  subsection Explicit\n    set Rayleigh alpha = 2000\n  end\n"
           "end\n";
  }


  /// Run @p model (of plate_text()) explicitly; its peak grip force (N).
  inline double
  run_plate(solver::SolidModel<3> &model)
  {
    model.setup();
    Recorder<3> recorder(true);
    solver::run_explicit(model, recorder);
    double peak = 0.;
    for (const auto &r : recorder.reports)
      peak = std::max(peak, std::abs(r.reactions.at(11)[0]));
    return peak;
  }
} // namespace plyfrac_tests

#endif
