#ifndef plyfrac_material_crack_direction_h
#define plyfrac_material_crack_direction_h

#include <plyfrac/material/material_model.h>

namespace plyfrac
{
  namespace material
  {
    /**
     * Fibre-based crack normal (doc/theory/material.md, section 7(a)),
     * ply frame: e1 (crack across the fibres) for the fibre modes; otherwise
     * the crack plane contains the fibres and its normal is the direction in
     * the 2-3 plane of the largest normal traction of @p stress_ply (MPa),
     * or, if that traction is not tensile, of the largest transverse shear
     * traction. Unit vector.
     */
    Eigen::Vector3d
    fibre_crack_normal(const FailureMode mode, const Vector6 &stress_ply);

    /// Strengths (MPa) that weigh the tractions on a candidate crack plane.
    struct CrackPlaneStrengths
    {
      /// Normal strengths of planes with normal e2 and e3.
      double Yt = 66.5, Zt = 66.5;
      /// Longitudinal shear strengths of planes with normal e2 and e3.
      double S12 = 133.7, S31 = 133.7;
      /// Transverse shear strength (2-3).
      double S23 = 133.7;
    };

    /**
     * Failure-plane crack normal (doc/theory/material.md, section 7(a)),
     * ply frame: e1 (crack across the fibres) for the fibre modes; otherwise
     * the plane contains the fibres and its normal n = (0, cos t, sin t)
     * maximises the traction measure
     *   F(t) = (<t_n>/Y(t))^2 + (t_L/S_L(t))^2 + (t_T/S23)^2
     * of the stress @p stress_ply (MPa): t_n the normal traction, t_L the
     * longitudinal and t_T the transverse shear traction, Y(t) = Yt c^2 +
     * Zt s^2, S_L(t) = S12 c^2 + S31 s^2 (the action plane of Puck or LaRC
     * without friction). The in-plane normal e2 is kept unless a tilted
     * plane has F above F(e2) / 0.9: a crack tilts through the thickness
     * only where the through-thickness tractions are what fails. Unit
     * vector.
     */
    Eigen::Vector3d
    crack_plane_normal(const FailureMode          mode,
                       const Vector6             &stress_ply,
                       const CrackPlaneStrengths &strengths);

    /**
     * The same rule with the normal restricted to the plane spanned by the
     * orthonormal ply-frame vectors @p u, @p v (a 2-D model's plane): a
     * fibre crack's normal is the fibre direction's part in the plane; a
     * matrix crack's normal is the in-plane direction across the fibres
     * when the fibres lie in the plane, otherwise (fibres across the plane)
     * the in-plane direction that maximises F.
     */
    Eigen::Vector3d
    crack_plane_normal_in_plane(const FailureMode          mode,
                                const Vector6             &stress_ply,
                                const CrackPlaneStrengths &strengths,
                                const Eigen::Vector3d     &u,
                                const Eigen::Vector3d     &v);

    /**
     * Acoustic tensor A_jk(n, m) = n_i D_ijkl m_l (MPa) of a Voigt tangent
     * @p D (engineering shear, so D_ijkl = D(voigt(ij), voigt(kl))).
     */
    Eigen::Matrix3d
    acoustic_tensor(const Matrix6         &D,
                    const Eigen::Vector3d &n,
                    const Eigen::Vector3d &m);

    /// Normal of a localisation analysis and det A(n) there (MPa^3 in 3-D,
    /// MPa^2 in 2-D).
    struct AcousticNormal
    {
      Eigen::Vector3d normal      = Eigen::Vector3d::UnitX();
      double          determinant = 0.;
    };

    /**
     * 2-D acoustic-tensor normal in the plane spanned by the orthonormal
     * vectors @p u, @p v (same frame as @p D): n = cos(t) u + sin(t) v
     * minimising det of the 2x2 in-plane acoustic tensor [u v]^T A(n) [u v].
     * Closed form: with n ~ u + t v the determinant is P4(t)/(1+t^2)^2 for a
     * quartic P4, its stationary points are the real roots of
     * P4'(1+t^2) - 4 t P4 (a quartic; companion matrix), plus t = infinity.
     * Pass the plane-stress condensed tangent for plane stress.
     */
    AcousticNormal
    acoustic_normal_2d(const Matrix6         &D,
                       const Eigen::Vector3d &u,
                       const Eigen::Vector3d &v);

    /**
     * 3-D acoustic-tensor normal: sweep of the unit hemisphere with step
     * @p sweep_step_degrees, then Newton on the sphere (finite-difference
     * gradient and Hessian in the tangent plane) from the best point.
     */
    AcousticNormal
    acoustic_normal_3d(const Matrix6 &D, const double sweep_step_degrees = 3.);
  } // namespace material
} // namespace plyfrac

#endif
