#include <plyfrac/material/crack_direction.h>
#include <plyfrac/material/frame_rotation.h>
#include <plyfrac/material/point_material.h>

#include <cmath>

namespace plyfrac
{
  namespace material
  {
    using namespace dealii;
    using material::Matrix6;
    using material::Vector6;

    namespace
    {
      /// Voigt index of the symmetric pair (i, j) in dim dimensions.
      template <int dim>
      unsigned int
      voigt(const unsigned int i, const unsigned int j)
      {
        if (i == j)
          return i;
        if (dim == 2)
          return 2;
        const unsigned int s = i + j; // 01 -> 3, 12 -> 4, 02 -> 5
        return s == 1 ? 3 : (s == 3 ? 4 : 5);
      }

      /// The in-plane block (xx, yy, xy) of a 6x6 Voigt matrix, or all of it.
      template <int dim>
      Eigen::MatrixXd
      in_plane_block(const Matrix6 &D)
      {
        if (dim == 3)
          return D;
        const unsigned int index[3] = {0, 1, 3};
        Eigen::MatrixXd    block(3, 3);
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = 0; b < 3; ++b)
            block(a, b) = D(index[a], index[b]);
        return block;
      }

      /**
       * Plane stress: a starting guess of the out-of-plane strains (zz, yz,
       * zx) that makes the out-of-plane stresses vanish for the elastic
       * stiffness with the old plastic strain, exact for an elastic step.
       */
      Vector6
      plane_stress_guess(const material::MaterialModel &model,
                         const PointFrame              &frame,
                         const Vector6                 &strain,
                         const material::MaterialState &old_state)
      {
        const Matrix6 C =
          frame.T * model.elastic_stiffness() * frame.T.transpose();
        // eps_global = T^{-T} eps_ply and T^{-1} = T(R^T).
        const Vector6 plastic =
          material::stress_to_global(frame.R.transpose()).transpose() *
          old_state.plastic_strain;
        const unsigned int free[3] = {2, 4, 5}, fixed[3] = {0, 1, 3};
        Eigen::Matrix3d    Cff;
        Eigen::Vector3d    rhs;
        for (unsigned int a = 0; a < 3; ++a)
          {
            rhs[a] = 0.;
            for (unsigned int b = 0; b < 3; ++b)
              {
                Cff(a, b) = C(free[a], free[b]);
                rhs[a] -=
                  C(free[a], fixed[b]) * (strain[fixed[b]] - plastic[fixed[b]]);
              }
          }
        const Eigen::Vector3d x     = Cff.ldlt().solve(rhs);
        Vector6               guess = strain;
        for (unsigned int a = 0; a < 3; ++a)
          guess[free[a]] = plastic[free[a]] + x[a];
        return guess;
      }

      /// Crack normal (ply frame) at the onset of softening.
      Eigen::Vector3d
      onset_crack_normal(const material::MaterialModel       &model,
                         const material::CrackDirectionMethod method,
                         const PointFrame                    &frame,
                         const material::MaterialState       &state,
                         const Matrix6                       &tangent_ply,
                         const Matrix6                       &tangent_global,
                         const int                            dim)
      {
        if (method == material::CrackDirectionMethod::fibre)
          return model.fibre_crack_normal(state);
        if (dim == 3)
          return model.acoustic_crack_normal(tangent_ply);
        const material::AcousticNormal a =
          material::acoustic_normal_2d(tangent_global,
                                       Eigen::Vector3d::UnitX(),
                                       Eigen::Vector3d::UnitY());
        return frame.R.transpose() * a.normal;
      }

