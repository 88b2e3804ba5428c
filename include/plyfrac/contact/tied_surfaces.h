#ifndef plyfrac_contact_tied_surfaces_h
#define plyfrac_contact_tied_surfaces_h

#include <plyfrac/contact/contact_parameters.h>
#include <plyfrac/discretization/cell_coupling_data.h>
#include <plyfrac/discretization/discrete_region.h>
#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/discretization/force_term.h>
#include <plyfrac/interface/interface_parameters.h>
#include <plyfrac/interface/interface_registry.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace plyfrac
{
  namespace contact
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * Independently meshed bodies bonded along Contact/Tied surfaces
     * (doc/theory/de_faces.md): every Gauss point of the finer surface of a
     * pair couples its cell to the closest point of the partner's cell
     * (found once on the reference configuration, possibly on another rank)
     * like a DE face: the intact interior-penalty coupling, or the
     * interlaminar law where both sides are DE plies of different ids (a
     * record in the InterfaceRegistry). A tie never opens by contact.
     */
    template <int dim>
    class TiedSurfaces : public discretization::ForceTerm<dim>
    {
    public:
      /**
       * @p dirichlet_dofs: the model's Dirichlet DoFs (locally relevant),
       * for the partner DoFs' constraint lines. @p thickness_scale: the
       * width (mm) in 2-D, else 1. The referenced objects belong to the
       * model and outlive this one.
       */
      TiedSurfaces(
        const MPI_Comm                                        comm,
        const discretization::FESpace<dim>                   &space,
        const dealii::AffineConstraints<double>              &hanging,
        const ContactParameters<dim>                         &parameters,
        const discretization::DiscreteRegionParameters       &discrete,
        const interface::InterlaminarParameters              &interlaminar,
        const unsigned int                                    degree,
        const double                                          thickness_scale,
        const discretization::CellCouplingData<dim>          &coupling,
        interface::InterfaceRegistry<dim>                    &registry,
        const std::map<dealii::types::global_dof_index, int> &dirichlet_dofs);

      /**
       * Find every tied point's partner (the contact search on the
       * reference configuration, then the closest point of the partner
       * faces; the partner rank returns its cell's shape functions at the
       * point) and build the tie vectors and constraints. InputError if a
       * point lies farther than Contact/Tie tolerance from the partner.
       * Collective.
       */
      void
      setup();

      /// Kinematics = finite: the tie's consistency flux is {P} N and the
      /// law's frame follows the mean deformation of the two cells, as on
      /// DE faces (doc/theory/kinematics.md, "Tied surfaces").
      void
      use_finite_kinematics(const bool finite)
      {
        finite_kinematics = finite;
      }

      /// True if some point is tied (on any rank).
      bool
      active() const
      {
        return partitioner != nullptr;
      }

      /// The tied points' force (N) and/or tangent (N/mm) of
      /// @p evaluation: each point couples its two cells like a DE face.
      void
      add(const discretization::Evaluation &evaluation) override;

      Profiler::Phase
      phase() const override
      {
        return Profiler::Phase::ties;
      }

      /// The tie couplings in the sparsity pattern @p dsp (rows: the tie
      /// ghosts).
      void
      add_sparsity(const dealii::AffineConstraints<double> &constraints,
                   dealii::DynamicSparsityPattern          &dsp) const override;

      /// The DoFs beyond the owned ones that the ties write to (the ghosts
      /// of the tie vectors); null if nothing is tied.
      const std::shared_ptr<const dealii::Utilities::MPI::Partitioner> &
      ghost_partitioner() const
      {
        return partitioner;
      }

      /// The tied points' part of crack-opening path following
      /// (solver::SolidModel::process_zone_opening()): adds to @p c (owned
      /// entries), @p area (mm^2) and @p range (mm^3); with finite
      /// kinematics each opening along its direction in the frame of the
      /// current configuration @p u.
      void
      add_process_zone_opening(const VectorType &u,
                               VectorType       &c,
                               double           &area,
                               double           &range) const;

      /// Tied Gauss points over all ranks.
      std::uint64_t
      n_points() const
      {
        return n_tied;
      }

      /// Tied Gauss points whose partner cell is owned by another rank.
      std::uint64_t
      n_remote_points() const
      {
        return n_tied_remote;
      }

    private:
      MPI_Comm                                        comm;
      const discretization::FESpace<dim>             &space;
      const dealii::AffineConstraints<double>        &hanging_constraints;
      const ContactParameters<dim>                   &parameters;
      const discretization::DiscreteRegionParameters &discrete;
      const interface::InterlaminarParameters        &interlaminar_parameters;
      const unsigned int                              degree;
      const double                                    thickness_scale;
      const discretization::CellCouplingData<dim>    &coupling;
      interface::InterfaceRegistry<dim>              &registry;
      const std::map<dealii::types::global_dof_index, int> &dirichlet_dofs;

      /// One tied Gauss point (Contact/Tied surfaces): its side 0 is a
      /// face of the finer tied surface, side 1 the closest point of the
      /// partner's cell found at setup (possibly on another rank).
      struct TiePoint
      {
        /// DoFs of side 0's cell, then side 1's (global indices).
        std::vector<dealii::types::global_dof_index> dofs;
        unsigned int                                 n_side0 = 0;
        /// Per DoF: the vector shape function value and its symmetric
        /// gradient (1/mm) at the point.
        std::vector<dealii::Tensor<1, dim>>          values;
        std::vector<dealii::SymmetricTensor<2, dim>> strains;
        /// Per DoF: its vector component and the reference gradient of its
        /// scalar shape function (1/mm), for finite kinematics.
        std::vector<unsigned char>          components;
        std::vector<dealii::Tensor<1, dim>> gradients;
        /// Elastic stiffness (MPa) of the side 1 cell and its ply.
        dealii::SymmetricTensor<4, dim> partner_stiffness;
        unsigned int                    partner_ply = 0;
        /// Smaller width across the face of the two cells (mm).
        double h = 0.;
        /// Outward unit normal of side 0 and the point's weight (mm^2).
        dealii::Tensor<1, dim> normal;
        double                 JxW = 0.;
      };
      /// The tied points of one face of side 0.
      struct TiedFace
      {
        typename dealii::DoFHandler<dim>::active_cell_iterator cell;
        unsigned int                                           face_no = 0;
        std::vector<TiePoint>                                  points;
        /// Whether the face carries the interlaminar law (DE plies of
        /// different ids), else the intact coupling.
        bool bonded = false;
      };
      std::vector<TiedFace> tied_faces;
      /// Ghosts of the tie vectors: the locally relevant DoFs and the DoFs
      /// (and their constraint masters) of the partner cells.
      std::shared_ptr<const dealii::Utilities::MPI::Partitioner> partitioner;
      mutable VectorType tie_u, tie_du, tie_f;
      /// Hanging-node constraints on the tie ghosts, and the partner DoFs'
      /// lines: hanging entries and whether the DoF is a Dirichlet DoF.
      dealii::AffineConstraints<double> tie_hanging;
      struct RemoteConstraint
      {
        dealii::types::global_dof_index dof;
        bool                            dirichlet;
        std::vector<std::pair<dealii::types::global_dof_index, double>> entries;
        template <class Archive>
        void
        serialize(Archive &ar, const unsigned int)
        {
          ar &dof &dirichlet &entries;
        }
      };
      std::vector<RemoteConstraint> remote_constraints;
      /// Tied points over all ranks, and those whose partner cell is on
      /// another rank.
      std::uint64_t n_tied = 0, n_tied_remote = 0;
      bool          finite_kinematics = false;

      /// @p constraints extended by the partner DoFs' lines, on the tie
      /// ghosts.
      dealii::AffineConstraints<double>
      extended_constraints(
        const dealii::AffineConstraints<double> &constraints) const;
    };
  } // namespace contact
} // namespace plyfrac

#endif
