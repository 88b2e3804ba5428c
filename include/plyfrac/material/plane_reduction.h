#ifndef plyfrac_material_plane_reduction_h
#define plyfrac_material_plane_reduction_h

#include <plyfrac/material/elastic_constants.h>

namespace plyfrac
{
  namespace material
  {
    /**
     * Kinematic assumption of a model: a 3-D solid, or a 2-D cross-section
     * in the x-y plane with the width along z, either in plane strain
     * (eps_zz = 0) or in plane stress (sigma_zz = 0, sigma_yz = sigma_zx =
     * 0).
     */
    enum class PlaneAssumption
    {
      three_dimensional,
      plane_strain,
      plane_stress
    };

    /**
     * In-plane stiffness (MPa), Voigt order (xx, yy, xy) with engineering
     * shear, of a global 3-D stiffness @p C (Voigt xx, yy, zz, xy, yz, zx):
     * the in-plane block for plane strain, the static condensation of the
     * out-of-plane stresses for plane stress.
     */
    Eigen::Matrix3d
    reduce_to_plane(const Matrix6 &C, const PlaneAssumption assumption);

    /**
     * Full 3-D strain (global Voigt) from the in-plane strain (xx, yy, xy):
     * out-of-plane strains zero in plane strain, or those that make the
     * out-of-plane stresses vanish in plane stress.
     */
    Vector6
    expand_in_plane_strain(const Matrix6         &C,
                           const PlaneAssumption  assumption,
                           const Eigen::Vector3d &in_plane_strain);
  } // namespace material
} // namespace plyfrac

#endif