      /**
       * Crack normal (ply frame) of a model that places its cracks, where
       * its own rule does not apply: the acoustic tensor of its
       * localisation tangent at the onset stress @p sigma (MPa), or, in a
       * 2-D model, its rule restricted to the model plane.
       */
      Eigen::Vector3d
      placed_crack_normal(const material::MaterialModel       &model,
                          const material::CrackDirectionMethod method,
                          const PointFrame                    &frame,
                          const material::FailureMode          mode,
                          const Vector6                       &sigma,
                          const double                         h,
                          const int                            dim)
      {
        const Eigen::Vector3d u =
          frame.R.transpose() * Eigen::Vector3d::UnitX();
        const Eigen::Vector3d v =
          frame.R.transpose() * Eigen::Vector3d::UnitY();
        if (method == material::CrackDirectionMethod::fibre)
          return model.onset_normal_in_plane(mode, sigma, u, v);
        const Matrix6 D = model.localisation_tangent(sigma, mode, h);
        if (dim == 3)
          return model.acoustic_crack_normal(D);
        return frame.R.transpose() *
               material::acoustic_normal_2d(frame.T * D * frame.T.transpose(),
                                            Eigen::Vector3d::UnitX(),
                                            Eigen::Vector3d::UnitY())
                 .normal;
      }
    } // namespace



    PointFrame::PointFrame(const Eigen::Matrix3d &R)
        : R(R)
        , T(material::stress_to_global(R))
    {}



