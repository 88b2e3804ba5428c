#ifndef plyfrac_material_linear_elastic_material_h
#define plyfrac_material_linear_elastic_material_h

#include <plyfrac/material/material_model.h>

namespace plyfrac
{
  namespace material
  {
    /**
     * Linear orthotropic elasticity, sigma = C eps (MPa); no history.
     */
    class LinearElasticMaterial : public MaterialModel
    {
    public:
      /// Elastic constants in MPa; throws if not positive definite.
      explicit LinearElasticMaterial(
        const OrthotropicElasticConstants &constants);

      MaterialResponse
      update(const Vector6       &total_strain_ply,
             const MaterialState &old_state,
             MaterialState       &new_state,
             const double         characteristic_length_mm) const override;

      Matrix6
      elastic_stiffness() const override;

      /// Always 0: linear elasticity never fails.
      double
      failure_index(const Vector6 &stress) const override;

      std::string
      name() const override;

      /// False: no history.
      bool
      inelastic() const override;

    private:
      Matrix6 C;
    };
  } // namespace material
} // namespace plyfrac

#endif
