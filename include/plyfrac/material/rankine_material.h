#ifndef plyfrac_material_rankine_material_h
#define plyfrac_material_rankine_material_h

#include <plyfrac/material/material_model.h>

namespace plyfrac
{
  namespace material
  {
    /**
     * Parameters of RankineMaterial (units MPa, N/mm).
     */
    struct RankineParameters
    {
      /// Elastic constants (MPa).
      OrthotropicElasticConstants elastic;
      /// Tensile strength f_t (MPa); default Yt of T300/1034-C.
      double tensile_strength = 66.5;
      /**
       * Fracture energy Gf (N/mm); default G_Ic = 0.277 N/mm of IM7/8552
       * (Camanho, Maimi, Davila, Compos. Sci. Technol. 67 (2007) 2715), the
       * seed gives none.
       */
      double fracture_energy = 0.277;
      /// Damage is capped here so that the tangent stays regular.
      double max_damage = 1. - 1e-6;
      /// Fracture indicator at which a point counts as cracked.
      double crack_limit = 1.;
    };

    /**
     * Rankine (maximum principal stress) criterion with linear softening in
     * the stress-strain diagram, as scalar damage (doc/theory/material.md,
     * section 6, the seed's simple alternative): effective stress s~ = C eps,
     * kappa = the largest principal value of s~ reached (MPa), sigma = (1 - d)
     * s~, with (1 - d) kappa = f_t (kappa_u - kappa)/(kappa_u - f_t) for f_t <
     * kappa < kappa_u. Crack band: kappa_u = 2 E_n Gf / (h f_t), E_n the
     * modulus along the principal direction n at onset, so a bar dissipates Gf
     * per crack area whatever h. n is frozen at onset (the crack normal).
     */
    class RankineMaterial : public MaterialModel
    {
    public:
      /// Checks the elastic constants and that f_t, Gf > 0.
      explicit RankineMaterial(const RankineParameters &parameters);

      MaterialResponse
      update(const Vector6       &total_strain_ply,
             const MaterialState &old_state,
             MaterialState       &new_state,
             const double         characteristic_length_mm) const override;

      Matrix6
      elastic_stiffness() const override;

      /// Largest principal stress / f_t.
      double
      failure_index(const Vector6 &stress) const override;

      /// 2 E_min Gf / f_t^2 (mm), E_min the smallest of E1, E2, E3.
      double
      max_characteristic_length(const FailureMode mode) const override;

      /// Modulus (MPa) of uniaxial stress along the unit vector @p n.
      double
      directional_modulus(const Eigen::Vector3d &n) const;

      /// The frozen crack normal of the state (e2 before onset).
      Eigen::Vector3d
      fibre_crack_normal(const MaterialState &state) const override;

      std::string
      name() const override;

      /// A crack of strength f_t in both parts and energy G_f in both modes.
      CrackProperties
      crack_properties(const FailureMode mode) const override;

      /// principal_stress.
      FailureMode
      onset_mode(const Vector6 &stress) const override;

      /// The major principal direction of @p stress.
      Eigen::Vector3d
      onset_normal(const FailureMode mode,
                   const Vector6    &stress) const override;

      /// principal_stress.
      std::vector<FailureMode>
      failure_modes() const override;

    private:
      RankineParameters parameters;
      Matrix6           C;
      Matrix6           S;
    };
  } // namespace material
} // namespace plyfrac

#endif