    template <int dim>
    SymmetricTensor<4, dim>
    tensor_from_voigt(const Eigen::MatrixXd &reduced)
    {
      SymmetricTensor<4, dim> C;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = k; l < dim; ++l)
              C[i][j][k][l] = reduced(voigt<dim>(i, j), voigt<dim>(k, l));
      return C;
    }



    template <int dim>
    Vector6
    voigt_strain(const SymmetricTensor<2, dim> &e)
    {
      Vector6 eps = Vector6::Zero();
      if (dim == 2)
        {
          eps[0] = e[0][0];
          eps[1] = e[1][1];
          eps[3] = 2. * e[0][1];
        }
      else
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            eps[voigt<3>(i, j)] = (i == j ? 1. : 2.) * e[i][j];
      return eps;
    }



    template <int dim>
    PointResponse<dim>
    evaluate_material_point(const material::MaterialModel       &model,
                            const material::CrackDirectionMethod crack_method,
                            const PointFrame                    &frame,
                            const material::PlaneAssumption      assumption,
                            const SymmetricTensor<2, dim>       &strain,
                            const material::MaterialState       &old_state,
                            material::MaterialState             &new_state,
                            const double                         h,
                            const bool                           want_tangent,
                            const Eigen::Vector3d               *onset_normal)
    {
      PointResponse<dim> result;
      const Vector6      eps        = voigt_strain<dim>(strain);
      Vector6            ply_strain = frame.T.transpose() * eps;
      Vector6            sigma;
      // The tangent in the model frame, formed only where it is used (a
      // residual of an explicit step needs the stress alone).
      Matrix6    D_global;
      bool       have_D_global  = false;
      const auto global_tangent = [&]() -> const Matrix6 & {
        if (!have_D_global)
          {
            D_global = frame.T * result.material.tangent * frame.T.transpose();
            have_D_global = true;
          }
        return D_global;
      };
      if (dim == 2 && assumption == material::PlaneAssumption::plane_stress)
        {
          const std::array<bool, 6> prescribed = {
            {true, true, false, true, false, false}};
          const material::MixedControlResult mixed =
            material::solve_mixed_control(
              model,
              frame.R,
              plane_stress_guess(model, frame, eps, old_state),
              prescribed,
              old_state,
              new_state,
              h,
              1e-9,
              30,
              onset_normal);
          result.material = mixed.ply_response;
          if (!mixed.converged && result.material.converged)
            {
              result.material.converged = false;
              result.material.failure_reason =
                "the out-of-plane stresses of plane stress did not vanish";
            }
          sigma         = mixed.stress;
          D_global      = mixed.tangent;
          have_D_global = true;
          ply_strain    = frame.T.transpose() * mixed.strain;
        }
      else
        {
          result.material =
            onset_normal ? model.update_with_onset_normal(
                             ply_strain, old_state, new_state, h, *onset_normal)
                         : model.update(ply_strain, old_state, new_state, h);
          sigma = frame.T * result.material.stress;
        }

      const bool onset =
        old_state.failure_mode == 0 && new_state.failure_mode != 0;
      if (model.places_cracks() && onset && !onset_normal &&
          (dim == 2 ||
           crack_method == material::CrackDirectionMethod::acoustic_tensor))
        {
          // The normal the model's own rule cannot choose (the acoustic
          // tensor's, or one in the plane of a 2-D model), then the update
          // again with the crack along it.
          const Eigen::Vector3d n =
            placed_crack_normal(model,
                                crack_method,
                                frame,
                                new_state.mode(),
                                model.onset_stress(ply_strain, old_state),
                                h,
                                dim);
          return evaluate_material_point<dim>(model,
                                              crack_method,
                                              frame,
                                              assumption,
                                              strain,
                                              old_state,
                                              new_state,
                                              h,
                                              want_tangent,
                                              &n);
        }
      if (!model.places_cracks() && onset &&
          (new_state.crack_normal.squaredNorm() == 0. ||
           crack_method == material::CrackDirectionMethod::acoustic_tensor))
        new_state.crack_normal = onset_crack_normal(model,
                                                    crack_method,
                                                    frame,
                                                    new_state,
                                                    result.material.tangent,
                                                    global_tangent(),
                                                    dim);

      const unsigned int index[3] = {0, 1, 3};
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          result.stress[i][j] =
            sigma[dim == 2 ? index[voigt<2>(i, j)] : voigt<3>(i, j)];
      if (want_tangent)
        result.tangent =
          tensor_from_voigt<dim>(in_plane_block<dim>(global_tangent()));
      return result;
    }



    template <int dim>
    bool
    elastic_point_stress(const material::MaterialModel  &model,
                         const PointFrame               &frame,
                         const material::PlaneAssumption assumption,
                         const SymmetricTensor<2, dim>  &strain,
                         const material::MaterialState  &old_state,
                         material::MaterialState        &new_state,
                         const double                    h,
                         SymmetricTensor<2, dim>        &stress)
    {
      if (dim == 2 && assumption == material::PlaneAssumption::plane_stress)
        return false;
      // The operations of evaluate_material_point(), in its order.
      const Vector6 eps        = voigt_strain<dim>(strain);
      const Vector6 ply_strain = frame.T.transpose() * eps;
      Vector6       ply_stress;
      if (!model.update_elastic(
            ply_strain, old_state, new_state, h, ply_stress))
        return false;
      const Vector6      sigma    = frame.T * ply_stress;
      const unsigned int index[3] = {0, 1, 3};
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          stress[i][j] =
            sigma[dim == 2 ? index[voigt<2>(i, j)] : voigt<3>(i, j)];
      return true;
    }



    template bool
    elastic_point_stress<2>(const material::MaterialModel &,
                            const PointFrame &,
                            const material::PlaneAssumption,
                            const SymmetricTensor<2, 2> &,
                            const material::MaterialState &,
                            material::MaterialState &,
                            const double,
                            SymmetricTensor<2, 2> &);
    template bool
    elastic_point_stress<3>(const material::MaterialModel &,
                            const PointFrame &,
                            const material::PlaneAssumption,
                            const SymmetricTensor<2, 3> &,
                            const material::MaterialState &,
                            material::MaterialState &,
                            const double,
                            SymmetricTensor<2, 3> &);
    template SymmetricTensor<4, 2>
    tensor_from_voigt<2>(const Eigen::MatrixXd &);
    template SymmetricTensor<4, 3>
    tensor_from_voigt<3>(const Eigen::MatrixXd &);
    template Vector6
    voigt_strain<2>(const SymmetricTensor<2, 2> &);
    template Vector6
    voigt_strain<3>(const SymmetricTensor<2, 3> &);
    template PointResponse<2>
    evaluate_material_point<2>(const material::MaterialModel &,
                               const material::CrackDirectionMethod,
                               const PointFrame &,
                               const material::PlaneAssumption,
                               const SymmetricTensor<2, 2> &,
                               const material::MaterialState &,
                               material::MaterialState &,
                               const double,
                               const bool,
                               const Eigen::Vector3d *);
    template PointResponse<3>
    evaluate_material_point<3>(const material::MaterialModel &,
                               const material::CrackDirectionMethod,
                               const PointFrame &,
                               const material::PlaneAssumption,
                               const SymmetricTensor<2, 3> &,
                               const material::MaterialState &,
                               material::MaterialState &,
                               const double,
                               const bool,
                               const Eigen::Vector3d *);
  } // namespace material
} // namespace plyfrac
