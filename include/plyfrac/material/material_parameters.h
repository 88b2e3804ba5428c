#ifndef plyfrac_material_material_parameters_h
#define plyfrac_material_material_parameters_h

#include <plyfrac/material/elastic_constants.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace plyfrac
{
  namespace material
  {
    /**
     * One named ply material of subsection "Materials": orthotropic elastic
     * constants in the ply frame (MPa) and the density (t/mm^3). The default
     * is T300/1034-C of the seed's Table 1.
     */
    struct MaterialParameters
    {
      std::string                 name = "T300-1034C";
      OrthotropicElasticConstants elastic;
      /// Density (t/mm^3): 1.55e-9 t/mm^3 = 1550 kg/m^3.
      double density = 1.55e-9;

      /// Declare "Materials/Names" and one subsection per name in @p names.
      static void
      declare_parameters(dealii::ParameterHandler       &prm,
                         const std::vector<std::string> &names);

      /// The names of "Materials/Names" (also used by a first reading pass).
      static std::vector<std::string>
      parse_names(dealii::ParameterHandler &prm);

      /// Read all materials; throws InputError naming the faulty constant.
      static std::vector<MaterialParameters>
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace material
} // namespace plyfrac

#endif
