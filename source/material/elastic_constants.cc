#include <plyfrac/material/elastic_constants.h>

#include <cmath>
#include <sstream>

namespace plyfrac
{
  namespace material
  {
    OrthotropicElasticConstants
    OrthotropicElasticConstants::transversely_isotropic(const double E1,
                                                        const double E2,
                                                        const double G12,
                                                        const double nu12,
                                                        const double nu23,
                                                        const double G23)
    {
      OrthotropicElasticConstants c;
      c.E1   = E1;
      c.E2   = E2;
      c.E3   = E2;
      c.G12  = G12;
      c.G13  = G12;
      c.nu12 = nu12;
      c.nu13 = nu12;
      c.nu23 = nu23;
      c.G23  = (G23 > 0. ? G23 : E2 / (2. * (1. + nu23)));
      return c;
    }



    Matrix6
    OrthotropicElasticConstants::compliance() const
    {
      Matrix6 S = Matrix6::Zero();
      S(0, 0)   = 1. / E1;
      S(1, 1)   = 1. / E2;
      S(2, 2)   = 1. / E3;
      S(0, 1) = S(1, 0) = -nu12 / E1;
      S(0, 2) = S(2, 0) = -nu13 / E1;
      S(1, 2) = S(2, 1) = -nu23 / E2;
      S(3, 3)           = 1. / G12;
      S(4, 4)           = 1. / G23;
      S(5, 5)           = 1. / G13;
      return S;
    }



    namespace
    {
      void
      require_positive(const std::string &entry, const double value)
      {
        if (!(value > 0.) || !std::isfinite(value))
          {
            std::ostringstream message;
            message << "the elastic constant " << entry << " = " << value
                    << " MPa must be positive and finite";
            throw InvalidElasticConstants(entry, message.str());
          }
      }
    } // namespace



    void
    OrthotropicElasticConstants::check() const
    {
      require_positive("E11", E1);
      require_positive("E22", E2);
      require_positive("E33", E3);
      require_positive("G12", G12);
      require_positive("G13", G13);
      require_positive("G23", G23);

      // Leading principal minors of the normal block of the compliance,
      // in the order 1, 12, 123: the constant that first enters the minor
      // that turns non-positive is the one reported.
      const Matrix6 S        = compliance();
      const double  minor_12 = S(0, 0) * S(1, 1) - S(0, 1) * S(0, 1);
      const double  minor_13 = S(0, 0) * S(2, 2) - S(0, 2) * S(0, 2);
      const double  minor_23 = S(1, 1) * S(2, 2) - S(1, 2) * S(1, 2);
      auto          fail = [&](const std::string &entry, const double limit) {
        std::ostringstream message;
        message << "the compliance of these elastic constants is not "
                << "positive definite (no strain energy is stored for some "
                << "strains): " << entry << " must satisfy |" << entry << "| < "
                << limit;
        throw InvalidElasticConstants(entry, message.str());
      };
      if (!(minor_12 > 0.))
        fail("nu12", std::sqrt(E1 / E2));
      if (!(minor_13 > 0.))
        fail("nu13", std::sqrt(E1 / E3));
      if (!(minor_23 > 0.))
        fail("nu23", std::sqrt(E2 / E3));
      const double det = S.topLeftCorner<3, 3>().determinant();
      if (!(det > 0.))
        {
          std::ostringstream message;
          message << "the compliance of these elastic constants is not "
                  << "positive definite: 1 - nu12 nu21 - nu23 nu32 - "
                  << "nu13 nu31 - 2 nu21 nu32 nu13 = " << det * E1 * E2 * E3
                  << " must be positive; reduce nu23 (or nu12, nu13)";
          throw InvalidElasticConstants("nu23", message.str());
        }
    }



    Matrix6
    OrthotropicElasticConstants::stiffness() const
    {
      check();
      Matrix6 C = compliance().inverse();
      // Symmetrise against round-off of the inversion.
      return 0.5 * (C + C.transpose());
    }
  } // namespace material
} // namespace plyfrac
