#ifndef plyfrac_interface_interface_law_h
#define plyfrac_interface_interface_law_h

#include <plyfrac/base/registry.h>

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <memory>
#include <string>

namespace plyfrac
{
  namespace interface
  {
    /**
     * @name Interface constitutive laws (doc/theory/interface_laws.md)
     *
     * A local law of one interface point (face quadrature point), in the
     * interface's local frame, without any mesh. Conventions used by every
     * function below:
     *
     * - The face has a canonical side "-" (the cell with the lower CellId)
     *   and the other side "+"; the unit normal n points from "-" into "+".
     * - Jump = u(+) - u(-) (mm), expressed in the local frame (n, t1, t2)
     *   returned by interface_frame(): jump[0] = normal opening g_n (> 0
     *   opens, < 0 closes / interpenetrates), jump[1], jump[2] = slip along
     *   t1, t2. In 2-D jump[2] = 0 and only the upper-left 2x2 block of a
     *   tangent is used.
     * - Traction t (MPa) in the same frame, work conjugate to the jump: the
     *   interface's internal virtual work per area is t . [[delta u]];
     *   t[0] > 0 is tension. The force per area on side "-" is +t, on side
     *   "+" it is -t (in global components: R^T t, R = interface_frame()).
     * - Tangent = d t / d jump (MPa/mm = N/mm^3), 3x3, not symmetric on the
     *   softening branch and in frictional slip; global: R^T D R.
     * - Energies per interface area: N/mm = mJ/mm^2.
     *
     * The slip history (plastic slip) is stored in the local frame: the face
     * loop must use the same frame at every step (the normal of the
     * reference configuration).
     */
    /** @{ */

    /**
     * Status of an interface point. The numeric values are stored in
     * InterfaceState and shipped through pack()/unpack(): do not renumber.
     */
    enum class InterfaceStatus : unsigned int
    {
      /**
       * Intact. Extrinsic laws: the continuum coupling carries the point and
       * the law is inactive. Penalty-bond law: linear elastic.
       */
      bonded = 0,
      /// Onset passed, damage 0 <= d < 1 (bilinear softening).
      softening = 1,
      /// Fully damaged: contact and friction only, never re-bonds.
      failed = 2
    };

    /// Contact state of the last update (stored for output).
    enum class ContactStatus : unsigned int
    {
      /// Not failed: the bond or cohesive law acts.
      none = 0,
      /// Failed and open (g_n >= 0): no traction.
      open = 1,
      /// Failed, closed, frictional stick.
      stick = 2,
      /// Failed, closed, frictional slip (Coulomb).
      slip = 3
    };

    /**
     * Branch of the bilinear law that a softening point follows in an
     * update. `automatic` picks it from the jump (the law as such); the
     * others hold it fixed, so that within the Newton iterations of a load
     * step the point's response is smooth (an active-set strategy: the
     * solver checks after convergence that every held branch is the one
     * the law would pick, see branch_of(), and iterates on otherwise).
     * Loading/unloading switches in the process zone made plain Newton
     * cycle (issue 4's note: a 3-cycle of the residual at the onset of
     * propagation, persisting at tiny increments).
     */
    enum class SofteningBranch : unsigned int
    {
      /// Chosen from the jump.
      automatic = 0,
      /// Elastic unloading or reloading on the secant (1 - d) K.
      unloading = 1,
      /**
       * Damage grows with the effective opening, d = d(lambda), continued
       * smoothly below the largest opening and beyond full damage.
       */
      loading = 2,
      /// Fully damaged: contact and friction.
      failure = 3
    };

    /// "bonded", "softening", "failed".
    std::string
    interface_status_name(const InterfaceStatus status);

    /// "none", "open", "stick", "slip".
    std::string
    contact_status_name(const ContactStatus status);

    /**
     * Local frame of an interface with the (not necessarily unit) normal
     * @p normal (global components): the rows of the returned R are n, t1,
     * t2, so local = R global and global = R^T local. The frame depends on
     * the normal only (two calls give the same frame).
     * - dim = 2: t1 = (n_y, -n_x, 0) (for n = +y, t1 = +x, along the
     *   laminate), t2 = n x t1 = -e_z (unused in 2-D).
     * - dim = 3: t1 = the global axis least aligned with n (the lower index
     *   on a tie), made orthogonal to n; t2 = n x t1 (right-handed). For
     *   n = +z: t1 = +x, t2 = +y.
     */
    Eigen::Matrix3d
    interface_frame(const Eigen::Vector3d &normal, const unsigned int dim);

