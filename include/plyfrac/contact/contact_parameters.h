#ifndef plyfrac_contact_contact_parameters_h
#define plyfrac_contact_contact_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <vector>

namespace plyfrac
{
  namespace contact
  {
    /**
     * Subsection "Contact": penalty contact with Coulomb friction between
     * boundary surfaces found by the global search (contact/contact_search.h),
     * and an optional rigid spherical impactor (subsection
     * "Contact/Impactor"). Explicit dynamics only. Units: N, mm, MPa, s, t.
     */
    template <int dim>
    struct ContactParameters
    {
      /// Boundary ids of the contact surfaces; faces of the same id never
      /// pair with each other. Empty = no surface contact.
      std::vector<dealii::types::boundary_id> surfaces;
      /// Whether the opened DE faces join the contact search.
      bool opened_faces = false;
      /// Tied pairs of boundary ids: each Gauss point of a face of one id
      /// is bonded, for the whole run, to the closest point of the other
      /// id's surface found at t = 0 (independently meshed bodies).
      std::vector<
        std::pair<dealii::types::boundary_id, dealii::types::boundary_id>>
        tied;
      /// Largest distance (mm) between a tied Gauss point and its partner
      /// surface at t = 0.
      double tie_tolerance = 1e-6;
      /// Normal penalty = factor x largest Young's modulus of the materials /
      /// the face's cell width (MPa/mm, per unit area; dimensionless factor).
      double penalty_factor = 3.;
      /// Tangential (stick) penalty / normal penalty (dimensionless).
      double tangential_ratio = 1.;
      /// Coulomb friction coefficient (dimensionless).
      double friction = 0.;
      /// Normal contact damping as a fraction of the critical damping of a
      /// contact point's penalty spring against its cell's surface layer
      /// (dimensionless).
      double damping_ratio = 0.;
      /// Search buffer (mm); 0 = the largest contact face's diameter.
      double buffer = 0.;
      /// A new search when a face moved by this fraction of the buffer.
      double safety_fraction = 0.5;

      // Rigid sphere (subsection Impactor); radius 0 = none.
      double                                  impactor_radius = 0.;
      double                                  impactor_mass   = 0.;
      dealii::Point<dim>                      impactor_center;
      dealii::Tensor<1, dim>                  impactor_velocity;
      std::vector<dealii::types::boundary_id> impactor_surfaces;

      /// Whether any contact (surfaces or impactor) is defined (tied
      /// surfaces are part of the model, contact::TiedSurfaces::setup()).
      bool
      active() const
      {
        return !surfaces.empty() || opened_faces || impactor_radius > 0.;
      }

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Throws InputError naming the entry.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace contact
} // namespace plyfrac

#endif
