#ifndef plyfrac_material_hoffman_material_h
#define plyfrac_material_hoffman_material_h

#include <plyfrac/material/material_model.h>

#include <vector>

namespace plyfrac
{
  namespace material
  {
    /**
     * The nine ply strengths of the Hoffman criterion (MPa, all > 0;
     * compressive strengths as positive numbers). Defaults: T300/1034-C of
     * the seed's Table 1 (doc/theory/material.md, section 1) with Zt = Yt, Zc =
     * Yc, S31 = S12; S23 is not given by the seed and is assumed = S12. Yc
     * = 26.8 is the seed's value (probably a dropped digit of 268).
     */
    struct PlyStrengths
    {
      double Xt  = 1730.;
      double Xc  = 1380.;
      double Yt  = 66.5;
      double Yc  = 26.8;
      double Zt  = 66.5;
      double Zc  = 26.8;
      double S12 = 133.7;
      double S23 = 133.7;
      double S31 = 133.7;

      /// All nine scaled by @p factor (MPa).
      PlyStrengths
      scaled(const double factor) const;

      /// Throws std::invalid_argument naming a non-positive strength.
      void
      check() const;
    };

    /**
     * Fracture energies per failure mode (N/mm = mJ/mm^2), used to
     * regularise softening by the crack band. The seed gives none. Defaults:
     * the IM7/8552 carbon/epoxy values of Camanho, Maimi, Davila, "Prediction
     * of size effects in notched laminates using continuum damage
     * mechanics", Compos. Sci. Technol. 67 (2007) 2715-2727 (also Maimi et
     * al., Mech. Mater. 39 (2007) 909-919): fibre tension 81.5, fibre
     * compression 106.3, matrix (transverse) tension G_Ic = 0.277, in-plane
     * shear G_IIc = 0.788; matrix compression is taken = G_IIc (its usual
     * proxy). These are for IM7/8552, not T300/1034-C: replace them when
     * measured values exist.
     */
    struct FractureEnergies
    {
      double fibre_tension      = 81.5;
      double fibre_compression  = 106.3;
      double matrix_tension     = 0.277;
      double matrix_compression = 0.788;
      double shear              = 0.788;

      /// The energy of @p mode (N/mm).
      double
      of(const FailureMode mode) const;
    };

    /**
     * All parameters of HoffmanMaterial.
     */
    struct HoffmanParameters
    {
      /// Elastic constants (MPa).
      OrthotropicElasticConstants elastic;
      /// Initial strengths (MPa).
      PlyStrengths strengths;
      /// Fracture energies per mode (N/mm).
      FractureEnergies fracture_energies;
      /// False: no softening (perfect plasticity, or hardening only).
      bool softening = true;
      /// Residual softening factor s_res in (0, 1).
      double residual_softening = 1e-3;
      /**
       * Optional hardening before the peak: s = 1 + hardening_modulus kappa
       * for kappa <= kappa_peak (dimensionless); default: none, softening
       * starts at first yield.
       */
      double hardening_modulus = 0.;
      /// Equivalent plastic strain at the peak (dimensionless).
      double kappa_peak = 0.;
      /// Fracture indicator at which a point counts as cracked.
      double crack_limit = 1.;
      /// Relative tolerance of the return map (residuals r1, r2).
      double tolerance = 1e-12;
      /// Iteration cap of one local Newton solve.
      unsigned int max_iterations = 40;
      /// Sub-step levels tried after a failed return: 2, 4, ..., 2^levels.
      unsigned int max_substep_levels = 10;
    };

    /**
     * Hoffman ply plasticity with homothetic softening (doc/theory/material.md,
     * sections 2-3: seed eqs. 1-5 with the corrections listed there):
     *   Phi(sigma, s) = 1/2 sigma^T P0 sigma + s sigma^T p0 - s^2
     * (sigma_0^2 = 1: P0 in 1/MPa^2, p0 in 1/MPa), associated flow
     * a = P0 sigma + s p0, dkappa = sqrt(2/3) dlambda |a|, backward-Euler
     * return map sigma = Q (e - dlambda s p0), Q = (S + dlambda P0)^{-1}
     * (S = compliance: the design's "C" in Q), Newton on (dlambda, kappa)
     * with line search and sub-stepping, and the algorithmic tangent D_ct
     * of doc/theory/material.md. The softening factor s(kappa) falls linearly
     * to s_res, regularised per failure mode by Gf and the characteristic
     * length (crack band); the mode is chosen at the onset of yielding.
     */
    class HoffmanMaterial : public MaterialModel
    {
    public:
      /// Checks the elastic constants, strengths and convexity of Phi.
      explicit HoffmanMaterial(const HoffmanParameters &parameters);

      /**
       * Return map with sub-stepping (halving up to 2^max_substep_levels
       * sub-steps) before failure is reported. With sub-steps the tangent
       * is that of the last sub-step.
       */
      MaterialResponse
      update(const Vector6       &total_strain_ply,
             const MaterialState &old_state,
             MaterialState       &new_state,
             const double         characteristic_length_mm) const override;

      /// The elastic branch of return_map() for a point that has not
      /// yielded (kappa = 0, so s_n = 1 + H kappa_n in every mode).
      bool
      update_elastic(const Vector6       &total_strain_ply,
                     const MaterialState &old_state,
                     MaterialState       &new_state,
                     const double         characteristic_length_mm,
                     Vector6             &stress) const override;

