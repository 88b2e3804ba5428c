#include <plyfrac/material/crack_direction.h>
#include <plyfrac/material/frame_rotation.h>
#include <plyfrac/material/material_model.h>

#include <cmath>
#include <limits>

namespace plyfrac
{
  namespace material
  {
    std::string
    failure_mode_name(const FailureMode mode)
    {
      switch (mode)
        {
          case FailureMode::none:
            return "none";
          case FailureMode::fibre_tension:
            return "fibre tension";
          case FailureMode::fibre_compression:
            return "fibre compression";
          case FailureMode::matrix_tension:
            return "matrix tension";
          case FailureMode::matrix_compression:
            return "matrix compression";
          case FailureMode::shear:
            return "shear";
          case FailureMode::principal_stress:
            return "principal stress";
        }
      return "unknown";
    }



    void
    MaterialState::pack(double *data) const
    {
      unsigned int k = 0;
      for (unsigned int i = 0; i < 6; ++i)
        data[k++] = plastic_strain[i];
      for (unsigned int i = 0; i < 6; ++i)
        data[k++] = stress[i];
      data[k++] = kappa;
      data[k++] = softening;
      data[k++] = static_cast<double>(failure_mode);
      data[k++] = failure_index;
      data[k++] = fracture_indicator;
      data[k++] = (cracked ? 1. : 0.);
      data[k++] = dissipated_energy;
      data[k++] = damage;
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = crack_normal[i];
      data[k++] = band_width;
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = crack_opening[i];
      data[k++] = crack_normal_strength;
      data[k++] = crack_shear_strength;
      data[k++] = crack_sign;
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = crack_strain_direction[i];
      for (unsigned int i = 0; i < 3; ++i)
        data[k++] = crack_point[i];
    }



    void
    MaterialState::unpack(const double *data)
    {
      unsigned int k = 0;
      for (unsigned int i = 0; i < 6; ++i)
        plastic_strain[i] = data[k++];
      for (unsigned int i = 0; i < 6; ++i)
        stress[i] = data[k++];
      kappa              = data[k++];
      softening          = data[k++];
      failure_mode       = static_cast<unsigned int>(std::lround(data[k++]));
      failure_index      = data[k++];
      fracture_indicator = data[k++];
      cracked            = (data[k++] > 0.5);
      dissipated_energy  = data[k++];
      damage             = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        crack_normal[i] = data[k++];
      band_width = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        crack_opening[i] = data[k++];
      crack_normal_strength = data[k++];
      crack_shear_strength  = data[k++];
      crack_sign            = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        crack_strain_direction[i] = data[k++];
      for (unsigned int i = 0; i < 3; ++i)
        crack_point[i] = data[k++];
    }



    MaterialState
    MaterialModel::initial_state() const
    {
      return MaterialState();
    }



    double
    MaterialModel::max_characteristic_length(const FailureMode) const
    {
      return std::numeric_limits<double>::infinity();
    }



    bool
    MaterialModel::cell_too_large(const double h, const FailureMode mode) const
    {
      return h > max_characteristic_length(mode);
    }



    Eigen::Vector3d
    MaterialModel::fibre_crack_normal(const MaterialState &state) const
    {
      return material::fibre_crack_normal(state.mode(), state.stress);
    }



    MaterialResponse
    MaterialModel::update_with_onset_normal(const Vector6       &strain,
                                            const MaterialState &old_state,
                                            MaterialState       &new_state,
                                            const double         h,
                                            const Eigen::Vector3d &) const
    {
      return update(strain, old_state, new_state, h);
    }



    bool
    MaterialModel::update_elastic(const Vector6 &,
                                  const MaterialState &,
                                  MaterialState &,
                                  const double,
                                  Vector6 &) const
    {
      return false;
    }



    bool
    MaterialModel::places_cracks() const
    {
      return false;
    }



    CrackProperties
    MaterialModel::crack_properties(const FailureMode) const
    {
      return CrackProperties();
    }



    FailureMode
    MaterialModel::onset_mode(const Vector6 &) const
    {
      return FailureMode::none;
    }



    Eigen::Vector3d
    MaterialModel::onset_normal(const FailureMode, const Vector6 &) const
    {
      return Eigen::Vector3d::UnitY();
    }



    Eigen::Vector3d
    MaterialModel::onset_normal_in_plane(const FailureMode      mode,
                                         const Vector6         &stress,
                                         const Eigen::Vector3d &u,
                                         const Eigen::Vector3d &v) const
    {
      const Eigen::Vector3d n = onset_normal(mode, stress);
      const Eigen::Vector3d p = n.dot(u) * u + n.dot(v) * v;
      return p.norm() > 1e-12 ? Eigen::Vector3d(p.normalized()) : u;
    }



    Vector6
    MaterialModel::onset_stress(const Vector6 &,
                                const MaterialState &old_state) const
    {
      return old_state.stress;
    }



