#ifndef plyfrac_interface_de_face_coupling_h
#define plyfrac_interface_de_face_coupling_h

#include <plyfrac/discretization/cell_coupling_data.h>
#include <plyfrac/discretization/discrete_region.h>
#include <plyfrac/discretization/fe_space.h>
#include <plyfrac/discretization/force_term.h>
#include <plyfrac/interface/face_history_transfer.h>
#include <plyfrac/interface/interface_parameters.h>
#include <plyfrac/interface/interface_registry.h>

#include <deal.II/lac/affine_constraints.h>

#include <array>
#include <memory>

namespace plyfrac
{
  namespace interface
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * The faces with a DE side (doc/theory/de_faces.md): intact faces and
     * FE-DE transition faces couple their cells by the symmetric interior
     * penalty with the elastic stiffness in the symmetry and penalty terms
     * (the consistency flux {sigma} n uses the cells' material stress
     * through CellCouplingData::stress_correction in a residual);
     * interlaminar faces (DE cells of different plies) follow the
     * interlaminar law once active, opened crack faces the crack law
     * (contact and friction), each with a record in the InterfaceRegistry.
     * Each face is evaluated once, from its canonical side
     * (discretization::is_canonical_face()).
     */
    template <int dim>
    class DEFaceCoupling : public discretization::ForceTerm<dim>
    {
    public:
      /**
       * @p opened_faces_by_search: opened faces meet their partners
       * through the contact search (Contact/Opened DE faces) and carry no
       * coupling here. @p thickness_scale: the width (mm) in 2-D, else 1.
       * The referenced objects belong to the model and outlive this one.
       */
      DEFaceCoupling(const discretization::FESpace<dim>             &space,
                     const dealii::AffineConstraints<double>        &hanging,
                     const discretization::DiscreteRegionParameters &discrete,
                     const InterlaminarParameters &interlaminar,
                     const unsigned int            degree,
                     const bool                    opened_faces_by_search,
                     const double                  thickness_scale,
                     const discretization::CellCouplingData<dim> &coupling,
                     InterfaceRegistry<dim>                      &registry);

      /// Attach the interface points of the records to the canonical
      /// cells of their faces (FaceHistoryTransfer). Collective.
      void
      prepare_refinement(dealii::parallel::distributed::Triangulation<dim>
                           &triangulation) override;

      /// The records of the new faces from the transferred points
      /// (rebuild_records()), then the face kernel data (setup_faces()).
      /// Collective.
      void
      finish_refinement(dealii::parallel::distributed::Triangulation<dim>
                          &triangulation) override;

      /// The same data as for a refinement, for a checkpoint.
      void
      prepare_checkpoint(dealii::parallel::distributed::Triangulation<dim>
                           &triangulation) override;

      /// The data of prepare_checkpoint() from a load()ed mesh.
      void
      finish_restart(dealii::parallel::distributed::Triangulation<dim>
                       &triangulation) override;

      /// The faces' force (N) and/or tangent (N/mm) of @p evaluation; a
      /// residual creates the records of interlaminar faces met for the
      /// first time and updates the trial states.
      void
      add(const discretization::Evaluation &evaluation) override;

      Profiler::Phase
      phase() const override
      {
        return Profiler::Phase::faces;
      }

      /**
       * The faces of the current mesh, at setup and after every refinement
       * (after rebuild_records()): the records of the interlaminar faces
       * (DE cells of different plies, with an interlaminar law) that have
       * none, every point in the law's initial state or failed inside
       * Initial crack min/max, so that no record is created inside a force
       * evaluation; and the kernel data of every face with a DE side (DoF
       * indices, normals, JxW, the acoustic tensor of the penalty, the
       * jumps and mean elastic tractions of the shape functions), so that
       * no FEFaceValues is reinitialised in a step.
       */
      void
      setup_faces();

      /**
       * With @p reference, every evaluation reinitialises the face values
       * and gathers and scatters through the DoF handler and the
       * constraints (the path the kernel data replace); for the test that
       * both give the same forces and tangents.
       */
      void
      use_reference_kernel(const bool reference)
      {
        reference_kernel = reference;
      }

      /**
       * With @p finite, the consistency flux is the total Lagrangian
       * {P} N = 1/2 (F_0 S_0 + F_1 S_1) N of the two sides (S = C E less
       * the side's stress correction) and its exact derivative; the
       * symmetry and penalty terms keep their form
       * (doc/theory/kinematics.md). Call before setup_faces().
       */
      void
      use_finite_kinematics(const bool finite)
      {
        finite_kinematics = finite;
      }

      /// Memory of the kernel data per face (bytes).
      double
      kernel_bytes_per_face() const;

      /// Faces with kernel data (the locally owned DE faces coupled here).
      unsigned int
      n_kernel_faces() const
      {
        return kernel_faces.size();
      }

