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
    class DEFaceCoupling : public discretization::ForceTerm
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
       * After a refinement: the records of the faces with a history, each
       * point with the state of the nearest old point of its face plane
       * (FaceHistoryTransfer); intra-ply faces only where a crack had
       * opened.
       */
      void
      rebuild_records(const FaceHistoryTransfer<dim> &transfer);

      /**
       * The interlaminar faces' part of crack-opening path following
       * (solver::SolidModel::process_zone_opening()): adds to @p c (owned
       * entries) the area-weighted opening functional of the softening
       * points, to @p area their area (mm^2) and to @p range their
       * onset-to-failure opening times area (mm^3).
       */
      void
      add_process_zone_opening(VectorType &c,
                               double     &area,
                               double     &range) const;

    private:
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
