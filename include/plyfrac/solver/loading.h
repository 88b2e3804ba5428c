#ifndef plyfrac_solver_loading_h
#define plyfrac_solver_loading_h

#include <plyfrac/solver/time_function.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <memory>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    /// A displacement component prescribed on a boundary: u_c = a f(t).
    struct PrescribedDisplacement
    {
      dealii::types::boundary_id boundary  = 0;
      unsigned int               component = 0;
      /// Amplitude a (mm).
      double       amplitude = 0.;
      TimeFunction history;
    };

    /**
     * Boundary conditions and loads: subsections "Boundary conditions" and
     * "Loads". Forces are totals in N (in 2-D over the model's width).
     */
    template <int dim>
    struct LoadingParameters
    {
      std::vector<dealii::types::boundary_id> clamped;
      /// Symmetry (roller) planes: boundary id and the normal component
      /// that is held at zero.
      std::vector<std::pair<dealii::types::boundary_id, unsigned int>> symmetry;
      std::vector<PrescribedDisplacement> prescribed;
      /// Pinned points: a location (mm) and a component held at zero at
      /// every node there (to remove a rigid-body mode).
      std::vector<std::pair<dealii::Point<dim>, unsigned int>> pinned;

      // Point load (N) at the mesh vertex nearest to the position (mm).
      dealii::Point<dim>     point_position;
      dealii::Tensor<1, dim> point_force;
      TimeFunction           point_history;

      // Patch load: total force (N) spread uniformly over the faces of a
      // boundary id whose centres lie in a box (centre, size in mm).
      int                    patch_boundary = -1;
      dealii::Point<dim>     patch_center;
      dealii::Tensor<1, dim> patch_size;
      dealii::Tensor<1, dim> patch_force;
      TimeFunction           patch_history;

      // Boundary traction (MPa): dim expressions in x, y (, z) (mm) on the
      // faces of a boundary id, scaled by the history.
      int                                          traction_boundary = -1;
      std::shared_ptr<dealii::FunctionParser<dim>> traction;
      TimeFunction                                 traction_history;

      // Body force density (N/mm^3).
      dealii::Tensor<1, dim> body_force;
      TimeFunction           body_history;

      /// Initial velocity (mm/s): dim expressions in x, y (, z) (mm) of
      /// subsection "Initial conditions"; null = at rest.
      std::shared_ptr<dealii::FunctionParser<dim>> initial_velocity;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Throws InputError naming the entry.
      void
      parse_parameters(dealii::ParameterHandler &prm);

    private:
      void
      parse_pinned_points(const std::string &text);
      /// dim expressions in x, y (, z) separated by ';'; throws
      /// InputError naming @p section / @p entry.
      static std::shared_ptr<dealii::FunctionParser<dim>>
      parse_vector_field(const std::string &text,
                         const std::string &section,
                         const std::string &entry);
    };
  } // namespace solver
} // namespace plyfrac

#endif
