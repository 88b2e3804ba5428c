#ifndef plyfrac_tests_hex_blocks_h
#define plyfrac_tests_hex_blocks_h

// Independently meshed 3-D boxes written as one Gmsh 2.2 file: the boxes
// share no nodes, even where they touch.

#include <array>
#include <fstream>
#include <sstream>
#include <vector>

#include "tests.h"

namespace plyfrac_tests
{
  /// The box [x0, x1] of n[0] x n[1] x n[2] hexahedra; layer k along z in
  /// physical group layer_tags[k]; its sides x0, x1, y0, y1, z0, z1 in the
  /// groups side_tags (0 = no group).
  struct HexBlock
  {
    std::array<double, 3>       x0, x1;
    std::array<unsigned int, 3> n;
    std::vector<unsigned int>   layer_tags;
    std::array<unsigned int, 6> side_tags;
  };

  /// Write the boxes (rank 0; all ranks wait for it).
  inline void
  write_hex_mesh(const std::string           &file_name,
                 const std::vector<HexBlock> &blocks)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::ostringstream nodes, elements;
        unsigned int       n_nodes = 0, n_elements = 0;
        for (const HexBlock &b : blocks)
          {
            const unsigned int first = n_nodes + 1;
            const auto         node =
              [&](unsigned int i, unsigned int j, unsigned int k) {
                return first + i + (b.n[0] + 1) * (j + (b.n[1] + 1) * k);
              };
            for (unsigned int k = 0; k <= b.n[2]; ++k)
              for (unsigned int j = 0; j <= b.n[1]; ++j)
                for (unsigned int i = 0; i <= b.n[0]; ++i)
                  {
                    const unsigned int index[3] = {i, j, k};
                    nodes << ++n_nodes;
                    for (unsigned int d = 0; d < 3; ++d)
                      nodes
                        << ' ' << std::setprecision(17)
                        << b.x0[d] + (b.x1[d] - b.x0[d]) * index[d] / b.n[d];
                    nodes << "\n";
                  }
            for (unsigned int k = 0; k < b.n[2]; ++k)
              for (unsigned int j = 0; j < b.n[1]; ++j)
                for (unsigned int i = 0; i < b.n[0]; ++i)
                  elements << ++n_elements << " 5 2 " << b.layer_tags[k] << ' '
                           << b.layer_tags[k] << ' ' << node(i, j, k) << ' '
                           << node(i + 1, j, k) << ' ' << node(i + 1, j + 1, k)
                           << ' ' << node(i, j + 1, k) << ' '
                           << node(i, j, k + 1) << ' ' << node(i + 1, j, k + 1)
                           << ' ' << node(i + 1, j + 1, k + 1) << ' '
                           << node(i, j + 1, k + 1) << "\n";
            // Boundary quads of side s: the two in-plane axes a, c.
            for (unsigned int s = 0; s < 6; ++s)
              {
                const unsigned int tag = b.side_tags[s];
                if (tag == 0)
                  continue;
                const unsigned int axis = s / 2, a = (axis + 1) % 3,
                                   c     = (axis + 2) % 3;
                const unsigned int level = (s % 2 == 0) ? 0 : b.n[axis];
                for (unsigned int q = 0; q < b.n[c]; ++q)
                  for (unsigned int p = 0; p < b.n[a]; ++p)
                    {
                      const auto at = [&](unsigned int dp, unsigned int dq) {
                        unsigned int index[3];
                        index[axis] = level;
                        index[a]    = p + dp;
                        index[c]    = q + dq;
                        return node(index[0], index[1], index[2]);
                      };
                      elements << ++n_elements << " 3 2 " << tag << ' ' << tag
                               << ' ' << at(0, 0) << ' ' << at(1, 0) << ' '
                               << at(1, 1) << ' ' << at(0, 1) << "\n";
                    }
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
} // namespace plyfrac_tests

#endif