    /**
     * Finite kinematics (doc/theory/kinematics.md, "Interlaminar laws"):
     * the co-rotated frame of an interface point whose reference frame is
     * interface_frame(@p normal, @p dim) = rows (N, T1, T2), under the
     * mean deformation gradient @p F of its two sides (dimensionless; in
     * 2-D F_33 = 1 and F_i3 = F_3i = 0). Rows n, t1, t2 with n = F^-T N /
     * |F^-T N| (the current normal, Nanson's formula), t1 = F T1 made
     * orthogonal to n and normalised, t2 = n x t1. For F = I it is the
     * reference frame; for a rotation F = Q it is R0 Q^T, so a superposed
     * rigid rotation changes neither the local jump nor the local
     * traction. With @p derivative: (*derivative)[3 k + l] = dR / dF_kl
     * (zero for k or l >= dim). Throws std::invalid_argument for a
     * singular F.
     */
    Eigen::Matrix3d
    current_interface_frame(const Eigen::Matrix3d          &F,
                            const Eigen::Vector3d          &normal,
                            const unsigned int              dim,
                            std::array<Eigen::Matrix3d, 9> *derivative);

    /**
     * Parameters of every interface law. Defaults: the IM7/8552 interface of
     * NASA's CompDam_DGD DCB example (prm/dcb_im7_8552.prm).
     */
    struct InterfaceParameters
    {
      /// Normal (mode I) strength N (MPa).
      double normal_strength = 62.3;
      /// Shear (mode II) strength S (MPa), the same for both slip axes.
      double shear_strength = 92.3;
      /// Mode I fracture energy G_Ic (N/mm).
      double mode_I_energy = 0.277;
      /// Mode II fracture energy G_IIc (N/mm).
      double mode_II_energy = 0.788;
      /// Benzeggagh-Kenane exponent eta (dimensionless).
      double bk_exponent = 1.634;
      /**
       * Normal penalty Kn (N/mm^3): the elastic branch of the penalty-bond
       * law, the position of an extrinsic law's origin (see
       * ExtrinsicBilinearLaw) and the contact penalty on a closing gap for
       * all laws.
       */
      double normal_stiffness = 2e5;
      /**
       * Shear penalty Ks (N/mm^3): the elastic branch of the penalty-bond
       * law, an extrinsic law's origin and the stick stiffness of friction.
       * Default from Turon's relation Ks = Kn (G_Ic / G_IIc) (S / N)^2.
       */
      double shear_stiffness = 1.54e5;
      /**
       * Coulomb friction coefficient mu after full damage (dimensionless).
       * The sources above give none; 0.3 is a common ply-on-ply value for
       * carbon/epoxy: set it for the material at hand.
       */
      double friction_coefficient = 0.3;

      /**
       * Benzeggagh-Kenane critical energy (N/mm) for the mode mixity
       * B = G_II / (G_I + G_II) in [0, 1]:
       * G_c = G_Ic + (G_IIc - G_Ic) B^eta.
       */
      double
      critical_energy(const double mode_mixity) const;

      /// Throws std::invalid_argument naming the first invalid entry.
      void
      check() const;
    };

