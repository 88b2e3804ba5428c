#include <plyfrac/material/plane_reduction.h>

namespace plyfrac
{
  namespace material
  {
    namespace
    {
      // Global Voigt indices of the in-plane and out-of-plane components.
      constexpr unsigned int in_plane[3]     = {0, 1, 3};
      constexpr unsigned int out_of_plane[3] = {2, 4, 5};
    } // namespace



    Eigen::Matrix3d
    reduce_to_plane(const Matrix6 &C, const PlaneAssumption assumption)
    {
      Eigen::Matrix3d C_ii, C_io, C_oo;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          {
            C_ii(a, b) = C(in_plane[a], in_plane[b]);
            C_io(a, b) = C(in_plane[a], out_of_plane[b]);
            C_oo(a, b) = C(out_of_plane[a], out_of_plane[b]);
          }
      if (assumption != PlaneAssumption::plane_stress)
        return C_ii;
      const Eigen::Matrix3d reduced =
        C_ii - C_io * C_oo.ldlt().solve(C_io.transpose());
      return 0.5 * (reduced + reduced.transpose());
    }



    Vector6
    expand_in_plane_strain(const Matrix6         &C,
                           const PlaneAssumption  assumption,
                           const Eigen::Vector3d &in_plane_strain)
    {
      Vector6 eps = Vector6::Zero();
      for (unsigned int a = 0; a < 3; ++a)
        eps(in_plane[a]) = in_plane_strain(a);
      if (assumption == PlaneAssumption::plane_stress)
        {
          Eigen::Matrix3d C_oi, C_oo;
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              {
                C_oi(a, b) = C(out_of_plane[a], in_plane[b]);
                C_oo(a, b) = C(out_of_plane[a], out_of_plane[b]);
              }
          const Eigen::Vector3d eps_out =
            -C_oo.ldlt().solve(C_oi * in_plane_strain);
          for (unsigned int a = 0; a < 3; ++a)
            eps(out_of_plane[a]) = eps_out(a);
        }
      return eps;
    }
  } // namespace material
} // namespace plyfrac
