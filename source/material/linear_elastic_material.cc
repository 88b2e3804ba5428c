#include <plyfrac/material/linear_elastic_material.h>

namespace plyfrac
{
  namespace material
  {
    LinearElasticMaterial::LinearElasticMaterial(
      const OrthotropicElasticConstants &constants)
        : C(constants.stiffness())
    {}



    MaterialResponse
    LinearElasticMaterial::update(const Vector6       &total_strain_ply,
                                  const MaterialState &old_state,
                                  MaterialState       &new_state,
                                  const double) const
    {
      MaterialResponse response;
      response.stress  = C * total_strain_ply;
      response.tangent = C;
      new_state        = old_state;
      new_state.stress = response.stress;
      return response;
    }



    Matrix6
    LinearElasticMaterial::elastic_stiffness() const
    {
      return C;
    }



    double
    LinearElasticMaterial::failure_index(const Vector6 &) const
    {
      return 0.;
    }



    std::string
    LinearElasticMaterial::name() const
    {
      return "linear elastic";
    }



    bool
    LinearElasticMaterial::inelastic() const
    {
      return false;
    }
  } // namespace material
} // namespace plyfrac
