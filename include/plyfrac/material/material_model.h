#ifndef plyfrac_material_material_model_h
#define plyfrac_material_material_model_h

#include <plyfrac/material/elastic_constants.h>

#include <array>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace material
  {
    /**
     * Failure mode of a material point, chosen once, at the onset of
     * softening (doc/theory/material.md, section 5, "regularise per failure
     * mode"). The numeric values are stored in MaterialState::failure_mode and
     * shipped through pack()/unpack(): do not renumber.
     */
    enum class FailureMode : unsigned int
    {
      none               = 0,
      fibre_tension      = 1,
      fibre_compression  = 2,
      matrix_tension     = 3,
      matrix_compression = 4,
      shear              = 5,
      /// Rankine: maximum principal stress.
      principal_stress = 6
    };

    /// Human readable name of a failure mode ("fibre tension", ...).
    std::string
    failure_mode_name(const FailureMode mode);

    /**
     * History of one material point: a plain fixed-size struct that the mesh
     * layer stores per quadrature point, transfers on refinement and ships
     * through MPI as n_doubles doubles (pack()/unpack()). All tensors are in
     * the ply frame, Voigt order (11, 22, 33, 12, 23, 31), engineering shear.
     */
    struct MaterialState
    {
      /// Plastic strain (dimensionless, engineering shear).
      Vector6 plastic_strain = Vector6::Zero();
      /// Stress of the last converged update (MPa), ply frame.
      Vector6 stress = Vector6::Zero();
      /**
       * Internal variable: equivalent plastic strain kappa (Hoffman,
       * dkappa = sqrt(2/3) dlambda |a|, dimensionless), or the largest
       * effective principal stress reached (Rankine, MPa).
       */
      double kappa = 0.;
      /// Softening factor s in [s_res, 1] (Hoffman); 1 - damage (Rankine).
      double softening = 1.;
      /// FailureMode as unsigned int; 0 while no softening has started.
      unsigned int failure_mode = 0;
      /// Failure index f = (1/2 s^T P0 s + s^T p0)/sigma0^2 (1 at yield).
      double failure_index = 0.;
      /// Position on the softening branch: 0 at the peak, 1 fully softened.
      double fracture_indicator = 0.;
      /// True once fracture_indicator reached the model's crack limit.
      bool cracked = false;
      /// Dissipated energy density (mJ/mm^3 = MPa).
      double dissipated_energy = 0.;
      /// Rankine: scalar damage d in [0, 1).
      double damage = 0.;
      /// Crack normal fixed at the onset of softening (ply frame, unit).
      Eigen::Vector3d crack_normal = Eigen::Vector3d::Zero();
      /**
       * Crack-band width h (mm) fixed by the mesh layer at the onset of
       * softening (the cell's extent along the crack normal); 0 before.
       * The material models take h as an argument and never change it.
       */
      double band_width = 0.;
      /**
       * Smeared crack: opening vector w of the crack (mm), ply frame; the
       * crack strain is sym(n (x) w) / h (doc/theory/material.md, section 8),
       * sym(b (x) w) / h in a cell with an embedded crack.
       */
      Eigen::Vector3d crack_opening = Eigen::Vector3d::Zero();
      /**
       * Smeared crack: normal and shear strengths N*, S* (MPa) of the crack,
       * fixed at the onset so that the onset traction lies on its criterion.
       */
      double crack_normal_strength = 0.;
      double crack_shear_strength  = 0.;
      /// Smeared crack: +1 if the crack opens in tension, -1 if it crushes.
      double crack_sign = 1.;
      /**
       * Smeared crack embedded in a cell (doc/theory/material.md, section
       * 8, "Embedded in its cell"): the vector b (ply frame, dimensionless)
       * of the crack strain sym(b (x) w) / h, b = h grad(phi) at this
       * point, phi the cell's nodal split across the crack. Zero for the
       * plain band, where b = n.
       */
      Eigen::Vector3d crack_strain_direction = Eigen::Vector3d::Zero();
      /**
       * Smeared crack embedded in a cell: a point of the crack's plane (mm,
       * model frame), set by the mesh layer with crack_strain_direction;
       * the material models never read it.
       */
      Eigen::Vector3d crack_point = Eigen::Vector3d::Zero();

      /// Number of doubles written by pack().
      static constexpr unsigned int n_doubles =
        6 + 6 + 1 + 1 + 1 + 1 + 1 + 1 + 1 + 1 + 3 + 1 + 3 + 1 + 1 + 1 + 3 + 3;

      /// Write the state into data[0 .. n_doubles).
      void
      pack(double *data) const;

      /// Read the state from data[0 .. n_doubles).
      void
      unpack(const double *data);

      /// The failure mode as enum.
      FailureMode
      mode() const
      {
        return static_cast<FailureMode>(failure_mode);
      }
    };

    /**
     * What a crack of one failure mode is made of (doc/theory/material.md,
     * section 8): the strengths and energies of its normal (mode I) and
     * sliding (mode II) parts, the moduli that bound the band width, and
     * whether it opens (+1) or crushes (-1) along its normal.
     */
    struct CrackProperties
    {
      /// Normal strength N (MPa).
      double normal_strength = 0.;
      /// Shear strength S (MPa).
      double shear_strength = 0.;
      /// Mode I fracture energy G_I (N/mm).
      double mode_I_energy = 0.;
      /// Mode II fracture energy G_II (N/mm).
      double mode_II_energy = 0.;
      /// Uniaxial modulus across the crack (MPa).
      double normal_modulus = 0.;
      /// Shear modulus of sliding on the crack (MPa).
      double shear_modulus = 0.;
      /// +1: the crack opens in tension; -1: it crushes in compression.
      double sign = 1.;
    };

    /**
     * Result of one material point update (ply frame).
     */
    struct MaterialResponse
    {
      /// Stress (MPa).
      Vector6 stress = Vector6::Zero();
      /// Algorithmic tangent d stress / d strain (MPa); not symmetric while
      /// the softening factor varies.
      Matrix6 tangent = Matrix6::Zero();
      /// False if the return map failed even after sub-stepping; the stress
      /// and state are then those of the old state (never NaN).
      bool converged = true;
      /// Local Newton iterations, summed over sub-steps.
      unsigned int iterations = 0;
      /// Number of sub-steps used (1 = none).
      unsigned int substeps = 1;
      /// Empty when converged; otherwise why the update failed.
      std::string failure_reason;
    };

    /**
     * Interface of a ply material point model: strain in, stress + tangent +
     * history out; no mesh. Everything is in the ply frame (1 = fibre, 2 =
     * in-plane transverse, 3 = thickness); the caller rotates (see
     * frame_rotation.h). Units N, mm, MPa. Implementations are stateless
     * and const, hence safe to call from many threads.
     */
    class MaterialModel
    {
    public:
      virtual ~MaterialModel() = default;

      /**
       * Update from the converged @p old_state to the total ply strain
       * @p total_strain_ply (dimensionless, engineering shear). Writes the
       * new history into @p new_state (may alias nothing else).
       * @p characteristic_length_mm is the crack-band width h of the cell
       * (mm), used to regularise softening.
       */
      virtual MaterialResponse
      update(const Vector6       &total_strain_ply,
             const MaterialState &old_state,
             MaterialState       &new_state,
             const double         characteristic_length_mm) const = 0;

      /**
       * The stress-only fast path of update() (issue 18): if the point
       * stays elastic from @p old_state under @p total_strain_ply, writes
       * @p new_state and the ply stress @p stress (MPa) exactly as update()
       * would, bit for bit, and returns true; otherwise returns false and
       * writes nothing (the caller then calls update()). The default has
       * no fast path.
       */
      virtual bool
      update_elastic(const Vector6       &total_strain_ply,
                     const MaterialState &old_state,
                     MaterialState       &new_state,
                     const double         characteristic_length_mm,
                     Vector6             &stress) const;

      /**
       * update() with the crack normal of a softening onset imposed
       * (@p onset_normal, ply frame, unit): models that open a crack in the
       * step use it instead of their own rule (the mesh layer's acoustic
       * tensor rule, or a normal frozen over a step's iterates). The default
       * ignores it.
       */
      virtual MaterialResponse
      update_with_onset_normal(const Vector6         &total_strain_ply,
                               const MaterialState   &old_state,
                               MaterialState         &new_state,
                               const double           characteristic_length_mm,
                               const Eigen::Vector3d &onset_normal) const;

      /**
       * True if the model fixes the crack normal itself at the onset of
       * softening (the smeared crack); the mesh layer then leaves
       * MaterialState::crack_normal alone.
       */
      virtual bool
      places_cracks() const;

      /**
       * The crack a failure in @p mode opens (criterion models: Hoffman,
       * Rankine); zero strengths for models that do not crack.
       */
      virtual CrackProperties
      crack_properties(const FailureMode mode) const;

      /// Failure mode of an onset stress (MPa); none unless overridden.
      virtual FailureMode
      onset_mode(const Vector6 &stress) const;

      /**
       * Crack normal (ply frame, unit) of an onset stress (MPa) in @p mode
       * by the model's own rule: the fibre rule of material::crack_plane_normal
       * for ply criteria, the major principal direction for Rankine.
       */
      virtual Eigen::Vector3d
      onset_normal(const FailureMode mode, const Vector6 &stress) const;

      /**
       * onset_normal() restricted to the plane spanned by the orthonormal
       * ply-frame vectors @p u, @p v (a 2-D model's plane); the in-plane
       * part of onset_normal() unless overridden.
       */
      virtual Eigen::Vector3d
      onset_normal_in_plane(const FailureMode      mode,
                            const Vector6         &stress,
                            const Eigen::Vector3d &u,
                            const Eigen::Vector3d &v) const;

      /**
       * The tangent (MPa) whose acoustic tensor gives the localisation
       * direction at an onset stress (the softening tangent of the
       * criterion); the elastic stiffness unless overridden.
       */
      virtual Matrix6
      localisation_tangent(const Vector6    &stress,
                           const FailureMode mode,
                           const double      h) const;

      /**
       * The stress (MPa, ply frame) at which a step from @p old_state to
       * @p total_strain_ply meets the failure surface; the old stress unless
       * overridden.
       */
      virtual Vector6
      onset_stress(const Vector6       &total_strain_ply,
                   const MaterialState &old_state) const;

      /// Elastic stiffness C (MPa), ply frame.
      virtual Matrix6
      elastic_stiffness() const = 0;

      /// Failure index of a stress (MPa), 1 at first failure.
      virtual double
      failure_index(const Vector6 &stress) const = 0;

      /// A fresh, undamaged state.
      virtual MaterialState
      initial_state() const;

      /**
       * Largest cell size h (mm) for which softening in @p mode can be
       * regularised without snap-back at the material point: 2 E Gf / f^2
       * (doc/theory/material.md, section 5). Infinity for models without
       * softening.
       */
      virtual double
      max_characteristic_length(const FailureMode mode) const;

      /// True if @p h (mm) exceeds max_characteristic_length(mode): warn.
      bool
      cell_too_large(const double h, const FailureMode mode) const;

      /**
       * Fibre-based crack normal (ply frame, unit): across the fibres (e1)
       * when a fibre mode governs, otherwise in the 2-3 plane so that the
       * crack plane contains the fibres (doc/theory/material.md, section 7,
       * crack direction (a)).
       */
      virtual Eigen::Vector3d
      fibre_crack_normal(const MaterialState &state) const;

      /**
       * Acoustic-tensor crack normal (ply frame, unit): the n minimising
       * det(n.D.n) for the tangent @p tangent (MPa), doc/theory/material.md,
       * section 7(b), crack direction (b); 3-D sweep + Newton on the sphere.
       */
      virtual Eigen::Vector3d
      acoustic_crack_normal(const Matrix6 &tangent) const;

      /// Short name ("linear elastic", "Hoffman", "Rankine").
      virtual std::string
      name() const = 0;

      /**
       * True if the model has a history (plasticity, damage): the mesh
       * layer then stores a MaterialState per quadrature point. True unless
       * overridden.
       */
      virtual bool
      inelastic() const;

      /**
       * The failure modes in which the model softens, each checked against
       * max_characteristic_length() (cell size warnings); none unless
       * overridden.
       */
      virtual std::vector<FailureMode>
      failure_modes() const;
    };

    /**
     * Result of solve_mixed_control(), in global coordinates.
     */
    struct MixedControlResult
    {
      /// Global strain: prescribed entries as given, free ones solved.
      Vector6 strain = Vector6::Zero();
      /// Global stress (MPa); free entries are zero to the tolerance.
      Vector6 stress = Vector6::Zero();
      /**
       * Condensed tangent (MPa) d sigma_p / d eps_p on the prescribed
       * entries (Schur complement of the free ones); rows and columns of the
       * free entries are zero.
       */
      Matrix6 tangent = Matrix6::Zero();
      /// Response of the last ply-frame update.
      MaterialResponse ply_response;
      /// True if the free stresses vanished to the tolerance.
      bool converged = false;
      /// Newton iterations on the free strains.
      unsigned int iterations = 0;
      /// max |sigma_free| (MPa) after each iteration (0 = initial guess).
      std::vector<double> residuals;
    };

    /**
     * Mixed strain/stress control of one material point. @p R has the ply
     * axes as columns in global coordinates (frame_rotation.h). Entries of
     * @p strain_global with prescribed[i] == true are imposed; the others
     * are the starting guess of the free strains, found by Newton with the
     * model's tangent so that their global stresses vanish (|sigma_free| <=
     * tolerance_MPa). Used for plane stress in 2-D (prescribed xx, yy, xy)
     * and for uniaxial-stress tests (prescribed xx only).
     */
    MixedControlResult
    solve_mixed_control(const MaterialModel       &model,
                        const Eigen::Matrix3d     &R,
                        const Vector6             &strain_global,
                        const std::array<bool, 6> &prescribed,
                        const MaterialState       &old_state,
                        MaterialState             &new_state,
                        const double               characteristic_length_mm,
                        const double               tolerance_MPa  = 1e-9,
                        const unsigned int         max_iterations = 30,
                        const Eigen::Vector3d     *onset_normal   = nullptr);
  } // namespace material
} // namespace plyfrac

#endif
