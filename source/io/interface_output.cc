#include <plyfrac/io/interface_output.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <stdexcept>

namespace plyfrac
{
  namespace io
  {
    using namespace dealii;

    namespace
    {
      /// The cell fields of a face file: (VTK type, name).
      const std::array<std::pair<const char *, const char *>, 8>
        interface_fields = {{{"Int32", "interface_type"},
                             {"Float64", "damage"},
                             {"Int32", "status"},
                             {"Int32", "open"},
                             {"Float64", "normal_gap_mm"},
                             {"Float64", "slip_mm"},
                             {"Float64", "normal_traction_MPa"},
                             {"Int32", "rank"}}};

      /// Vertices of a face in VTK order: deal.II's 0, 1 (2-D); 0, 1, 3, 2
      /// (3-D quadrilateral).
      template <int dim>
      std::vector<unsigned int>
      vtk_vertex_order()
      {
        if (dim == 2)
          return {0, 1};
        return {0, 1, 3, 2};
      }
    } // namespace



    template <int dim>
    std::vector<InterfaceFace<dim>>
    collect_interface_faces(
      const Triangulation<dim> &triangulation,
      const std::vector<typename solver::SolidModel<dim>::InterfacePoint>
        &points)
    {
      // Points of one face, by (canonical cell, face number).
      std::map<
        std::pair<unsigned int, unsigned int>,
        std::vector<const typename solver::SolidModel<dim>::InterfacePoint *>>
        by_face;
      for (const auto &p : points)
        by_face[{p.cell, p.face}].push_back(&p);
      if (by_face.empty())
        return {};

      // Active cell index -> cell (ghost and artificial cells included:
      // their indices are valid too).
      std::vector<typename Triangulation<dim>::active_cell_iterator> cells(
        triangulation.n_active_cells());
      std::vector<bool> known(triangulation.n_active_cells(), false);
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          cells[cell->active_cell_index()] = cell;
          known[cell->active_cell_index()] = true;
        }

      std::vector<InterfaceFace<dim>> faces;
      faces.reserve(by_face.size());
      for (const auto &entry : by_face)
        {
          const unsigned int cell_index = entry.first.first;
          if (cell_index >= cells.size() || !known[cell_index])
            throw std::logic_error(
              "collect_interface_faces: interface point of an unknown cell "
              "(active cell index " +
              std::to_string(cell_index) + ")");
          const auto &cell = cells[cell_index];

          InterfaceFace<dim> f;
          f.cell = cell_index;
          f.face = entry.first.second;
          f.type = entry.second.front()->crack ? InterfaceType::intra_ply
                                               : InterfaceType::interlaminar;
          for (const unsigned int v : vtk_vertex_order<dim>())
            f.vertices.push_back(cell->face(f.face)->vertex(v));

          double total = 0.;
          for (const auto *p : entry.second)
            {
              const auto  &s = p->state;
              const double a = p->area;
              total += a;
              f.damage += a * s.damage;
              f.normal_gap += a * s.jump[0];
              f.slip += a * std::hypot(s.jump[1], s.jump[2]);
              f.normal_traction += a * s.traction[0];
              f.status =
                std::max(f.status, static_cast<unsigned int>(s.status));
              if (s.failed() && s.contact == interface::ContactStatus::open)
                f.open = 1;
            }
          f.area = total;
          if (total > 0.)
            {
              f.damage /= total;
              f.normal_gap /= total;
              f.slip /= total;
              f.normal_traction /= total;
            }
          faces.push_back(std::move(f));
        }
      return faces;
    }



    template <int dim>
    void
    write_interface_vtu(const std::vector<InterfaceFace<dim>> &faces,
                        const unsigned int                     rank,
                        std::ostream                          &out)
    {
      const unsigned int n_vertices = (dim == 2 ? 2 : 4);
      const unsigned int vtk_type   = (dim == 2 ? 3 : 9); // LINE, QUAD
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n"
          << "<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << n_vertices * faces.size()
          << "\" NumberOfCells=\"" << faces.size() << "\">\n";
      out << std::setprecision(12);

      out << "<Points>\n<DataArray type=\"Float64\" Name=\"Points\" "
             "NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto &f : faces)
        for (const auto &v : f.vertices)
          {
            for (unsigned int d = 0; d < 3; ++d)
              out << (d < dim ? v[d] : 0.) << (d < 2 ? ' ' : '\n');
          }
      out << "</DataArray>\n</Points>\n";

      out << "<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" "
             "format=\"ascii\">\n";
      for (unsigned int i = 0; i < faces.size(); ++i)
        for (unsigned int v = 0; v < n_vertices; ++v)
          out << n_vertices * i + v << (v + 1 < n_vertices ? ' ' : '\n');
      out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" "
             "format=\"ascii\">\n";
      for (unsigned int i = 0; i < faces.size(); ++i)
        out << n_vertices * (i + 1) << '\n';
      out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
             "format=\"ascii\">\n";
      for (unsigned int i = 0; i < faces.size(); ++i)
        out << vtk_type << '\n';
      out << "</DataArray>\n</Cells>\n";

      out << "<CellData Scalars=\"damage\">\n";
      for (unsigned int k = 0; k < interface_fields.size(); ++k)
        {
          out << "<DataArray type=\"" << interface_fields[k].first
              << "\" Name=\"" << interface_fields[k].second
              << "\" format=\"ascii\">\n";
          for (const auto &f : faces)
            {
              switch (k)
                {
                  case 0:
                    out << static_cast<int>(f.type);
                    break;
                  case 1:
                    out << f.damage;
                    break;
                  case 2:
                    out << f.status;
                    break;
                  case 3:
                    out << f.open;
                    break;
                  case 4:
                    out << f.normal_gap;
                    break;
                  case 5:
                    out << f.slip;
                    break;
                  case 6:
                    out << f.normal_traction;
                    break;
                  default:
                    out << rank;
                }
              out << '\n';
            }
          out << "</DataArray>\n";
        }
      out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    }