    Matrix6
    MaterialModel::localisation_tangent(const Vector6 &,
                                        const FailureMode,
                                        const double) const
    {
      return elastic_stiffness();
    }



    Eigen::Vector3d
    MaterialModel::acoustic_crack_normal(const Matrix6 &tangent) const
    {
      return acoustic_normal_3d(tangent).normal;
    }



    bool
    MaterialModel::inelastic() const
    {
      return true;
    }



    std::vector<FailureMode>
    MaterialModel::failure_modes() const
    {
      return {};
    }



    MixedControlResult
    solve_mixed_control(const MaterialModel       &model,
                        const Eigen::Matrix3d     &R,
                        const Vector6             &strain_global,
                        const std::array<bool, 6> &prescribed,
                        const MaterialState       &old_state,
                        MaterialState             &new_state,
                        const double               characteristic_length_mm,
                        const double               tolerance_MPa,
                        const unsigned int         max_iterations,
                        const Eigen::Vector3d     *onset_normal)
    {
      const Matrix6 T = stress_to_global(R);

      unsigned int free_index[6], prescribed_index[6];
      unsigned int n_free = 0, n_prescribed = 0;
      for (unsigned int i = 0; i < 6; ++i)
        if (prescribed[i])
          prescribed_index[n_prescribed++] = i;
        else
          free_index[n_free++] = i;

      MixedControlResult result;
      result.strain = strain_global;

      Matrix6    D_global = Matrix6::Zero();
      const auto evaluate = [&](const Vector6 &strain) {
        const Vector6 strain_ply = T.transpose() * strain;
        result.ply_response =
          onset_normal
            ? model.update_with_onset_normal(strain_ply,
                                             old_state,
                                             new_state,
                                             characteristic_length_mm,
                                             *onset_normal)
            : model.update(strain_ply,
                           old_state,
                           new_state,
                           characteristic_length_mm);
        result.stress   = T * result.ply_response.stress;
        D_global        = T * result.ply_response.tangent * T.transpose();
        double residual = 0.;
        for (unsigned int k = 0; k < n_free; ++k)
          residual = std::max(residual, std::abs(result.stress[free_index[k]]));
        return residual;
      };
      double residual = evaluate(result.strain);
      for (unsigned int it = 0;; ++it)
        {
          result.residuals.push_back(residual);
          result.iterations = it;
          if (!std::isfinite(residual))
            break;
          if (residual <= tolerance_MPa)
            {
              result.converged = true;
              break;
            }
          if (it >= max_iterations)
            break;

          Eigen::MatrixXd Dff(n_free, n_free);
          Eigen::VectorXd rf(n_free);
          for (unsigned int a = 0; a < n_free; ++a)
            {
              rf[a] = result.stress[free_index[a]];
              for (unsigned int b = 0; b < n_free; ++b)
                Dff(a, b) = D_global(free_index[a], free_index[b]);
            }
          const Eigen::VectorXd d = Dff.fullPivLu().solve(-rf);
          // Backtracking: a kink of the response (onset, a crack closing)
          // can make the full step overshoot into a cycle.
          const Vector6 start = result.strain;
          double        step  = 1.;
          for (unsigned int k = 0;; ++k)
            {
              result.strain = start;
              for (unsigned int a = 0; a < n_free; ++a)
                if (std::isfinite(d[a]))
                  result.strain[free_index[a]] += step * d[a];
              const double trial = evaluate(result.strain);
              if (trial < residual || k == 8)
                {
                  residual = trial;
                  break;
                }
              step *= 0.5;
            }
        }
      result.converged = result.converged && result.ply_response.converged;

      // Condensed tangent on the prescribed entries.
      result.tangent.setZero();
      if (n_free == 0)
        result.tangent = D_global;
      else
        {
          Eigen::MatrixXd Dff(n_free, n_free), Dfp(n_free, n_prescribed),
            Dpf(n_prescribed, n_free);
          for (unsigned int a = 0; a < n_free; ++a)
            {
              for (unsigned int b = 0; b < n_free; ++b)
                Dff(a, b) = D_global(free_index[a], free_index[b]);
              for (unsigned int b = 0; b < n_prescribed; ++b)
                {
                  Dfp(a, b) = D_global(free_index[a], prescribed_index[b]);
                  Dpf(b, a) = D_global(prescribed_index[b], free_index[a]);
                }
            }
          const Eigen::MatrixXd X = Dff.fullPivLu().solve(Dfp);
          for (unsigned int a = 0; a < n_prescribed; ++a)
            for (unsigned int b = 0; b < n_prescribed; ++b)
              {
                double v = D_global(prescribed_index[a], prescribed_index[b]);
                for (unsigned int k = 0; k < n_free; ++k)
                  v -= Dpf(a, k) * X(k, b);
                result.tangent(prescribed_index[a], prescribed_index[b]) = v;
              }
        }
      return result;
    }
  } // namespace material
} // namespace plyfrac
