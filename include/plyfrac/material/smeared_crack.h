#ifndef plyfrac_material_smeared_crack_h
#define plyfrac_material_smeared_crack_h

#include <plyfrac/material/material_model.h>

#include <memory>

namespace plyfrac
{
  namespace material
  {
    /**
     * Parameters of SmearedCrackMaterial (doc/theory/material.md, section 8).
     */
    struct SmearedCrackParameters
    {
      /**
       * Penalty factor alpha (dimensionless): the crack's stiffness before it
       * softens is K = alpha E_n / h, so it adds the compliance 1/alpha of
       * the band's own (and carries a closed crack at E / (1 + 1/alpha)).
       */
      double penalty_factor = 1e4;
      /// Benzeggagh-Kenane exponent eta of the mixed-mode energy.
      double mixed_mode_exponent = 1.45;
      /// Crack damage d at which a point counts as cracked.
      double crack_limit = 1.;
      /// Relative tolerance of the crack's local equilibrium.
      double tolerance = 1e-11;
      /// Iteration cap of the local Newton solve.
      unsigned int max_iterations = 60;
    };

    /**
     * Result of the mixed-mode bilinear crack law at one opening.
     */
    struct CrackLawResponse
    {
      /// Traction t (MPa) on the crack, ply frame.
      Eigen::Vector3d traction = Eigen::Vector3d::Zero();
      /// dt/dw (MPa/mm), ply frame.
      Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();
      /// Damage d in [0, max_damage] after this opening (max with the old).
      double damage = 0.;
      /// Mode II share B = |w_s|^2 / (<w_n>^2 + |w_s|^2) of the opening.
      double mode_mix = 0.;
      /// Effective opening delta_m (mm).
      double effective_opening = 0.;
      /// Onset and final effective openings delta_0, delta_f (mm).
      double onset_opening = 0., final_opening = 0.;
      /// Mixed-mode fracture energy G_c(B) (N/mm).
      double fracture_energy = 0.;
    };

    /**
     * The crack of one material point as a cohesive law in the crack frame
     * (doc/theory/material.md, section 8): traction t = K (1 - d) w on the
     * opening and sliding parts of the opening w, and t_n = K w_n on a
     * closed crack; mixed-mode onset of Camanho and Davila from the crack's
     * strengths N*, S*, Benzeggagh-Kenane energy G_c(B), linear softening
     * in the effective opening, damage d never decreasing.
     */
    class CrackLaw
    {
    public:
      /**
       * Largest damage: a fully cracked point keeps K (1 - d) = 1e-12 K
       * (1e-8 of its band's E/h with the default penalty) of its crack
       * stiffness, so that a fragment held only by cracks keeps a regular
       * tangent; it leaves about 1e-12 delta_f/delta_0 (1e-7) of G_c
       * undissipated.
       */
      static constexpr double max_damage = 1. - 1e-12;

      /**
       * @p n unit crack normal, @p sign +1 (opens) or -1 (crushes),
       * @p N, @p S the crack's strengths (MPa), @p G_I, @p G_II the mode
       * energies (N/mm), @p eta the BK exponent, @p K the penalty (MPa/mm).
       */
      CrackLaw(const Eigen::Vector3d &n,
               const double           sign,
               const double           N,
               const double           S,
               const double           G_I,
               const double           G_II,
               const double           eta,
               const double           K);

      /**
       * Traction, stiffness and damage at opening @p w (mm), from the
       * damage @p old_damage of the last converged state.
       */
      CrackLawResponse
      evaluate(const Eigen::Vector3d &w, const double old_damage) const;

      /**
       * Progress xi(d) = (delta - delta_0)/(delta_f - delta_0) of damage d
       * on the softening line of mode mix B (0 at onset, 1 fully cracked);
       * the energy dissipated per crack area is G_c(B) xi (N/mm).
       */
      double
      progress(const double d, const double B) const;

      /// Mixed-mode energy G_c(B) (N/mm).
      double
      fracture_energy(const double B) const;

    private:
      Eigen::Vector3d n;
      double          sign, N, S, G_I, G_II, eta, K;

      /// delta_0(B) (mm) and its derivative.
      std::pair<double, double>
      onset_opening(const double B) const;
    };

