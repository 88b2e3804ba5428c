#ifndef plyfrac_material_point_material_h
#define plyfrac_material_point_material_h

#include <plyfrac/material/material_model.h>
#include <plyfrac/material/material_parameters.h>
#include <plyfrac/material/plane_reduction.h>

#include <deal.II/base/symmetric_tensor.h>

namespace plyfrac
{
  namespace material
  {
    /**
     * Orientation of the ply at a quadrature point: R has the ply axes
     * (fibre, in-plane transverse, normal) as columns in global
     * coordinates, T = material::stress_to_global(R) rotates Voigt stresses
     * (sigma_global = T sigma_ply, eps_ply = T^T eps_global).
     */
    struct PointFrame
    {
      Eigen::Matrix3d   R = Eigen::Matrix3d::Identity();
      material::Matrix6 T = material::Matrix6::Identity();

      PointFrame() = default;
      explicit PointFrame(const Eigen::Matrix3d &R);
    };

    /// Result of evaluate_material_point() in global coordinates.
    template <int dim>
    struct PointResponse
    {
      /// Stress (MPa), the in-plane part in 2-D.
      dealii::SymmetricTensor<2, dim> stress;
      /// Algorithmic tangent d stress / d strain (MPa), minor symmetries
      /// only (not major-symmetric while softening); set on request.
      dealii::SymmetricTensor<4, dim> tangent;
      /// Ply-frame response: convergence, iterations, failure reason.
      material::MaterialResponse material;
    };

    /**
     * Stiffness tensor of the model's dimension from a Voigt matrix with
     * engineering shear: @p reduced is 6x6 (xx, yy, zz, xy, yz, zx) in 3-D
     * and 3x3 (xx, yy, xy) in 2-D.
     */
    template <int dim>
    dealii::SymmetricTensor<4, dim>
    tensor_from_voigt(const Eigen::MatrixXd &reduced);

    /// Global Voigt strain (engineering shear) of a strain tensor: the
    /// out-of-plane entries are zero in 2-D.
    template <int dim>
    material::Vector6
    voigt_strain(const dealii::SymmetricTensor<2, dim> &strain);

    /**
     * The stress-only fast path of evaluate_material_point() for a point
     * that stays elastic in this update (MaterialModel::update_elastic()):
     * the same @p new_state and @p stress (MPa), bit for bit, without
     * tangent; false (the caller then calls evaluate_material_point()) if
     * the point leaves the elastic range, the model has no fast path, or
     * the model is in plane stress.
     */
    template <int dim>
    bool
    elastic_point_stress(const material::MaterialModel         &model,
                         const PointFrame                      &frame,
                         const material::PlaneAssumption        assumption,
                         const dealii::SymmetricTensor<2, dim> &strain,
                         const material::MaterialState         &old_state,
                         material::MaterialState               &new_state,
                         const double                           h,
                         dealii::SymmetricTensor<2, dim>       &stress);

    /**
     * One material point update in global coordinates: rotates the strain
     * into the ply frame, calls the model from the converged @p old_state
     * (writing @p new_state), rotates stress and tangent back, and reduces
     * them to the plane in 2-D. Plane strain imposes eps_zz = gamma_yz =
     * gamma_zx = 0; plane stress solves the out-of-plane strains so that
     * sigma_zz = sigma_yz = sigma_zx = 0 (material::solve_mixed_control,
     * condensed tangent). At the onset of softening the crack normal is
     * fixed by @p crack_method (ply frame, stored in new_state). @p h is the
     * crack-band width (mm). A model that places its own cracks
     * (MaterialModel::places_cracks) takes @p onset_normal_ply (ply frame)
     * as the normal of a crack opening in this step if given; otherwise the
     * fibre method leaves the normal to the model and the acoustic-tensor
     * method computes it from the model's localisation tangent at the onset
     * stress and repeats the update with it.
     */
    template <int dim>
    PointResponse<dim>
    evaluate_material_point(const material::MaterialModel         &model,
                            const material::CrackDirectionMethod   crack_method,
                            const PointFrame                      &frame,
                            const material::PlaneAssumption        assumption,
                            const dealii::SymmetricTensor<2, dim> &strain,
                            const material::MaterialState         &old_state,
                            material::MaterialState               &new_state,
                            const double                           h,
                            const bool                             want_tangent,
                            const Eigen::Vector3d *onset_normal_ply = nullptr);
  } // namespace material
} // namespace plyfrac

#endif
