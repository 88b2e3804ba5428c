#ifndef plyfrac_tests_band_mesh_h
#define plyfrac_tests_band_mesh_h

// A structured quad (2-D) or hex (3-D) box mesh with a physical group per
// cell, written as a Gmsh 2.2 file (application/crack_bands): the cell tag
// comes from a function of the cell's indices, so that a column, a row or
// any set of cells (a crack band, a weak seed) can be a ply of its own.

#include <array>
#include <fstream>
#include <functional>
#include <sstream>
#include <utility>
#include <vector>

#include "tests.h"

namespace plyfrac_tests
{
  /**
   * The box spanned by the node coordinates x, y (and z in 3-D; empty in
   * 2-D), cells between consecutive coordinates. Cell (i, j, k) is in the
   * physical group tag(i, j, k) (k = 0 in 2-D); the sides x = x.front(),
   * x.back(), y = y.front(), y.back(), z = z.front(), z.back() are in the
   * physical groups side_tags (0 = no group; the z entries unused in 2-D).
   */
  struct BoxMesh
  {
    std::vector<double> x, y, z;
    std::function<unsigned int(unsigned int, unsigned int, unsigned int)> tag;
    std::array<unsigned int, 6> side_tags;
  };

  /// Node coordinates of consecutive segments (length, cells), from @p x0.
  inline std::vector<double>
  axis_nodes(const std::vector<std::pair<double, unsigned int>> &segments,
             const double                                        x0 = 0.)
  {
    std::vector<double> x(1, x0);
    for (const auto &s : segments)
      {
        const double start = x.back();
        for (unsigned int i = 1; i <= s.second; ++i)
          x.push_back(start + s.first * i / s.second);
      }
    return x;
  }

  /// Write @p mesh as a Gmsh 2.2 file of dimension @p dim (rank 0; all
  /// ranks wait for it).
  inline void
  write_box_mesh(const std::string &file_name,
                 const BoxMesh     &mesh,
                 const unsigned int dim)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        const std::vector<double> z =
          (dim == 2 ? std::vector<double>(1, 0.) : mesh.z);
        const std::array<unsigned int, 3> n = {
          {static_cast<unsigned int>(mesh.x.size() - 1),
           static_cast<unsigned int>(mesh.y.size() - 1),
           static_cast<unsigned int>(z.size() - 1)}};
        const auto node = [&](unsigned int i, unsigned int j, unsigned int k) {
          return 1 + i + (n[0] + 1) * (j + (n[1] + 1) * k);
        };
        std::ostringstream nodes, elements;
        unsigned int       n_nodes = 0, n_elements = 0;
        for (unsigned int k = 0; k < z.size(); ++k)
          for (unsigned int j = 0; j <= n[1]; ++j)
            for (unsigned int i = 0; i <= n[0]; ++i)
              {
                nodes << ++n_nodes << ' ' << std::setprecision(17) << mesh.x[i]
                      << ' ' << mesh.y[j] << ' ' << z[k] << "\n";
              }
        const unsigned int nz = (dim == 2 ? 1 : n[2]);
        for (unsigned int k = 0; k < nz; ++k)
          for (unsigned int j = 0; j < n[1]; ++j)
            for (unsigned int i = 0; i < n[0]; ++i)
              {
                const unsigned int tag = mesh.tag(i, j, k);
                elements << ++n_elements << (dim == 2 ? " 3 2 " : " 5 2 ")
                         << tag << ' ' << tag << ' ' << node(i, j, k) << ' '
                         << node(i + 1, j, k) << ' ' << node(i + 1, j + 1, k)
                         << ' ' << node(i, j + 1, k);
                if (dim == 3)
                  elements << ' ' << node(i, j, k + 1) << ' '
                           << node(i + 1, j, k + 1) << ' '
                           << node(i + 1, j + 1, k + 1) << ' '
                           << node(i, j + 1, k + 1);
                elements << "\n";
              }
        // Boundary lines (2-D) or quads (3-D) of side s: normal axis s / 2,
        // the in-plane axes a and c.
        for (unsigned int s = 0; s < 2 * dim; ++s)
          {
            const unsigned int tag = mesh.side_tags[s];
            if (tag == 0)
              continue;
            const unsigned int axis = s / 2, a = (axis + 1) % dim,
                               c     = (axis + 2) % dim;
            const unsigned int level = (s % 2 == 0) ? 0 : n[axis];
            const unsigned int nc    = (dim == 2 ? 1 : n[c]);
            for (unsigned int q = 0; q < nc; ++q)
              for (unsigned int p = 0; p < n[a]; ++p)
                {
                  const auto at = [&](unsigned int dp, unsigned int dq) {
                    unsigned int index[3] = {0, 0, 0};
                    index[axis]           = level;
                    index[a]              = p + dp;
                    if (dim == 3)
                      index[c] = q + dq;
                    return node(index[0], index[1], index[2]);
                  };
                  if (dim == 2)
                    elements << ++n_elements << " 1 2 " << tag << ' ' << tag
                             << ' ' << at(0, 0) << ' ' << at(1, 0) << "\n";
                  else
                    elements << ++n_elements << " 3 2 " << tag << ' ' << tag
                             << ' ' << at(0, 0) << ' ' << at(1, 0) << ' '
                             << at(1, 1) << ' ' << at(0, 1) << "\n";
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
