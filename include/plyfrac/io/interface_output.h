#ifndef plyfrac_io_interface_output_h
#define plyfrac_io_interface_output_h

#include <plyfrac/solver/solid_model.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace plyfrac
{
  namespace io
  {
    /**
     * Kind of an interface face, written as the integer cell field
     * `interface_type`. Do not renumber: ParaView state files threshold on
     * these values.
     */
    enum class InterfaceType : int
    {
      /// Between discrete-element cells of two different plies.
      interlaminar = 1,
      /// Between discrete-element cells of one ply: a crack face opened
      /// inside a ply.
      intra_ply = 2,
      /// Between a finite-element and a discrete-element cell (not produced
      /// yet: transition faces carry no history).
      transition = 3
    };

    /**
     * One interface face as written to the VTU file: its vertices
     * (reference configuration) and the area-weighted averages of its
     * quadrature points' converged states.
     */
    template <int dim>
    struct InterfaceFace
    {
      /// Vertices (mm) in VTK order: a line (2 vertices) in 2-D, a
      /// quadrilateral (4 vertices, deal.II vertices 0, 1, 3, 2) in 3-D.
      std::vector<dealii::Point<dim>> vertices;
      /// Active cell index and face number of the canonical side.
      unsigned int cell = 0, face = 0;
      /// Area (mm^2, the 2-D width included) of the face's points, summed.
      double area = 0.;
      /// Kind of the face.
      InterfaceType type = InterfaceType::interlaminar;
      /// Damage d (0..1, dimensionless), area-weighted average.
      double damage = 0.;
      /// Largest status of the points: 0 bonded, 1 softening, 2 failed.
      unsigned int status = 0;
      /// 1 if some failed point is open (contact status open), else 0.
      unsigned int open = 0;
      /// Normal gap g_n (mm, > 0 opens), area-weighted average.
      double normal_gap = 0.;
      /// Slip |(jump_t1, jump_t2)| (mm), area-weighted average of the
      /// points' slip norms.
      double slip = 0.;
      /// Normal traction t_n (MPa, > 0 tension), area-weighted average.
      double normal_traction = 0.;
    };

    /**
     * Group the interface points of this rank by face (canonical cell and
     * face number, in ascending order) and average their states, weighted
     * by area. @p triangulation is the model's: the faces' vertices are
     * taken from the cells with the points' active cell indices.
     */
    template <int dim>
    std::vector<InterfaceFace<dim>>
    collect_interface_faces(
      const dealii::Triangulation<dim> &triangulation,
      const std::vector<typename solver::SolidModel<dim>::InterfacePoint>
        &points);

    /**
     * Write @p faces as an ASCII VTK UnstructuredGrid (.vtu): one cell per
     * face (VTK_LINE in 2-D, VTK_QUAD in 3-D) with the cell fields
     * `interface_type`, `damage`, `status`, `open`, `normal_gap_mm`,
     * `slip_mm`, `normal_traction_MPa` and `rank` (= @p rank). An empty
     * @p faces gives a valid empty piece.
     */
    template <int dim>
    void
    write_interface_vtu(const std::vector<InterfaceFace<dim>> &faces,
                        const unsigned int                     rank,
                        std::ostream                          &out);

    /**
     * The ParaView output of the interface faces (issue 4, item 9). For
     * each output step, every rank writes its piece
     * `<directory>/<base name>_interfaces_<step>.<rank>.vtu` (step with 4
     * digits, rank with as many as the largest rank, like the field files);
     * rank 0 writes
     * `<base name>_interfaces_<step>.pvtu` listing the pieces of all ranks
     * and rewrites the collection `<base name>_interfaces.pvd` (time in s),
     * which ParaView opens beside `<base name>.pvd`. The directory must
     * exist. The geometry is the reference configuration.
     */
    template <int dim>
    class InterfaceOutput
    {
    public:
      /**
       * Output into @p directory (without trailing slash) with file names
       * starting with @p base_name; @p comm is the model's communicator.
       */
      InterfaceOutput(const std::string &directory,
                      const std::string &base_name,
                      MPI_Comm           comm);

      /**
       * Write the files of output step @p counter at time @p time (s) from
       * this rank's interface @p points of the model's @p triangulation.
       * Collective: every rank of the communicator must call it. Returns
       * the name of the .pvtu file (without the directory).
       */
      std::string
      write(const dealii::Triangulation<dim> &triangulation,
            const std::vector<typename solver::SolidModel<dim>::InterfacePoint>
                              &points,
            const double       time,
            const unsigned int counter);

      /// Same, with the points and triangulation of @p model.
      std::string
      write(const solver::SolidModel<dim> &model,
            const double                   time,
            const unsigned int             counter);

      /// Name of the .vtu piece of @p rank of step @p counter (without the
      /// directory).
      std::string
      piece_name(const unsigned int counter, const unsigned int rank) const;

      /// Name of the .pvd collection (without the directory).
      std::string
      pvd_name() const;

    private:
      std::string directory;
      std::string base_name;
      MPI_Comm    comm;
      /// (time in s, .pvtu name) of every step written.
      std::vector<std::pair<double, std::string>> pvd_records;

    public:
      /// The series written so far (a checkpoint keeps it).
      std::vector<std::pair<double, std::string>> &
      records()
      {
        return pvd_records;
      }
    };
  } // namespace io
} // namespace plyfrac

#endif
