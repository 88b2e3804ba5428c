#include <plyfrac/base/input_error.h>
#include <plyfrac/material/material_parameters.h>

#include <deal.II/base/utilities.h>

namespace plyfrac
{
  namespace material
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    using dealii::Patterns::List;
    using dealii::Patterns::Selection;

    void
    MaterialParameters::declare_parameters(
      dealii::ParameterHandler       &prm,
      const std::vector<std::string> &names)
    {
      prm.enter_subsection("Materials");
      prm.declare_entry("Names",
                        "T300-1034C",
                        List(Anything()),
                        "Names of the ply materials; each has a subsection of "
                        "that name here. Geometry/Ply materials refers to "
                        "them.");
      for (const std::string &name : names)
        {
          prm.enter_subsection(name);
          prm.declare_entry(
            "Symmetry",
            "transversely isotropic",
            Selection("transversely isotropic|orthotropic"),
            "'transversely isotropic' (about the fibre: E33 = E22, G13 = "
            "G12, nu13 = nu12; E33, G13, nu13 are then ignored) or "
            "'orthotropic' (all nine constants used).");
          prm.declare_entry("E11", "146800", Double(), "Fibre modulus (MPa).");
          prm.declare_entry("E22",
                            "11400",
                            Double(),
                            "In-plane transverse modulus (MPa).");
          prm.declare_entry("E33",
                            "11400",
                            Double(),
                            "Through-thickness modulus (MPa).");
          prm.declare_entry("G12",
                            "6184",
                            Double(),
                            "Shear modulus 1-2 (MPa).");
          prm.declare_entry("G13",
                            "6184",
                            Double(),
                            "Shear modulus 1-3 (MPa).");
          prm.declare_entry("G23",
                            "4380",
                            Double(),
                            "Shear modulus 2-3 (MPa); 0 = derived as "
                            "E22 / (2 (1 + nu23)).");
          prm.declare_entry("nu12",
                            "0.3",
                            Double(),
                            "Poisson ratio -eps22/eps11 under stress along 1 "
                            "(dimensionless).");
          prm.declare_entry("nu13",
                            "0.3",
                            Double(),
                            "Poisson ratio -eps33/eps11 (dimensionless).");
          prm.declare_entry("nu23",
                            "0.3",
                            Double(),
                            "Poisson ratio -eps33/eps22 (dimensionless).");
          prm.declare_entry("Density",
                            "1.55e-9",
                            Double(0.),
                            "Mass density (t/mm^3; 1.55e-9 t/mm^3 = 1550 "
                            "kg/m^3).");
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }



    std::vector<std::string>
    MaterialParameters::parse_names(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Materials");
      const auto names = dealii::Utilities::split_string_list(prm.get("Names"));
      prm.leave_subsection();
      return names;
    }



    std::vector<MaterialParameters>
    MaterialParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::vector<std::string>  names = parse_names(prm);
      std::vector<MaterialParameters> materials;
      prm.enter_subsection("Materials");
      for (const std::string &name : names)
        {
          prm.enter_subsection(name);
          MaterialParameters m;
          m.name                         = name;
          OrthotropicElasticConstants &c = m.elastic;
          c.E1                           = prm.get_double("E11");
          c.E2                           = prm.get_double("E22");
          c.G12                          = prm.get_double("G12");
          c.nu12                         = prm.get_double("nu12");
          c.nu23                         = prm.get_double("nu23");
          c.G23                          = prm.get_double("G23");
          if (prm.get("Symmetry") == "orthotropic")
            {
              c.E3   = prm.get_double("E33");
              c.G13  = prm.get_double("G13");
              c.nu13 = prm.get_double("nu13");
              if (c.G23 == 0.)
                throw InputError("Materials/" + name,
                                 "G23",
                                 "must be given (MPa) for an orthotropic "
                                 "material");
            }
          else
            c = OrthotropicElasticConstants::transversely_isotropic(
              c.E1, c.E2, c.G12, c.nu12, c.nu23, c.G23);
          m.density = prm.get_double("Density");
          try
            {
              c.check();
            }
          catch (const InvalidElasticConstants &e)
            {
              throw InputError("Materials/" + name, e.entry, e.what());
            }
          if (!(m.density > 0.))
            throw InputError("Materials/" + name,
                             "Density",
                             "must be positive (t/mm^3)");
          prm.leave_subsection();
          materials.push_back(m);
        }
      prm.leave_subsection();
      return materials;
    }
  } // namespace material
} // namespace plyfrac