    /**
     * History of one interface point: a plain fixed-size struct, stored per
     * face quadrature point by the canonical side, shipped to ghosts and
     * transferred as n_doubles doubles (pack()/unpack()).
     */
    struct InterfaceState
    {
      /// Bonded, softening or failed; never goes back.
      InterfaceStatus status = InterfaceStatus::bonded;
      /// Damage d in [0, 1]; never decreases; 1 iff failed.
      double damage = 0.;
      /**
       * Largest effective opening reached (mm), the damage driver kappa.
       * Effective opening = lambda N / Kn, with lambda^2 = (Kn <d_n> / N)^2 +
       * (Ks |d_s| / S)^2 and d the jump measured from the law's origin: in
       * pure mode I it is the normal opening. lambda = 1 on the onset
       * surface of the undamaged penalty.
       */
      double max_effective_opening = 0.;
      /// Effective opening (mm) at onset: softening starts here.
      double onset_opening = 0.;
      /// Effective opening (mm) at which the traction reaches zero (d = 1).
      double final_opening = 0.;
      /**
       * Mode mixity B = G_II / (G_I + G_II) at onset (energy split of the
       * onset traction with the penalties), fixed from then on.
       */
      double mode_mixity = 0.;
      /// Benzeggagh-Kenane critical energy G_c(B) (N/mm), fixed at onset.
      double critical_energy = 0.;
      /// Jump at onset (mm), local frame.
      Eigen::Vector3d onset_jump = Eigen::Vector3d::Zero();
      /**
       * Traction at onset (MPa), local frame: the continuum coupling's
       * traction for an extrinsic law, K times the onset jump for the
       * penalty-bond law.
       */
      Eigen::Vector3d onset_traction = Eigen::Vector3d::Zero();
      /// Plastic (frictional) slip (mm) along t1, t2, measured from the
      /// law's origin; set to the slip at failure.
      Eigen::Vector2d plastic_slip = Eigen::Vector2d::Zero();
      /**
       * Energy dissipated by damage (N/mm), cumulative. A bilinear law ends
       * at G_c(B) (exactly for proportional openings after onset); brittle
       * release dissipates the elastic energy released at onset.
       */
      double dissipated_energy = 0.;
      /// Frictional work (N/mm), cumulative, >= 0.
      double friction_work = 0.;
      /**
       * Elastic energy (N/mm) the law holds at the instant an extrinsic law
       * takes over from the continuum coupling (0 for the penalty-bond law):
       * 1/2 t0 . K^-1 t0. Energy balance of every law: work done on the
       * point since the switch (int t . d jump) + onset_energy =
       * stored_energy + dissipated_energy + friction_work.
       */
      double onset_energy = 0.;
      /// Elastic energy stored at the last update (N/mm).
      double stored_energy = 0.;
      /// Jump of the last update (mm), local frame.
      Eigen::Vector3d jump = Eigen::Vector3d::Zero();
      /**
       * Extrinsic laws with deferred onset: the last update found the
       * bonded point on the onset surface; onset_jump and onset_traction
       * hold that jump and the intact traction, and initiate_pending()
       * starts the law once the step has converged. Not packed (it lives
       * between an update and the commit of the step).
       */
      bool onset_pending = false;
      /// Traction of the last update (MPa), local frame.
      Eigen::Vector3d traction = Eigen::Vector3d::Zero();
      /// Contact status of the last update.
      ContactStatus contact = ContactStatus::none;
      /**
       * Softening branch of the last update (InterfaceResponse::branch;
       * loading for a point initiated at the commit). Not packed; the
       * solver starts the next step's held branches from it.
       */
      SofteningBranch branch = SofteningBranch::automatic;

      /// Number of doubles written by pack().
      static constexpr unsigned int n_doubles = 1 + 1 + 1 + 1 + 1 + 1 + 1 + 3 +
                                                3 + 2 + 1 + 1 + 1 + 1 + 3 + 3 +
                                                1 + 1 + 1;

      /// Write the state into data[0 .. n_doubles).
      void
      pack(double *data) const;

      /// Read the state from data[0 .. n_doubles).
      void
      unpack(const double *data);

      /// True once the point is fully damaged.
      bool
      failed() const
      {
        return status == InterfaceStatus::failed;
      }
    };

    /**
     * Result of one interface point update (local frame).
     */
    struct InterfaceResponse
    {
      /// Traction (MPa).
      Eigen::Vector3d traction = Eigen::Vector3d::Zero();
      /// Algorithmic tangent d traction / d jump (N/mm^3), unsymmetric.
      Eigen::Matrix3d tangent = Eigen::Matrix3d::Zero();
      /**
       * False only for an extrinsic law whose point is still bonded: the law
       * carries nothing (traction and tangent zero) and the caller keeps the
       * continuum coupling at this point.
       */
      bool active = true;
      /// False on non-finite input (then new state = old state, zero
      /// traction and tangent); the laws are closed form otherwise.
      bool converged = true;
      /// True if softening started (or brittle release happened) in this
      /// update.
      bool onset = false;
      /// True if the point became fully damaged in this update.
      bool failed = false;
      /// Status after the update.
      InterfaceStatus status = InterfaceStatus::bonded;
      /// Contact status after the update.
      ContactStatus contact = ContactStatus::none;
      /// Elastic energy stored after the update (N/mm).
      double stored_energy = 0.;
      /**
       * Branch of a point that was softening before the update; automatic
       * for points that were bonded or failed before it.
       */
      SofteningBranch branch = SofteningBranch::automatic;
    };