      /**
       * One backward-Euler return map without sub-stepping. If
       * @p residual_history is given, it receives max(|r1|, |r2|/kappa_ref)
       * of every local Newton iterate (for convergence studies).
       */
      MaterialResponse
      return_map(const Vector6       &total_strain_ply,
                 const MaterialState &old_state,
                 MaterialState       &new_state,
                 const double         characteristic_length_mm,
                 std::vector<double> *residual_history = nullptr) const;

      Matrix6
      elastic_stiffness() const override;

      /// f = 1/2 sigma^T P0 sigma + sigma^T p0 (sigma_0^2 = 1), seed eq. 1.
      double
      failure_index(const Vector6 &stress) const override;

      /// Phi(sigma, s) of doc/theory/material.md, section 2 (dimensionless).
      double
      yield_function(const Vector6 &stress, const double s) const;

      /**
       * Equivalent stress: the s at which Phi(sigma, s) = 0, i.e.
       * (l + sqrt(l^2 + 2 sigma^T P0 sigma))/2 with l = sigma^T p0
       * (dimensionless, 1 on the initial surface). The return map solves
       * r1 = 1 - s / sigma_eq = 0, which has the zero set of Phi but is
       * nearly linear in dlambda (fast on huge increments).
       */
      double
      equivalent_stress(const Vector6 &stress) const;

      /// Flow direction a = P0 sigma + s p0 (1/MPa).
      Vector6
      flow_direction(const Vector6 &stress, const double s) const;

      /// P0 (1/MPa^2) built from the initial strengths.
      const Matrix6 &
      P0() const
      {
        return P;
      }

      /// p0 (1/MPa) built from the initial strengths.
      const Vector6 &
      p0() const
      {
        return p;
      }

      /**
       * Failure mode chosen from a stress (MPa): the largest of |s11|/X,
       * max(s22, s33)/Yt or Zt (tension) or their compressive ratios, and
       * the shear ratio sqrt(sum tau^2/S^2).
       */
      FailureMode
      select_failure_mode(const Vector6 &stress) const;

      /**
       * Softening factor s(kappa) and ds/dkappa for @p mode and cell size
       * @p h (mm): linear from the peak, kappa_u = 2 Gf / (h w* s_peak),
       * clipped at s_res.
       */
      std::pair<double, double>
      softening_factor(const double      kappa,
                       const FailureMode mode,
                       const double      h) const;

      /**
       * Plastic work per unit kappa at s = 1 (MPa) in the reference stress
       * state of @p mode (uniaxial at its strength, or pure in-plane shear):
       * w* = sigma^T a / (sqrt(2/3) |a|).
       */
      double
      work_per_kappa(const FailureMode mode) const;

      /// Strength (MPa) of a mode: Xt, Xc, Yt, Yc or S12.
      double
      strength(const FailureMode mode) const;

      /// Uniaxial modulus (MPa) of a mode: E1, E1, E2, E2 or G12.
      double
      modulus(const FailureMode mode) const;

      /// 2 E Gf / f^2 (mm) for the mode.
      double
      max_characteristic_length(const FailureMode mode) const override;

      std::string
      name() const override;

      /**
       * The crack of a mode (doc/theory/material.md, section 8): a fibre
       * crack (normal e1) has strength Xt (opens) or Xc (crushes), shear
       * strength S12 and the fibre energy for both parts; a matrix crack has
       * Yt, S12, G_Ic = Matrix tension and G_IIc = Shear (matrix
       * compression: its own energy as G_IIc).
       */
      CrackProperties
      crack_properties(const FailureMode mode) const override;

      /// select_failure_mode().
      FailureMode
      onset_mode(const Vector6 &stress) const override;

      /// material::crack_plane_normal with the ply strengths.
      Eigen::Vector3d
      onset_normal(const FailureMode mode,
                   const Vector6    &stress) const override;

      Eigen::Vector3d
      onset_normal_in_plane(const FailureMode      mode,
                            const Vector6         &stress,
                            const Eigen::Vector3d &u,
                            const Eigen::Vector3d &v) const override;

      /// The homothetic softening tangent at the onset stress.
      Matrix6
      localisation_tangent(const Vector6    &stress,
                           const FailureMode mode,
                           const double      h) const override;

      /// The five ply modes (fibre tension .. shear).
      std::vector<FailureMode>
      failure_modes() const override;

      /// The parameters.
      const HoffmanParameters &
      get_parameters() const
      {
        return parameters;
      }

    private:
      /// The algorithmic tangent at dlambda = 0 of a softening point on its
      /// surface (stress @p sigma in the ply frame, softening factor @p s,
      /// internal variable @p kappa, band width @p h in mm).
      Matrix6
                        softening_tangent(const Vector6    &sigma,
                                          const double      s,
                                          const FailureMode mode,
                                          const double      kappa,
                                          const double      h) const;
      HoffmanParameters parameters;
      Matrix6           C;
      Matrix6           S;
      Matrix6           P;
      Vector6           p;
      double            w_star[7];
      /// Whether softening_factor(0, mode, h) is 1 + H 0 in every mode for
      /// every band width h > 0 (update_elastic()).
      bool pristine_softening_is_hardening = false;

      /// Fill the bookkeeping of a state from its stress and kappa.
      void
      finish_state(MaterialState &state, const double s, const double h) const;
    };
  } // namespace material
} // namespace plyfrac

#endif
