#ifndef plyfrac_solver_solid_model_h
#define plyfrac_solver_solid_model_h

#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/material/elastic_constants.h>
#include <plyfrac/solver/model_parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <map>
#include <memory>
#include <vector>

namespace plyfrac
{
  namespace solver
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /// Cell-averaged fields for output (one entry per active cell).
    struct CellFields
    {
      /// Global stress (MPa), Voigt xx, yy, zz, xy, yz, zx.
      std::vector<std::array<double, 6>> stress;
      /// Stress in the ply frame (MPa), Voigt 11, 22, 33, 12, 23, 31.
      std::vector<std::array<double, 6>> ply_stress;
      /// Fibre direction (global, unit vector).
      std::vector<std::array<double, 3>> fibre;
      /// Largest rotation of a cell (degrees).
      double max_rotation = 0.;
    };

    /**
     * The discretised laminate: mesh (p4est), finite element space,
     * material state at quadrature points, lumped mass, boundary
     * conditions and loads. It evaluates internal and external forces and
     * the stiffness; the explicit and static drivers advance it in time.
     *
     * Forces are in N, displacements in mm, energies in mJ (N mm); in 2-D
     * every integral is multiplied by the model's width.
     */
    template <int dim>
    class SolidModel
    {
    public:
      SolidModel(const ModelParameters<dim> &parameters, MPI_Comm comm);

      /// Build mesh, DoFs, material data, mass and loads.
      void
      setup();

      /// A vector with the owned and (locally relevant) ghost layout.
      void
      initialize_vector(VectorType &v) const;

      /**
       * Internal force f_int(u) (N). @p u must have ghost values. The result
       * is not condensed: entries on Dirichlet DoFs hold the reaction side.
       * Hanging-node constraints are applied (f condensed onto masters).
       */
      void
      internal_force(const VectorType &u, VectorType &f) const;

      /// External force vector at time t (N), condensed like internal_force.
      void
      external_force(const double t, VectorType &f) const;

      /**
       * Assemble the stiffness K (N/mm) with the (homogeneous) constraints
       * eliminated; the sparsity pattern is built on the first call.
       */
      void
      assemble_stiffness(const dealii::AffineConstraints<double> &constraints,
                         dealii::TrilinosWrappers::SparseMatrix  &K) const;

      /// True if the locally owned DoF with local index k (0 <= k <
      /// locally owned size) carries a Dirichlet condition.
      bool
      is_dirichlet_local(const unsigned int k) const
      {
        return dirichlet_flag[k];
      }

      /// Local indices of the owned Dirichlet DoFs.
      const std::vector<std::pair<unsigned int, int>> &
      owned_dirichlet_dofs() const
      {
        return owned_dirichlet;
      }

      /// Weight of each owned DoF (local index) in energy sums: 0 on
      /// hanging-node DoFs, whose motion their masters carry, else 1.
      const std::vector<double> &
      energy_weights() const
      {
        return energy_weight;
      }

      /// Hanging-node constraints plus Dirichlet values of time t.
      void
      make_constraints(const double                       t,
                       dealii::AffineConstraints<double> &constraints,
                       const bool                         homogeneous) const;

      /// Set the Dirichlet DoFs of @p u (owned entries) to their values at t.
      void
      apply_dirichlet_values(const double t, VectorType &u) const;

      /// Zero the Dirichlet DoFs of @p v.
      void
      zero_dirichlet(VectorType &v) const;

      /// Lumped (diagonal) mass (t), condensed on hanging nodes.
      const VectorType &
      lumped_mass() const
      {
        return mass;
      }

      /// Reaction (N) per boundary id with Dirichlet conditions, from the
      /// residual r = f_int + M a - f_ext on the Dirichlet DoFs.
      std::map<dealii::types::boundary_id, dealii::Tensor<1, dim>>
      reactions(const VectorType &residual) const;

      /// Displacement (mm) at each probe point.
      std::vector<dealii::Tensor<1, dim>>
      probe_values(const VectorType &u) const;

      /// Cell-averaged stresses, fibre directions and rotations.
      CellFields
      cell_fields(const VectorType &u) const;

      /// Total applied load factors: the vector sum of point, patch and
      /// body forces at time t (N).
      dealii::Tensor<1, dim>
      applied_load(const double t) const;

      /// Largest eigenvalue of M^{-1} K by @p n power iterations (1/s^2).
      double
      max_eigenvalue_estimate(const unsigned int n) const;

      MPI_Comm                                          comm;
      ModelParameters<dim>                              parameters;
      dealii::parallel::distributed::Triangulation<dim> triangulation;
      std::unique_ptr<discretization::FESpace<dim>>     space;
      dealii::AffineConstraints<double>                 hanging_constraints;

    private:
      void
      setup_material_data();
      void
      setup_mass();
      void
      setup_dirichlet_dofs();
      void
      setup_dof_lists();
      void
      setup_loads();

      /// Value (mm) of each prescribed displacement at time t.
      std::vector<double>
      prescribed_values(const double t) const;

      /// Out-of-plane scale of every integral: the width in 2-D, else 1.
      double
      thickness_scale() const;

      std::vector<material::Matrix6>               ply_stiffness;
      std::vector<dealii::SymmetricTensor<4, dim>> point_stiffness;
      std::vector<dealii::Tensor<2, 3>>            point_frame;
      unsigned int                                 n_q_points = 0;

      VectorType mass;
      /// Dirichlet DoFs (locally relevant) and the index of the prescribed
      /// condition that sets them (-1: zero).
      std::map<dealii::types::global_dof_index, int> dirichlet_dofs;
      /// The owned ones by local index, with their condition (-1: zero).
      std::vector<std::pair<unsigned int, int>> owned_dirichlet;
      std::vector<bool>                         dirichlet_flag;
      std::vector<double>                       energy_weight;
      std::map<
        dealii::types::boundary_id,
        std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>>
        reaction_dofs;

      VectorType point_load_vector, patch_load_vector, body_load_vector;
      /// Total body force at load factor 1 (N).
      dealii::Tensor<1, dim> body_total;

      struct ProbeLocation
      {
        bool                                                   found = false;
        typename dealii::DoFHandler<dim>::active_cell_iterator cell;
        dealii::Point<dim>                                     unit_point;
      };
      std::vector<ProbeLocation> probe_locations;
    };
  } // namespace solver
} // namespace plyfrac

#endif