    /**
     * Interface of a local interface law (doc/theory/interface_laws.md, eqs.
     * (I.2)-(I.5)): jump and history in, traction, tangent and history out, in
     * the local frame (see the conventions above). Implementations are const
     * and hold no mutable data, hence safe to call from many threads.
     *
     * Common to every law:
     * - Onset criterion (<t_n>/N)^2 + (|t_s|/S)^2 >= 1 (onset_index()).
     * - A closing gap (g_n < 0 from the law's origin) carries the penalty
     *   contact traction Kn g_n in every state; tension is never transmitted
     *   by a failed point.
     * - After full damage: Coulomb friction with a stick/slip return map
     *   (backward Euler) on the slip measured from the plastic slip: trial
     *   t_s = Ks (s - s_p), admissible while |t_s| <= mu Kn <-g_n>; the
     *   plastic slip follows the slip while the gap is open. Consistent
     *   tangent (slip: d t_s / d s = mu p Ks / |t_trial| (I - m m^T),
     *   d t_s / d g_n = -mu Kn m, m = t_trial / |t_trial|).
     * - Mode mixity is fixed at onset from the energy split of the onset
     *   traction: B = (|t_s|^2 / Ks) / (<t_n>^2 / Kn + |t_s|^2 / Ks).
     * - Damage is not coupled to friction: friction acts only once d = 1
     *   (before, shear softens whatever the normal pressure).
     */
    class InterfaceLaw
    {
    public:
      /// Checks the parameters (InterfaceParameters::check()).
      explicit InterfaceLaw(const InterfaceParameters &parameters);

      virtual ~InterfaceLaw() = default;

      /**
       * Update from the converged @p old_state to the total local jump
       * @p jump (mm). Writes the new history into @p new_state (which must
       * not alias @p old_state).
       */
      virtual InterfaceResponse
      update(const Eigen::Vector3d &jump,
             const InterfaceState  &old_state,
             InterfaceState        &new_state) const = 0;

      /**
       * True if the law starts at onset from the continuum coupling's
       * traction (bilinear, brittle); false for the penalty-bond law, which
       * carries every state itself and detects onset inside update().
       */
      virtual bool
      extrinsic() const = 0;

      /**
       * Extrinsic laws: start the law at a bonded point whose continuum
       * coupling carries the local traction @p traction (MPa) at the jump
       * @p jump (mm); normally called once onset_reached(traction). Sets the
       * onset data, the origin and the onset energy in @p state. The
       * penalty-bond law throws std::logic_error (its onset is part of
       * update()).
       */
      virtual void
      initiate(const Eigen::Vector3d &jump,
               const Eigen::Vector3d &traction,
               InterfaceState        &state) const;

      /// Short name ("penalty bond", "bilinear", "brittle").
      virtual std::string
      name() const = 0;

      /**
       * The face loop's call: for an extrinsic law at a bonded point, test
       * onset with the continuum coupling's local traction
       * @p intact_traction (MPa) at this jump; below onset return an
       * inactive response (new state = old state with the jump recorded),
       * at onset initiate() and update(). Every other case is update().
       *
       * With @p defer_onset the law is not started inside the update: a
       * point on the onset surface stays bonded (inactive response) with
       * onset_pending set, and initiate_pending() starts it after the step
       * has converged. The onset then depends only on converged states, not
       * on the Newton iterates (which made Newton cycle in mode II, and made
       * 1 and 2 ranks differ through the linear-solver round-off); the
       * price is an onset up to one load increment late.
       */
      InterfaceResponse
      update_with_onset_check(
        const Eigen::Vector3d &jump,
        const Eigen::Vector3d &intact_traction,
        const InterfaceState  &old_state,
        InterfaceState        &new_state,
        const bool             defer_onset = false,
        const SofteningBranch  branch      = SofteningBranch::automatic) const;

      /**
       * update() with a softening point held on @p branch (automatic:
       * update() itself). Points that are bonded or failed in
       * @p old_state ignore @p branch.
       */
      InterfaceResponse
      update_on_branch(const Eigen::Vector3d &jump,
                       const InterfaceState  &old_state,
                       InterfaceState        &new_state,
                       const SofteningBranch  branch) const;

      /**
       * The branch the law itself picks at @p jump for a point softening
       * in @p old_state, with the loading/unloading decision made with the
       * relative hysteresis @p tolerance about the largest opening (so a
       * held branch that agrees up to round-off is kept): automatic if
       * the point is not softening in @p old_state.
       */
      SofteningBranch
      branch_of(const Eigen::Vector3d &jump,
                const InterfaceState  &old_state,
                const SofteningBranch  held,
                const double           tolerance) const;

      /**
       * Start the law at a point whose deferred onset is pending (see
       * InterfaceState::onset_pending): initiate() with the recorded onset
       * jump and traction. Returns true if it did.
       */
      bool
      initiate_pending(InterfaceState &state) const;

      /**
       * Quadratic stress criterion (<t_n>/N)^2 + (|t_s|/S)^2 of a local
       * traction (MPa): 1 at onset; compression does not count.
       */
      double
      onset_index(const Eigen::Vector3d &traction) const;