    /**
     * A ply or isotropic material whose failure opens a smeared crack
     * (doc/theory/material.md, section 8): elastic (with the plastic strain
     * of the old state, if any) until the @p criterion's failure index
     * reaches 1; at that onset the crack normal n is fixed (the criterion's
     * rule, or one imposed by the mesh layer), the crack's strengths are
     * scaled so that the onset traction lies on its criterion, and from then
     * on the inelastic strain is the crack strain sym(n (x) w)/h of the
     * opening w, in equilibrium with the crack law:
     *   n . C (eps - eps_p - sym(n (x) w)/h) = t(w).
     * Each crack dissipates G_c per crack area, i.e. G_c/h per unit volume;
     * the tangent is the exact derivative of the local equilibrium.
     */
    class SmearedCrackMaterial : public MaterialModel
    {
    public:
      SmearedCrackMaterial(std::shared_ptr<const MaterialModel> criterion,
                           const SmearedCrackParameters        &parameters);

      MaterialResponse
      update(const Vector6       &total_strain_ply,
             const MaterialState &old_state,
             MaterialState       &new_state,
             const double         characteristic_length_mm) const override;

      /// The intact branch of update(): no crack, onset index below 1.
      bool
      update_elastic(const Vector6       &total_strain_ply,
                     const MaterialState &old_state,
                     MaterialState       &new_state,
                     const double         characteristic_length_mm,
                     Vector6             &stress) const override;

      MaterialResponse
      update_with_onset_normal(
        const Vector6         &total_strain_ply,
        const MaterialState   &old_state,
        MaterialState         &new_state,
        const double           characteristic_length_mm,
        const Eigen::Vector3d &onset_normal) const override;

      bool
      places_cracks() const override;

      Matrix6
      elastic_stiffness() const override;

      double
      failure_index(const Vector6 &stress) const override;

      /**
       * The smaller of 2 E_n G_I / N^2 and 2 G_s G_II / S^2 (mm) of the
       * mode's crack: beyond it the band snaps back at the point.
       */
      double
      max_characteristic_length(const FailureMode mode) const override;

      Eigen::Vector3d
      fibre_crack_normal(const MaterialState &state) const override;

      CrackProperties
      crack_properties(const FailureMode mode) const override;

      FailureMode
      onset_mode(const Vector6 &stress) const override;

      Eigen::Vector3d
      onset_normal(const FailureMode mode,
                   const Vector6    &stress) const override;

      Eigen::Vector3d
      onset_normal_in_plane(const FailureMode      mode,
                            const Vector6         &stress,
                            const Eigen::Vector3d &u,
                            const Eigen::Vector3d &v) const override;

      Matrix6
      localisation_tangent(const Vector6    &stress,
                           const FailureMode mode,
                           const double      h) const override;

      /// Where the elastic path of the step meets the failure surface.
      Vector6
      onset_stress(const Vector6       &total_strain_ply,
                   const MaterialState &old_state) const override;

      /// The criterion's name and "smeared crack".
      std::string
      name() const override;

      std::vector<FailureMode>
      failure_modes() const override;

      /// The crack law of a state that has a crack, band width @p h (mm).
      CrackLaw
      crack_law(const MaterialState &state, const double h) const;

    private:
      std::shared_ptr<const MaterialModel> criterion;
      SmearedCrackParameters               parameters;
      Matrix6                              C;

      /// The update, with the onset normal imposed if @p normal is given.
      MaterialResponse
      update_impl(const Vector6         &strain,
                  const MaterialState   &old_state,
                  MaterialState         &new_state,
                  const double           h,
                  const Eigen::Vector3d *normal) const;

      /**
       * The index whose value 1 opens the crack at @p sigma (MPa): the
       * criterion's failure index; for an intact @p state whose
       * crack_normal the mesh layer set (a neighbour's crack runs into the
       * cell on that plane), the larger of it and the crack's quadratic
       * traction index (<s t_n>/N)^2 + (t_s/S)^2 on that plane
       * (doc/theory/material.md, section 8, "Crack tracking").
       */
      double
      onset_index(const Vector6 &sigma, const MaterialState &state) const;

      /**
       * Onset within the step: the fraction a of the strain increment at
       * which the elastic trial reaches onset index 1, by bisection.
       */
      double
      onset_fraction(const Vector6       &old_elastic_strain,
                     const Vector6       &new_elastic_strain,
                     const MaterialState &state) const;

      /// Fix the crack of @p state at the onset stress @p sigma (MPa).
      void
      open_crack(MaterialState         &state,
                 const Vector6         &sigma,
                 const Eigen::Vector3d *normal) const;

      /**
       * Solve the crack's local equilibrium for the elastic strain
       * @p elastic_strain (total minus plastic) from @p old_state; writes
       * the stress, opening, damage and energy into @p new_state.
       */
      MaterialResponse
      solve_crack(const Vector6       &elastic_strain,
                  const MaterialState &old_state,
                  MaterialState       &new_state,
                  const double         h) const;
    };
  } // namespace material
} // namespace plyfrac

#endif
