#ifndef plyfrac_tests_contact_blocks_h
#define plyfrac_tests_contact_blocks_h

// Independently meshed 2-D rectangular blocks written as one Gmsh 2.2 file
// (the contact tests): the blocks share no nodes, even where they touch.
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

#include "tests.h"

namespace plyfrac_tests
{
  /// A structured block of nx x ny quadrilaterals: the node (i, j) lies at
  /// position(i / nx, j / ny); row j of cells in physical group
  /// row_tags[j]; its sides (s = 0, s = 1, t = 0, t = 1) in the groups left,
  /// right, bottom, top (0 = no group).
  struct GridBlock
  {
    unsigned int                                    nx, ny;
    std::function<dealii::Point<2>(double, double)> position;
    std::vector<unsigned int>                       row_tags;
    unsigned int                                    left, right, bottom, top;
  };

  /// A rectangle [x0, x0 + lx] x [y0, y0 + ly] of nx x ny quadrilaterals in
  /// physical group `tag`; its sides in the groups left, right, bottom, top
  /// (0 = no group).
  struct Block
  {
    double       x0, y0, lx, ly;
    unsigned int nx, ny;
    unsigned int tag;
    unsigned int left, right, bottom, top;
  };

  /// Write independently meshed blocks as one Gmsh 2.2 file (rank 0; all
  /// ranks wait for it).
  inline void
  write_grid_mesh(const std::string            &file_name,
                  const std::vector<GridBlock> &blocks)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::ostringstream nodes, elements;
        unsigned int       n_nodes = 0, n_elements = 0;
        for (const GridBlock &b : blocks)
          {
            const unsigned int first = n_nodes + 1;
            const auto         node  = [&](unsigned int i, unsigned int j) {
              return first + i + (b.nx + 1) * j;
            };
            for (unsigned int j = 0; j <= b.ny; ++j)
              for (unsigned int i = 0; i <= b.nx; ++i)
                {
                  const dealii::Point<2> x =
                    b.position(double(i) / b.nx, double(j) / b.ny);
                  nodes << ++n_nodes << ' ' << std::setprecision(17) << x[0]
                        << ' ' << x[1] << " 0\n";
                }
            for (unsigned int j = 0; j < b.ny; ++j)
              for (unsigned int i = 0; i < b.nx; ++i)
                elements << ++n_elements << " 3 2 " << b.row_tags[j] << ' '
                         << b.row_tags[j] << ' ' << node(i, j) << ' '
                         << node(i + 1, j) << ' ' << node(i + 1, j + 1) << ' '
                         << node(i, j + 1) << "\n";
            const auto line =
              [&](unsigned int tag, unsigned int a, unsigned int c) {
                if (tag > 0)
                  elements << ++n_elements << " 1 2 " << tag << ' ' << tag
                           << ' ' << a << ' ' << c << "\n";
              };
            for (unsigned int j = 0; j < b.ny; ++j)
              {
                line(b.left, node(0, j), node(0, j + 1));
                line(b.right, node(b.nx, j), node(b.nx, j + 1));
              }
            for (unsigned int i = 0; i < b.nx; ++i)
              {
                line(b.bottom, node(i, 0), node(i + 1, 0));
                line(b.top, node(i, b.ny), node(i + 1, b.ny));
              }
          }
        std::ofstream out(file_name);
        out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n"
            << n_nodes << "\n"
            << nodes.str() << "$EndNodes\n$Elements\n"
            << n_elements << "\n"
            << elements.str() << "$EndElements\n";
      }
    MPI_Barrier(MPI_COMM_WORLD);
  }

  inline void
  write_blocks_mesh(const std::string        &file_name,
                    const std::vector<Block> &blocks)
  {
    std::vector<GridBlock> grids;
    for (const Block &b : blocks)
      grids.push_back({b.nx,
                       b.ny,
                       [b](double s, double t) {
                         return dealii::Point<2>(b.x0 + b.lx * s,
                                                 b.y0 + b.ly * t);
                       },
                       std::vector<unsigned int>(b.ny, b.tag),
                       b.left,
                       b.right,
                       b.bottom,
                       b.top});
    write_grid_mesh(file_name, grids);
  }

  /// An isotropic material section "steel" (E = 200 GPa, nu = 0,
  /// rho = 7.85e-9 t/mm^3) for the contact tests.
  inline std::string
  steel_material_text()
  {
    return "subsection Materials\n  set Names = steel\n"
           "  subsection steel\n    set E11 = 200000\n    set E22 = 200000\n"
           "    set E33 = 200000\n    set G12 = 100000\n    set G13 = 100000\n"
           "    set G23 = 100000\n    set nu12 = 0\n    set nu13 = 0\n"
           "    set nu23 = 0\n    set Density = 7.85e-9\n  end\nend\n";
  }
} // namespace plyfrac_tests

#endif
