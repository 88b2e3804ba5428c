#ifndef plyfrac_material_frame_rotation_h
#define plyfrac_material_frame_rotation_h

#include <plyfrac/material/elastic_constants.h>

namespace plyfrac
{
  namespace material
  {
    /**
     * Rotation between a ply (material) frame and the global frame.
     * R has the ply axes as columns, expressed in global coordinates:
     * R.col(0) = fibre direction, R.col(1) = in-plane transverse,
     * R.col(2) = through-thickness normal.
     *
     * stress_to_global(R) returns T with sigma_global = T sigma_ply for
     * Voigt stress vectors; strain_to_ply(R) = T^T maps engineering strain
     * from global to ply frame, eps_ply = T^T eps_global, so that
     * C_global = T C_ply T^T.
     */
    Matrix6
    stress_to_global(const Eigen::Matrix3d &R);

    /// C_global = T C_ply T^T with T = stress_to_global(R) (MPa).
    Matrix6
    rotate_stiffness_to_global(const Matrix6 &C_ply, const Eigen::Matrix3d &R);
  } // namespace material
} // namespace plyfrac

#endif