      /// onset_index(traction) >= 1.
      bool
      onset_reached(const Eigen::Vector3d &traction) const;

      /**
       * The jump (mm) at which the law's traction-separation relation has
       * its origin (zero traction, zero stored energy): 0 for the
       * penalty-bond law; onset_jump - K^-1 onset_traction for an extrinsic
       * law once initiated.
       */
      Eigen::Vector3d
      origin(const InterfaceState &state) const;

      /**
       * The jump (mm) at which a failed point's contact and friction are
       * measured: the slip from origin(), the normal gap from the onset
       * jump (extrinsic laws; shifted by t0_n / Kn if the onset traction
       * was compressive, so that compression stays continuous), not from
       * origin(), which would let faces that failed in tension
       * interpenetrate by t0_n / Kn before touching.
       */
      Eigen::Vector3d
      contact_origin(const InterfaceState &state) const;

      /// Effective opening (mm) of @p jump for @p state (see
      /// InterfaceState::max_effective_opening).
      double
      effective_opening(const Eigen::Vector3d &jump,
                        const InterfaceState  &state) const;

      /// A fresh, bonded state.
      InterfaceState
      initial_state() const;

      /**
       * A failed state (contact and friction only) with its origin at zero
       * jump, e.g. for contact pairs between open surfaces.
       */
      InterfaceState
      failed_state() const;

      /// The parameters.
      const InterfaceParameters &
      get_parameters() const;

    protected:
      /**
       * Set the onset data of @p state for an onset point at @p delta0 (mm,
       * from the origin) with lambda0 = its effective opening / (N/Kn);
       * fail the point at once (dissipating the released elastic energy)
       * if @p brittle or if the bilinear triangle cannot hold G_c
       * (G_c <= elastic energy at onset: penalties too soft). Returns true
       * if the point failed.
       */
      bool
      start_softening(const Eigen::Vector3d &delta0,
                      const double           lambda0,
                      const bool             brittle,
                      InterfaceState        &state) const;

      /**
       * Bilinear damage update for @p delta measured from the origin, from
       * a bonded (penalty-bond law only) or softening @p old_state.
       */
      InterfaceResponse
      damage_update(const Eigen::Vector3d &delta,
                    const InterfaceState  &old_state,
                    InterfaceState        &new_state,
                    const SofteningBranch  branch) const;

      /// Contact and friction of a failed point for @p delta from the
      /// origin; friction work is added to @p new_state.

      /// @p delta (jump from the origin, mm) with its normal component
      /// replaced by the geometric gap (jump), for contact after failure.
      Eigen::Vector3d
      contact_jump(const Eigen::Vector3d &delta,
                   const InterfaceState  &state) const;

      InterfaceResponse
      contact_update(const Eigen::Vector3d &delta,
                     const InterfaceState  &old_state,
                     InterfaceState        &new_state) const;

      /// Checks finiteness, dispatches on the status, records the jump,
      /// traction and energy in @p new_state.
      InterfaceResponse
      common_update(
        const Eigen::Vector3d &jump,
        const InterfaceState  &old_state,
        InterfaceState        &new_state,
        const SofteningBranch  branch = SofteningBranch::automatic) const;

      /// lambda of a jump from the origin (dimensionless).
      double
      lambda(const Eigen::Vector3d &delta) const;

      InterfaceParameters parameters;
      /// Kn, Ks (N/mm^3).
      double Kn, Ks;
      /// (Kn/N)^2, (Ks/S)^2 (1/mm^2).
      double a_n, a_s;
      /// N / Kn (mm): effective opening per unit lambda.
      double length;
    };

    /// Creates a law from its parameters (which it checks).
    using InterfaceLawCreator = std::function<std::unique_ptr<InterfaceLaw>(
      const InterfaceParameters &parameters)>;

    /**
     * The laws of the interlaminar faces by their name in the input
     * (Discrete elements/Interlaminar/Law, after "intact"), in the order
     * of that entry's Selection and help text, each with its description
     * for the help text. The list of laws is in interface_law.cc: adding a
     * law is one new header and source (a class derived from InterfaceLaw)
     * and one line there.
     */
    const Registry<InterfaceLawCreator> &
    interface_law_registry();

    /**
     * The law registered as @p name ("bilinear", "brittle", "penalty
     * bond"), parameters checked; throws std::invalid_argument naming the
     * registered laws for an unknown name.
     */
    std::unique_ptr<InterfaceLaw>
    create_interface_law(const std::string         &name,
                         const InterfaceParameters &parameters);
    /** @} */
  } // namespace interface
} // namespace plyfrac

#endif
