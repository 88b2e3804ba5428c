#include <plyfrac/material/rankine_material.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plyfrac
{
  namespace material
  {
    namespace
    {
      Eigen::Matrix3d
      to_tensor(const Vector6 &s)
      {
        Eigen::Matrix3d t;
        t << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
        return t;
      }

      /// Voigt vector of n (x) n with the given shear factor.
      Vector6
      dyad(const Eigen::Vector3d &n, const double shear_factor)
      {
        Vector6 v;
        v << n[0] * n[0], n[1] * n[1], n[2] * n[2], shear_factor * n[0] * n[1],
          shear_factor * n[1] * n[2], shear_factor * n[2] * n[0];
        return v;
      }
    } // namespace



    RankineMaterial::RankineMaterial(const RankineParameters &parameters)
        : parameters(parameters)
    {
      if (!(parameters.tensile_strength > 0.))
        throw std::invalid_argument(
          "The Rankine tensile strength must be positive (MPa).");
      if (!(parameters.fracture_energy > 0.))
        throw std::invalid_argument(
          "The Rankine fracture energy must be positive (N/mm).");
      C = parameters.elastic.stiffness();
      S = parameters.elastic.compliance();
    }



    double
    RankineMaterial::directional_modulus(const Eigen::Vector3d &n) const
    {
      const Vector6 v = dyad(n, 1.);
      return 1. / v.dot(S * v);
    }



    MaterialResponse
    RankineMaterial::update(const Vector6       &strain,
                            const MaterialState &old_state,
                            MaterialState       &new_state,
                            const double         h) const
    {
      MaterialResponse response;
      const double     ft        = parameters.tensile_strength;
      const Vector6    effective = C * strain;
      if (!effective.allFinite())
        {
          new_state               = old_state;
          response.stress         = old_state.stress;
          response.tangent        = C;
          response.converged      = false;
          response.failure_reason = "non-finite strain";
          return response;
        }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
        to_tensor(effective));
      const double          s1 = eig.eigenvalues()[2];
      const Eigen::Vector3d n1 = eig.eigenvectors().col(2);

      new_state          = old_state;
      const bool loading = s1 > old_state.kappa && s1 > ft;
      new_state.kappa    = std::max(old_state.kappa, s1);
      double       d     = old_state.damage;
      double       dd    = 0.;
      const double kappa = new_state.kappa;
      if (kappa > ft)
        {
          if (old_state.failure_mode == 0)
            {
              new_state.failure_mode =
                static_cast<unsigned int>(FailureMode::principal_stress);
              new_state.crack_normal = n1;
            }
          const double E       = directional_modulus(new_state.crack_normal);
          double       kappa_u = 2. * E * parameters.fracture_energy / (h * ft);
          kappa_u              = std::max(kappa_u, 1.0001 * ft);
          if (kappa >= kappa_u)
            d = parameters.max_damage;
          else
            {
              d  = 1. - ft * (kappa_u - kappa) / (kappa * (kappa_u - ft));
              dd = ft * kappa_u / (kappa * kappa * (kappa_u - ft));
              if (d >= parameters.max_damage)
                {
                  d  = parameters.max_damage;
                  dd = 0.;
                }
            }
          d = std::max(d, old_state.damage);
          new_state.fracture_indicator =
            std::min(1., std::max(0., (kappa - ft) / (kappa_u - ft)));
        }
      response.stress  = (1. - d) * effective;
      response.tangent = (1. - d) * C;
      if (loading && dd > 0.)
        response.tangent -= dd * effective * (C * dyad(n1, 2.)).transpose();

      // Dissipation Y dd with Y = 1/2 eps.C.eps (midpoint in Y).
      const double  Y_new = 0.5 * strain.dot(effective);
      const Vector6 strain_old =
        (old_state.damage < 1.
           ? Vector6(S * old_state.stress / (1. - old_state.damage))
           : Vector6(Vector6::Zero()));
      const double Y_old = 0.5 * strain_old.dot(C * strain_old);
      new_state.dissipated_energy =
        old_state.dissipated_energy +
        0.5 * (Y_old + Y_new) * (d - old_state.damage);
      new_state.damage        = d;
      new_state.softening     = 1. - d;
      new_state.stress        = response.stress;
      new_state.failure_index = s1 / ft;
      new_state.cracked = old_state.cracked || new_state.fracture_indicator >=
                                                 parameters.crack_limit - 1e-12;
      return response;
    }



    Matrix6
    RankineMaterial::elastic_stiffness() const
    {
      return C;
    }



    double
    RankineMaterial::failure_index(const Vector6 &stress) const
    {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
        to_tensor(stress), Eigen::EigenvaluesOnly);
      return eig.eigenvalues()[2] / parameters.tensile_strength;
    }



    double
    RankineMaterial::max_characteristic_length(const FailureMode) const
    {
      const double E_min = std::min(
        {parameters.elastic.E1, parameters.elastic.E2, parameters.elastic.E3});
      return 2. * E_min * parameters.fracture_energy /
             (parameters.tensile_strength * parameters.tensile_strength);
    }



    Eigen::Vector3d
    RankineMaterial::fibre_crack_normal(const MaterialState &state) const
    {
      if (state.failure_mode != 0)
        return state.crack_normal;
      return Eigen::Vector3d::UnitY();
    }



    std::string
    RankineMaterial::name() const
    {
      return "Rankine";
    }



    std::vector<FailureMode>
    RankineMaterial::failure_modes() const
    {
      return {FailureMode::principal_stress};
    }
    CrackProperties
    RankineMaterial::crack_properties(const FailureMode) const
    {
      const OrthotropicElasticConstants &e = parameters.elastic;
      CrackProperties                    p;
      p.normal_strength = parameters.tensile_strength;
      p.shear_strength  = parameters.tensile_strength;
      p.mode_I_energy   = parameters.fracture_energy;
      p.mode_II_energy  = parameters.fracture_energy;
      p.normal_modulus  = std::min({e.E1, e.E2, e.E3});
      p.shear_modulus   = std::min({e.G12, e.G13, e.G23});
      return p;
    }



    FailureMode
    RankineMaterial::onset_mode(const Vector6 &) const
    {
      return FailureMode::principal_stress;
    }



    Eigen::Vector3d
    RankineMaterial::onset_normal(const FailureMode,
                                  const Vector6 &stress) const
    {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
        to_tensor(stress));
      return eig.eigenvectors().col(2);
    }
  } // namespace material
} // namespace plyfrac
