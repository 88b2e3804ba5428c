#include <plyfrac/base/input_error.h>
#include <plyfrac/io/model_size.h>

#include <deal.II/base/mpi.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace plyfrac
{
  namespace io
  {
    using namespace dealii;

    namespace
    {
      /**
       * The quadrilaterals (2-D) or hexahedra (3-D), first or second
       * order, of the ASCII Gmsh file @p file (formats 2.2 and 4.x), read
       * from its $Elements section without building anything; -1 if the
       * file cannot tell (binary, damaged: the mesh reader then says why).
       */
      double
      count_gmsh_cells(const std::string &file, const unsigned int dim)
      {
        std::ifstream in(file);
        std::string   line;
        double        version = 0.;
        bool          binary  = false;
        while (std::getline(in, line))
          if (line.rfind("$MeshFormat", 0) == 0)
            {
              int type = 0;
              in >> version >> type;
              binary = type != 0;
            }
          else if (line.rfind("$Elements", 0) == 0)
            break;
        if (!in || binary || version == 0.)
          return -1.;
        // Gmsh element types: 3 quad4, 10 quad9, 16 quad8; 5 hex8,
        // 12 hex27, 17 hex20.
        const auto is_cell = [dim](const int type) {
          return dim == 2 ? (type == 3 || type == 10 || type == 16)
                          : (type == 5 || type == 12 || type == 17);
        };
        double cells = 0.;
        if (version < 4.)
          {
            long n = 0;
            in >> n;
            std::getline(in, line);
            for (long k = 0; k < n && std::getline(in, line); ++k)
              {
                std::istringstream words(line);
                long               id   = 0;
                int                type = 0;
                words >> id >> type;
                cells += is_cell(type) ? 1. : 0.;
              }
            return in ? cells : -1.;
          }
        long blocks = 0, n = 0, lowest = 0, highest = 0;
        in >> blocks >> n >> lowest >> highest;
        std::getline(in, line);
        for (long b = 0; b < blocks; ++b)
          {
            int  entity_dim = 0, entity = 0, type = 0;
            long count = 0;
            in >> entity_dim >> entity >> type >> count;
            std::getline(in, line);
            if (!in)
              return -1.;
            if (is_cell(type))
              cells += count;
            for (long k = 0; k < count && std::getline(in, line); ++k)
              {}
          }
        return in ? cells : -1.;
      }
    } // namespace



    template <int dim>
    ModelSizeEstimate
    estimate_model_size(const solver::ModelParameters<dim> &parameters)
    {
      ModelSizeEstimate estimate;
      const auto       &geometry = parameters.geometry;
      const double refined = std::pow(2., dim * parameters.global_refinements);
      if (geometry.type == geometry::GeometryType::gmsh)
        {
          // The file's cells (Refined plies left out: a lower bound).
          const double cells = count_gmsh_cells(geometry.mesh_file, dim);
          if (cells < 0.)
            return estimate;
          estimate.cells = cells * refined;
        }
      else
        {
          const double along   = geometry.type == geometry::GeometryType::bend
                                   ? geometry.cells_along_arc
                                   : geometry.cells_along_length;
          const double across  = dim == 3 ? geometry.cells_along_width : 1.;
          double       through = 0.;
          for (unsigned int k = 0; k < geometry.laminate.plies.size(); ++k)
            {
              const bool twice = std::find(parameters.refined_plies.begin(),
                                           parameters.refined_plies.end(),
                                           k) != parameters.refined_plies.end();
              through +=
                geometry.laminate.plies[k].cells * (twice ? 1 << dim : 1);
            }
          estimate.cells = along * across * through * refined;
        }
      estimate.known = true;

      // Per cell (8-byte numbers): the kernel's shape gradients and JxW at
      // each point and the DoF indices (BulkPlies::setup_kernel_data), the
      // mesh and DoF handler (about 100 numbers), the history of
      // inelastic points (two states of MaterialState::n_doubles each).
      const double p       = parameters.degree;
      const double n_q     = std::pow(p + 1., dim);
      const double n_shape = std::pow(p + 1., dim);
      double per_cell = n_q * (n_shape * dim + 1.) + 1.5 * n_shape * dim + 100.;
      bool   inelastic = false;
      for (const auto &m : parameters.materials)
        inelastic = inelastic || m.create_model()->inelastic();
      if (inelastic)
        per_cell += 2. * n_q * material::MaterialState::n_doubles;
      estimate.dofs = estimate.cells * std::pow(p, dim) * dim;
      // Vectors: u, v, a, forces, mass, ghosts: about 12 per DoF; a static
      // run's tangent: (2p + 1)^dim nodes of dim DoFs per row, 12 bytes an
      // entry.
      double per_dof = 12.;
      if (parameters.solver.type == solver::SolverType::static_implicit)
        per_dof += std::pow(2. * p + 1., dim) * dim * 1.5;
      estimate.bytes =
        8. * (estimate.cells * per_cell + estimate.dofs * per_dof);
      return estimate;
    }



    namespace
    {
      /// MemAvailable of /proc/meminfo (bytes); without it the physical
      /// memory (sysconf), or 0 if that is unknown too.
      double
      available_memory()
      {
        std::ifstream meminfo("/proc/meminfo");
        std::string   key, unit;
        double        value = 0.;
        while (meminfo >> key >> value >> unit)
          if (key == "MemAvailable:")
            return value * 1024.;
        const long pages = sysconf(_SC_PHYS_PAGES);
        const long size  = sysconf(_SC_PAGE_SIZE);
        return pages > 0 && size > 0 ? double(pages) * double(size) : 0.;
      }
    } // namespace



    void
    check_model_fits(const ModelSizeEstimate &estimate, MPI_Comm comm)
    {
      if (!estimate.known)
        return;
      // The ranks that share this machine share its memory.
      MPI_Comm node;
      MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
      const unsigned int on_node = Utilities::MPI::n_mpi_processes(node);
      MPI_Comm_free(&node);
      const unsigned int n_ranks    = Utilities::MPI::n_mpi_processes(comm);
      const double       need       = estimate.bytes * on_node / n_ranks;
      const double       have       = available_memory();
      const bool         short_here = have > 0. && need > have;
      if (!Utilities::MPI::logical_or(short_here, comm))
        return;
      const double worst = Utilities::MPI::max(short_here ? need : 0., comm);
      const double avail = Utilities::MPI::min(short_here ? have : 1e300, comm);
      std::ostringstream s;
      s << std::setprecision(3) << "the model would have about "
        << estimate.cells << " cells and " << estimate.dofs
        << " DoFs and needs at least " << worst / 1e9
        << " GB on a machine that has " << avail / 1e9 << " GB available ("
        << on_node
        << " rank(s) there): lower Global "
           "refinements or the cell counts of Geometry, or run on more "
           "machines";
      throw InputError("Finite elements", "Global refinements", s.str());
    }



    template ModelSizeEstimate
    estimate_model_size<2>(const solver::ModelParameters<2> &);
    template ModelSizeEstimate
    estimate_model_size<3>(const solver::ModelParameters<3> &);
  } // namespace io
} // namespace plyfrac
