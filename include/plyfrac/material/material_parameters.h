#ifndef plyfrac_material_material_parameters_h
#define plyfrac_material_material_parameters_h

#include <plyfrac/base/registry.h>
#include <plyfrac/material/elastic_constants.h>
#include <plyfrac/material/hoffman_material.h>
#include <plyfrac/material/rankine_material.h>
#include <plyfrac/material/smeared_crack.h>

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace plyfrac
{
  namespace material
  {
    /// How the crack normal of a softening point is chosen
    /// (doc/theory/material.md, section 7).
    enum class CrackDirectionMethod
    {
      /// Along or across the fibres, by failure mode.
      fibre,
      /// Minimum of det(n.D_ct.n) over directions n.
      acoustic_tensor
    };

    /**
     * One named ply material of subsection "Materials": orthotropic elastic
     * constants in the ply frame (MPa), the density (t/mm^3) and the
     * constitutive model with its strengths (MPa) and fracture energies
     * (N/mm). The default is T300/1034-C of the seed's Table 1, linear
     * elastic.
     */
    struct MaterialParameters
    {
      std::string                 name = "T300-1034C";
      OrthotropicElasticConstants elastic;
      /// Density (t/mm^3): 1.55e-9 t/mm^3 = 1550 kg/m^3.
      double density = 1.55e-9;
      /// Constitutive model: a name of material_model_registry().
      std::string model = "linear elastic";
      /// Hoffman strengths, fracture energies and softening (MPa, N/mm).
      HoffmanParameters hoffman;
      /// Rankine strength and fracture energy (MPa, N/mm).
      RankineParameters rankine;
      /// "smeared crack" (default) or "seed" (doc/theory/material.md, 8).
      std::string softening_model = "smeared crack";
      /// Parameters of the smeared crack.
      SmearedCrackParameters smeared_crack;
      CrackDirectionMethod   crack_direction = CrackDirectionMethod::fibre;

      /// The material point model these parameters describe (throws
      /// std::invalid_argument if the model's own checks fail).
      std::shared_ptr<const MaterialModel>
      create_model() const;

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

    /// Creates a ply material model from the parameters of its material.
    using MaterialModelCreator =
      std::function<std::shared_ptr<const MaterialModel>(
        const MaterialParameters &)>;

    /**
     * The ply material models by their name in the input
     * (Materials/<name>/Model), in the order of that entry's Selection and
     * help text, each with its description for the help text. The list is
     * in material_parameters.cc: adding a model is one new header and
     * source (a class derived from MaterialModel) and one line there (plus
     * its entries in MaterialParameters if it needs parameters of its own).
     */
    const Registry<MaterialModelCreator> &
    material_model_registry();
  } // namespace material
} // namespace plyfrac

#endif
