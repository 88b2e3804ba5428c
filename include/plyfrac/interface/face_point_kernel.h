#ifndef plyfrac_interface_face_point_kernel_h
#define plyfrac_interface_face_point_kernel_h

#include <plyfrac/interface/interface_law.h>
#include <plyfrac/interface/interface_registry.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace plyfrac
{
  namespace interface
  {
    /**
     * Acoustic tensor A_jk = n_i C_ijkl n_l (MPa) of the stiffness @p C
     * for the unit normal @p n: the stiffness of the interior-penalty term
     * (eta / h) A [[u]] of the DE faces and of the tied faces.
     */
    template <int dim>
    dealii::Tensor<2, dim>
    acoustic_tensor(const dealii::SymmetricTensor<4, dim> &C,
                    const dealii::Tensor<1, dim>          &n)
    {
      dealii::Tensor<2, dim> A;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              A[j][k] += n[i] * C[i][j][k][l] * n[l];
      return A;
    }



    /// Thickness (mm) of @p cell across its face @p f: measure / face
    /// measure.
    template <typename Iterator>
    double
    width_across(const Iterator &cell, const unsigned int f)
    {
      return cell->measure() / cell->face(f)->measure();
    }



    /// Weights of the symmetry term and of the consistency flux of a
    /// coupled face (discretization::Formulation::secant_face_symmetry).
    struct FaceTermWeights
    {
      double symmetry    = 1.;
      double consistency = 1.;
    };



    /**
     * The weights of a face next to an inelastic ply (@p inelastic_face;
     * else 1 and 1): both 0 with @p penalty_only (the stable-step estimate
     * of explicit runs); in the residual and tangent (@p evaluating), the
     * symmetry term dropped (implicit), or with @p secant the symmetry
     * term scaled by the secant ratio @p w of the cells and the
     * consistency flux by min(1, 2 w) (explicit; @p w < 0: not known yet,
     * both 1).
     */
    inline FaceTermWeights
    face_term_weights(const bool   inelastic_face,
                      const bool   penalty_only,
                      const bool   evaluating,
                      const bool   secant,
                      const double w)
    {
      FaceTermWeights weights;
      if (!inelastic_face)
        return weights;
      if (penalty_only)
        {
          weights.symmetry    = 0.;
          weights.consistency = 0.;
        }
      else if (evaluating && !secant)
        weights.symmetry = 0.;
      else if (evaluating && w >= 0.)
        {
          weights.symmetry    = w;
          weights.consistency = std::min(1., 2. * w);
        }
      return weights;
    }



    /**
     * Unit direction (global frame) of the committed opening of a
     * softening interface point with unit reference normal @p normal: its
     * jump from the law's origin (at onset K^-1 t0, well defined where the
     * jump is still at the level of the intact coupling), or the normal if
     * that is zero. Path following by crack opening measures the opening
     * along it. With finite kinematics (@p mean_deformation, the mean
     * deformation gradient of the two sides at the committed state) the
     * law's local jump is turned back with the co-rotated frame
     * current_interface_frame(), so the direction follows the face.
     */
    template <int dim>
    dealii::Tensor<1, dim>
    opening_direction(const dealii::Tensor<1, dim>    &normal,
                      const interface::InterfaceState &state,
                      const interface::InterfaceLaw   &law,
                      const dealii::Tensor<2, dim> *mean_deformation = nullptr)
    {
      Eigen::Vector3d n3 = Eigen::Vector3d::Zero();
      for (unsigned int d = 0; d < dim; ++d)
        n3[d] = normal[d];
      Eigen::Matrix3d R = interface::interface_frame(n3, dim);
      if (mean_deformation)
        {
          Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              F(a, b) = (*mean_deformation)[a][b];
          if (std::isfinite(F.determinant()) && F.determinant() > 0.)
            R = interface::current_interface_frame(F, n3, dim, nullptr);
        }
      const Eigen::Vector3d global =
        R.transpose() * (state.jump - law.origin(state));
      dealii::Tensor<1, dim> m;
      for (unsigned int d = 0; d < dim; ++d)
        m[d] = R(0, d);
      if (global.norm() > 0.)
        for (unsigned int d = 0; d < dim; ++d)
          m[d] = global[d] / global.norm();
      return m;
    }
    /**
     * Finite kinematics (doc/theory/kinematics.md): the consistency flux
     * {P} N = 1/2 (F_0 S_0 + F_1 S_1) N (MPa) at a face point (a DE face
     * or a tied point) from the joint DoF values @p u (side 0: the first
     * @p n0; shape function j has vector component @p component[j] and
     * reference scalar gradient @p gradient[j], 1/mm), S_s = C_s E_s -
     * correction_s, into @p traction; into @p derivative[j] its derivative
     * along joint shape function j (MPa/mm), d(F S N) = e_c (g . S N) + F
     * dS N with dS = C sym(F^T e_c (x) g) less the cell's tangent
     * correction (null: none). The sides' mean deformation gradient
     * 1/2 (F_0 + F_1) goes into @p mean_deformation.
     */
    template <int dim>
    void
    finite_consistency_flux(
      const dealii::Vector<double>                         &u,
      const unsigned int                                    n0,
      const unsigned char                                  *component,
      const dealii::Tensor<1, dim>                         *gradient,
      const dealii::SymmetricTensor<4, dim> *const          C[2],
      const std::array<dealii::SymmetricTensor<2, dim>, 2> &correction,
      const std::vector<dealii::SymmetricTensor<2, dim>>
        *const                             tangent_correction[2],
      const dealii::Tensor<1, dim>        &normal,
      dealii::Tensor<1, dim>              &traction,
      std::vector<dealii::Tensor<1, dim>> &derivative,
      dealii::Tensor<2, dim>              &mean_deformation);



    /// The terms of one quadrature point of a coupled face (a DE face or
    /// a tied point), side 0 and side 1 shape functions together.
    template <int dim>
    struct FacePoint
    {
      unsigned int n = 0;
      /// Per shape function: jump phi_0 - phi_1, mean elastic traction
      /// 1/2 C eps(phi) n (MPa per mm), and the consistency traction's
      /// derivative (the mean traction less the plastic correction).
      const std::vector<dealii::Tensor<1, dim>> *jumps                = nullptr,
                                                *mean_traction        = nullptr,
                                                *consistency_traction = nullptr;
      /// Unit normal of side 0; jump of u (mm) and the consistency flux
      /// {sigma} n (MPa) at the point.
      dealii::Tensor<1, dim> normal, jump_u, traction_u;
      /// Mean acoustic tensor (MPa) and eta / h (1/mm).
      dealii::Tensor<2, dim> A;
      double                 penalty = 0.;
      /// Weight (mm^2).
      double JxW                = 0.;
      double symmetry_weight    = 1.;
      double consistency_weight = 1.;
      /**
       * Finite kinematics (else null): the mean deformation gradient
       * 1/2 (F_0 + F_1) of the two sides at the point (dimensionless), and
       * per shape function its vector component and the reference gradient
       * of its scalar shape function (1/mm). An interface law is then
       * evaluated in the co-rotated frame current_interface_frame().
       */
      const dealii::Tensor<2, dim> *mean_deformation = nullptr;
      const unsigned char          *components       = nullptr;
      const dealii::Tensor<1, dim> *gradients        = nullptr;
      /// Finite kinematics, explicit (Formulation::objective_face_terms):
      /// the intact coupling in its objective form.
      bool objective = false;
    };

    /**
     * Add the force (if @p local_f) and tangent (if @p local_K) of one face
     * point: with an interface @p record of @p registry (point @p q), its
     * law once active (doc/theory/de_faces.md; the trial state is updated
     * with @p update_states), else the symmetric interior-penalty coupling
     * {sigma} n . [[phi]] + {C eps(phi)} n . [[u]] + (eta / h) A [[u]] .
     * [[phi]] with the point's weights. With finite kinematics the law's
     * frame follows the mean deformation of the two sides, and the tangent
     * holds the derivative of that frame
     * (doc/theory/kinematics.md, "Interlaminar laws").
     */
    template <int dim>
    void
    add_face_point(const FacePoint<dim>         &point,
                   const InterfaceRegistry<dim> &registry,
                   FaceRecord<dim>              *record,
                   const unsigned int            q,
                   const bool                    update_states,
                   const bool                    hold_branches,
                   dealii::Vector<double>       *local_f,
                   dealii::FullMatrix<double>   *local_K);
  } // namespace interface
} // namespace plyfrac

#endif