      /**
       * After a refinement: the records of the faces with a history, each
       * point with the state of the nearest old point of its face plane
       * (FaceHistoryTransfer); intra-ply faces only where a crack had
       * opened.
       */
      /// The committed points of the records, by the active cell index of
      /// their faces' canonical side.
      std::vector<std::vector<typename FaceHistoryTransfer<dim>::FacePoint>>
      points_by_cell(const unsigned int n_cells) const;

      void
      rebuild_records(const FaceHistoryTransfer<dim> &transfer);

      /**
       * The interlaminar faces' part of crack-opening path following
       * (solver::SolidModel::process_zone_opening()): adds to @p c (owned
       * entries) the area-weighted opening functional of the softening
       * points, to @p area their area (mm^2) and to @p range their
       * onset-to-failure opening times area (mm^3). With finite kinematics
       * each point's opening is measured along its direction in the frame
       * of the current configuration @p u (opening_direction()).
       */
      void
      add_process_zone_opening(const VectorType &u,
                               VectorType       &c,
                               double           &area,
                               double           &range) const;

    private:
      /// The interface points in transit through a refinement (between
      /// prepare_refinement() and finish_refinement()).
      std::unique_ptr<FaceHistoryTransfer<dim>> transfer;

      /// Calls visit(cell, face_no, neighbor) for each face between two DE
      /// cells, from its canonical side (a locally owned cell).
      template <typename Visit>
      void
      for_each_face_between_de_cells(const Visit &visit) const;

      /// The stress corrections (MPa) of a face's two cells from the last
      /// residual (zero without them).
      std::array<dealii::SymmetricTensor<2, dim>, 2>
      side_stress_correction(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
        const typename dealii::DoFHandler<dim>::active_cell_iterator &neighbor)
        const;

      /// Create the missing records of interlaminar faces.
      void
      create_interlaminar_records();

      /// One face with a DE side, evaluated from its canonical side.
      struct KernelFace
      {
        typename dealii::DoFHandler<dim>::active_cell_iterator cell, neighbor;
        unsigned int                                           face_no;
        /// Joint DoFs (side 0 first), those of side 0, quadrature points.
        unsigned int n, n0, n_q;
        /// Start of the face's entries in face_dofs / face_local_dofs, in
        /// face_points, and in face_jumps / face_tractions (q-major).
        std::size_t dof_offset, point_offset, shape_offset;
        /// Width (mm) of the thinner side across the face (penalty eta/h).
        double h;
        /// A joint DoF is constrained (hanging node).
        bool constrained;
        /// DE cells of different plies, with an interlaminar law.
        bool interlaminar;
        /// The face's record once known (records are never erased between
        /// refinements).
        FaceRecord<dim> *record;
      };
      /// One face quadrature point.
      struct KernelPoint
      {
        dealii::Tensor<1, dim> normal;
        /// JxW (mm^(dim-1)) times the out-of-plane scale.
        double JxW;
        /// Mean acoustic tensor of the two sides (MPa).
        dealii::Tensor<2, dim> A;
      };
      std::vector<KernelFace> kernel_faces;
      /**
       * Local tangents (N/mm) of the intact faces between cells of plies
       * without history, under small strains, per kernel face: they do
       * not change while the mesh stays, so add() forms each once and
       * re-adds it (the same matrix to the bit). Empty for the other
       * faces, and beyond intact_tangent_budget bytes per rank.
       */
      mutable std::vector<dealii::FullMatrix<double>> intact_tangent;
      mutable std::size_t                             intact_tangent_bytes = 0;
      static constexpr std::size_t intact_tangent_budget = 512u << 20;
      std::vector<dealii::types::global_dof_index> face_dofs;
      std::vector<unsigned int>                    face_local_dofs;
      /// Vector component of each joint shape function.
      std::vector<unsigned char> face_components;
      std::vector<KernelPoint>   face_points;
      /// The jump of joint shape function i at q along its component: its
      /// value on side 0, minus it on side 1.
      std::vector<double> face_jumps;
      /// 0.5 (C eps(phi_i)) n of joint shape function i at q (MPa/mm).
      std::vector<dealii::Tensor<1, dim>> face_tractions;
      /// Finite kinematics: the scalar shape gradient (1/mm) of joint
      /// shape function i at q (same layout as face_jumps).
      std::vector<dealii::Tensor<1, dim>> face_gradients;
      bool                                reference_kernel  = false;
      bool                                finite_kinematics = false;

      const discretization::FESpace<dim>             &space;
      const dealii::AffineConstraints<double>        &hanging_constraints;
      const discretization::DiscreteRegionParameters &discrete;
      const InterlaminarParameters                   &interlaminar_parameters;
      const unsigned int                              degree;
      const bool                                      opened_faces_by_search;
      const double                                    thickness_scale;
      const discretization::CellCouplingData<dim>    &coupling;
      InterfaceRegistry<dim>                         &registry;
    };
  } // namespace interface
} // namespace plyfrac

#endif
