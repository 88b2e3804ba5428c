#ifndef plyfrac_material_elastic_constants_h
#define plyfrac_material_elastic_constants_h

#include <Eigen/Dense>

#include <string>

namespace plyfrac
{
  namespace material
  {
    /// 6x6 matrix in Voigt order (11, 22, 33, 12, 23, 31), engineering shear.
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
    /// 6-vector in Voigt order (11, 22, 33, 12, 23, 31).
    using Vector6 = Eigen::Matrix<double, 6, 1>;

    /**
     * Orthotropic elastic constants of a ply in its material frame:
     * 1 = fibre, 2 = in-plane transverse, 3 = through the thickness.
     * Moduli in MPa; Poisson ratios nu_ij = -eps_j / eps_i under uniaxial
     * stress along i (so nu_ij / E_i = nu_ji / E_j).
     */
    struct OrthotropicElasticConstants
    {
      double E1   = 146800.;
      double E2   = 11400.;
      double E3   = 11400.;
      double G12  = 6184.;
      double G13  = 6184.;
      double G23  = 4380.;
      double nu12 = 0.3;
      double nu13 = 0.3;
      double nu23 = 0.3;

      /**
       * Transversely isotropic constants (isotropic in the 2-3 plane
       * apart from G23, which is entered independently unless negative,
       * in which case G23 = E2 / (2 (1 + nu23))).
       */
      static OrthotropicElasticConstants
      transversely_isotropic(const double E1,
                             const double E2,
                             const double G12,
                             const double nu12,
                             const double nu23,
                             const double G23 = -1.);

      /// Compliance S (1/MPa), eps = S sigma.
      Matrix6
      compliance() const;

      /// Stiffness C = S^{-1} (MPa). Calls check() first.
      Matrix6
      stiffness() const;

      /**
       * Throws std::invalid_argument naming the constant (E1, nu12, ...)
       * that makes the compliance indefinite or a modulus non-positive.
       * The entries are named as in the parameter file: "E11", "E22",
       * "E33", "G12", "G13", "G23", "nu12", "nu13", "nu23".
       */
      void
      check() const;
    };

    /// Error thrown by check(): which constant is at fault, and why.
    struct InvalidElasticConstants : public std::invalid_argument
    {
      InvalidElasticConstants(const std::string &entry,
                              const std::string &message)
          : std::invalid_argument(message)
          , entry(entry)
      {}
      /// Name of the offending constant, as in the parameter file.
      std::string entry;
    };
  } // namespace material
} // namespace plyfrac

#endif
