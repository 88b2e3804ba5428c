#include <plyfrac/material/frame_rotation.h>

namespace plyfrac
{
  namespace material
  {
    namespace
    {
      // Voigt index -> tensor index pair: 11, 22, 33, 12, 23, 31.
      constexpr unsigned int voigt_i[6] = {0, 1, 2, 0, 1, 2};
      constexpr unsigned int voigt_j[6] = {0, 1, 2, 1, 2, 0};
    } // namespace



    Matrix6
    stress_to_global(const Eigen::Matrix3d &R)
    {
      // sigma_global_ij = R_ia R_jb sigma_ply_ab; a shear column (a,b)
      // collects both (a,b) and (b,a).
      Matrix6 T;
      for (unsigned int I = 0; I < 6; ++I)
        for (unsigned int J = 0; J < 6; ++J)
          {
            const unsigned int i = voigt_i[I], j = voigt_j[I];
            const unsigned int a = voigt_i[J], b = voigt_j[J];
            T(I, J) = R(i, a) * R(j, b);
            if (J >= 3)
              T(I, J) += R(i, b) * R(j, a);
          }
      return T;
    }



    Matrix6
    rotate_stiffness_to_global(const Matrix6 &C_ply, const Eigen::Matrix3d &R)
    {
      const Matrix6 T = stress_to_global(R);
      Matrix6       C = T * C_ply * T.transpose();
      return 0.5 * (C + C.transpose());
    }
  } // namespace material
} // namespace plyfrac