    template <int dim>
    InterfaceOutput<dim>::InterfaceOutput(const std::string &directory,
                                          const std::string &base_name,
                                          MPI_Comm           comm)
        : directory(directory)
        , base_name(base_name)
        , comm(comm)
    {}



    template <int dim>
    std::string
    InterfaceOutput<dim>::piece_name(const unsigned int counter,
                                     const unsigned int rank) const
    {
      // Rank digits as in the field files (write_vtu_with_pvtu_record()).
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      return base_name + "_interfaces_" + Utilities::int_to_string(counter, 4) +
             "." +
             Utilities::int_to_string(rank,
                                      Utilities::needed_digits(n_ranks - 1)) +
             ".vtu";
    }



    template <int dim>
    std::string
    InterfaceOutput<dim>::pvd_name() const
    {
      return base_name + "_interfaces.pvd";
    }



    template <int dim>
    std::string
    InterfaceOutput<dim>::write(
      const Triangulation<dim> &triangulation,
      const std::vector<typename solver::SolidModel<dim>::InterfacePoint>
                        &points,
      const double       time,
      const unsigned int counter)
    {
      const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      const std::string  prefix  = directory.empty() ? "" : directory + "/";

      {
        const std::string name = prefix + piece_name(counter, rank);
        std::ofstream     vtu(name);
        if (!vtu)
          throw std::runtime_error("Cannot write the interface output file " +
                                   name);
        write_interface_vtu<dim>(
          collect_interface_faces<dim>(triangulation, points), rank, vtu);
      }

      const std::string pvtu_name = base_name + "_interfaces_" +
                                    Utilities::int_to_string(counter, 4) +
                                    ".pvtu";
      pvd_records.emplace_back(time, pvtu_name);
      if (rank == 0)
        {
          std::ofstream pvtu(prefix + pvtu_name);
          pvtu << "<?xml version=\"1.0\"?>\n"
               << "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" "
                  "byte_order=\"LittleEndian\">\n"
               << "<PUnstructuredGrid GhostLevel=\"0\">\n"
               << "<PPoints>\n<PDataArray type=\"Float64\" Name=\"Points\" "
                  "NumberOfComponents=\"3\"/>\n</PPoints>\n"
               << "<PCellData Scalars=\"damage\">\n";
          for (const auto &field : interface_fields)
            pvtu << "<PDataArray type=\"" << field.first << "\" Name=\""
                 << field.second << "\"/>\n";
          pvtu << "</PCellData>\n";
          for (unsigned int r = 0; r < n_ranks; ++r)
            pvtu << "<Piece Source=\"" << piece_name(counter, r) << "\"/>\n";
          pvtu << "</PUnstructuredGrid>\n</VTKFile>\n";

          std::ofstream pvd(prefix + pvd_name());
          DataOutBase::write_pvd_record(pvd, pvd_records);
        }
      return pvtu_name;
    }



    template <int dim>
    std::string
    InterfaceOutput<dim>::write(const solver::SolidModel<dim> &model,
                                const double                   time,
                                const unsigned int             counter)
    {
      return write(model.triangulation,
                   model.interface_points(),
                   time,
                   counter);
    }



    template struct InterfaceFace<2>;
    template struct InterfaceFace<3>;
    template std::vector<InterfaceFace<2>>
    collect_interface_faces<2>(
      const Triangulation<2> &,
      const std::vector<solver::SolidModel<2>::InterfacePoint> &);
    template std::vector<InterfaceFace<3>>
    collect_interface_faces<3>(
      const Triangulation<3> &,
      const std::vector<solver::SolidModel<3>::InterfacePoint> &);
    template void
    write_interface_vtu<2>(const std::vector<InterfaceFace<2>> &,
                           const unsigned int,
                           std::ostream &);
    template void
    write_interface_vtu<3>(const std::vector<InterfaceFace<3>> &,
                           const unsigned int,
                           std::ostream &);
    template class InterfaceOutput<2>;
    template class InterfaceOutput<3>;
  } // namespace io
} // namespace plyfrac
