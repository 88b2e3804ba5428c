#ifndef plyfrac_contact_contact_context_h
#define plyfrac_contact_contact_context_h

#include <plyfrac/base/profiler.h>
#include <plyfrac/contact/contact_parameters.h>
#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/material/material_parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace plyfrac
{
  namespace contact
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * What the contact terms need of the model (solver::SolidModel builds
     * it, solver::SolidModel::contact_context()): the FE space and its
     * hanging-node constraints, the contact and material parameters, and
     * the opened DE faces of the interface registry. The referenced objects
     * outlive the contact terms (they belong to the model).
     */
    template <int dim>
    struct ContactContext
    {
      MPI_Comm                                 comm;
      const discretization::FESpace<dim>      *space               = nullptr;
      const dealii::AffineConstraints<double> *hanging_constraints = nullptr;
      const ContactParameters<dim>            *parameters          = nullptr;
      const std::vector<material::MaterialParameters> *materials   = nullptr;
      /// Polynomial degree of the cells (sample points: degree + 1 per
      /// direction).
      unsigned int degree = 1;
      /// Out-of-plane width (mm) of a 2-D model.
      double width = 1.;
      /// Number of plies (ids of the opened DE faces' surfaces).
      unsigned int n_plies = 0;
      /// Wall time per phase (contact search, contact forces).
      Profiler *profiler = nullptr;
      /// Opened DE faces over all ranks, and the per-cell bit masks of the
      /// opened faces (solver::SolidModel::opened_face_masks()). Collective.
      std::function<std::uint64_t()>             n_opened_faces;
      std::function<std::vector<unsigned int>()> opened_face_masks;

      /// A vector with the owned and ghost layout of the FE space.
      void
      initialize_vector(VectorType &v) const
      {
        v.reinit(space->locally_owned_dofs, space->locally_relevant_dofs, comm);
      }
    };
  } // namespace contact
} // namespace plyfrac

#endif
