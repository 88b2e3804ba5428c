#include <plyfrac/base/input_error.h>
#include <plyfrac/material/linear_elastic_material.h>
#include <plyfrac/material/material_parameters.h>

#include <deal.II/base/utilities.h>

namespace plyfrac
{
  namespace material
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::List;
    using dealii::Patterns::Selection;

    namespace
    {
      /// Entries of the constitutive model (inside Materials/<name>).
      void
      declare_model_parameters(dealii::ParameterHandler &prm)
      {
        const Registry<MaterialModelCreator> &models =
          material_model_registry();
        prm.declare_entry("Model",
                          "linear elastic",
                          Selection(models.selection()),
                          "Constitutive model: " + models.enumeration() + ".");
        prm.declare_entry(
          "Crack direction",
          "fibre",
          Selection("fibre|acoustic tensor"),
          "Crack normal chosen at the onset of softening: 'fibre' (across "
          "the fibres when a fibre mode governs, else in the plane that "
          "contains them) or 'acoustic tensor' (the n minimising "
          "det(n.D_ct.n)).");
        prm.declare_entry("Softening",
                          "true",
                          Bool(),
                          "Hoffman: false = perfect plasticity, no "
                          "softening after the peak.");
        prm.declare_entry(
          "Softening model",
          "smeared crack",
          Selection("smeared crack|seed"),
          "Hoffman and Rankine: what fails after the onset. 'smeared crack' "
          "= a crack opens in the crack frame with a mixed-mode bilinear law "
          "that dissipates the fracture energy per crack area "
          "(doc/theory/material.md, section 8); 'seed' = the seed's "
          "softening: homothetic Hoffman plasticity, Rankine scalar damage.");
        prm.declare_entry("Mixed-mode exponent",
                          "1.45",
                          Double(0.),
                          "Smeared crack: Benzeggagh-Kenane exponent eta of "
                          "G_c = G_I + (G_II - G_I) B^eta (dimensionless).");
        prm.declare_entry("Crack penalty factor",
                          "1e4",
                          Double(10.),
                          "Smeared crack: the crack's stiffness before it "
                          "softens is this factor times E_n / h "
                          "(dimensionless; it adds the compliance 1/factor).");
        prm.declare_entry("Residual softening factor",
                          "1e-3",
                          Double(1e-12, 1.),
                          "Hoffman: softening factor s_res at which the "
                          "strengths stop falling (dimensionless, 0 < s_res "
                          "< 1).");
        prm.declare_entry("Crack limit",
                          "1",
                          Double(0., 1.),
                          "Fracture indicator (0 at the peak, 1 fully "
                          "softened) at which a point counts as cracked "
                          "(dimensionless).");

        const HoffmanParameters defaults;
        const PlyStrengths     &f = defaults.strengths;
        prm.enter_subsection("Strengths");
        const std::pair<const char *, std::pair<double, const char *>>
          strengths[] = {
            {"Xt", {f.Xt, "fibre tensile strength"}},
            {"Xc", {f.Xc, "fibre compressive strength (positive)"}},
            {"Yt", {f.Yt, "in-plane transverse tensile strength"}},
            {"Yc",
             {f.Yc,
              "in-plane transverse compressive strength (positive; "
              "26.8 is the seed's value)"}},
            {"Zt", {f.Zt, "through-thickness tensile strength"}},
            {"Zc", {f.Zc, "through-thickness compressive strength"}},
            {"S12", {f.S12, "in-plane shear strength"}},
            {"S23", {f.S23, "transverse shear strength 2-3"}},
            {"S31", {f.S31, "transverse shear strength 3-1"}}};
        for (const auto &e : strengths)
          prm.declare_entry(e.first,
                            dealii::Utilities::to_string(e.second.first),
                            Double(),
                            std::string("Hoffman: ") + e.second.second +
                              " (MPa).");
        prm.leave_subsection();

        const FractureEnergies &g = defaults.fracture_energies;
        prm.enter_subsection("Fracture energies");
        const std::pair<const char *, double> energies[] = {
          {"Fibre tension", g.fibre_tension},
          {"Fibre compression", g.fibre_compression},
          {"Matrix tension", g.matrix_tension},
          {"Matrix compression", g.matrix_compression},
          {"Shear", g.shear}};
        for (const auto &e : energies)
          prm.declare_entry(e.first,
                            dealii::Utilities::to_string(e.second),
                            Double(),
                            std::string("Hoffman: fracture energy of the ") +
                              e.first +
                              " mode (N/mm), regularised by the cell size "
                              "(crack band). Default: IM7/8552 (Camanho et "
                              "al., Compos. Sci. Technol. 67 (2007) 2715); "
                              "the seed gives none.");
        prm.leave_subsection();

        const RankineParameters rankine;
        prm.enter_subsection("Rankine");
        prm.declare_entry("Tensile strength",
                          dealii::Utilities::to_string(
                            rankine.tensile_strength),
                          Double(),
                          "Rankine: tensile strength f_t (MPa).");
        prm.declare_entry("Fracture energy",
                          dealii::Utilities::to_string(rankine.fracture_energy),
                          Double(),
                          "Rankine: fracture energy G_f (N/mm).");
        prm.leave_subsection();
      }



      /// Read the entries of declare_model_parameters() into @p m.
      void
      parse_model_parameters(dealii::ParameterHandler &prm,
                             MaterialParameters       &m)
      {
        const std::string section = "Materials/" + m.name;
        m.model                   = prm.get("Model");
        m.crack_direction = prm.get("Crack direction") == "acoustic tensor"
                              ? CrackDirectionMethod::acoustic_tensor
                              : CrackDirectionMethod::fibre;

        m.softening_model = prm.get("Softening model");
        m.smeared_crack.mixed_mode_exponent =
          prm.get_double("Mixed-mode exponent");
        m.smeared_crack.penalty_factor = prm.get_double("Crack penalty factor");
        m.smeared_crack.crack_limit    = prm.get_double("Crack limit");

        HoffmanParameters &h = m.hoffman;
        h.elastic            = m.elastic;
        h.softening          = prm.get_bool("Softening");
        h.residual_softening = prm.get_double("Residual softening factor");
        h.crack_limit        = prm.get_double("Crack limit");
        prm.enter_subsection("Strengths");
        PlyStrengths &f        = h.strengths;
        double *const values[] = {
          &f.Xt, &f.Xc, &f.Yt, &f.Yc, &f.Zt, &f.Zc, &f.S12, &f.S23, &f.S31};
        const char *const names[] = {
          "Xt", "Xc", "Yt", "Yc", "Zt", "Zc", "S12", "S23", "S31"};
        for (unsigned int i = 0; i < 9; ++i)
          {
            *values[i] = prm.get_double(names[i]);
            if (!(*values[i] > 0.))
              throw InputError(section + "/Strengths",
                               names[i],
                               "must be a positive strength (MPa; "
                               "compressive strengths are given as positive "
                               "numbers)");
          }
        prm.leave_subsection();

        prm.enter_subsection("Fracture energies");
        FractureEnergies &g              = h.fracture_energies;
        double *const     energies[]     = {&g.fibre_tension,
                                            &g.fibre_compression,
                                            &g.matrix_tension,
                                            &g.matrix_compression,
                                            &g.shear};
        const char *const energy_names[] = {"Fibre tension",
                                            "Fibre compression",
                                            "Matrix tension",
                                            "Matrix compression",
                                            "Shear"};
        for (unsigned int i = 0; i < 5; ++i)
          {
            *energies[i] = prm.get_double(energy_names[i]);
            if (!(*energies[i] > 0.))
              throw InputError(section + "/Fracture energies",
                               energy_names[i],
                               "must be a positive energy (N/mm)");
          }
        prm.leave_subsection();

        prm.enter_subsection("Rankine");
        RankineParameters &r = m.rankine;
        r.elastic            = m.elastic;
        r.crack_limit        = h.crack_limit;
        r.tensile_strength   = prm.get_double("Tensile strength");
        r.fracture_energy    = prm.get_double("Fracture energy");
        if (!(r.tensile_strength > 0.))
          throw InputError(section + "/Rankine",
                           "Tensile strength",
                           "must be positive (MPa)");
        if (!(r.fracture_energy > 0.))
          throw InputError(section + "/Rankine",
                           "Fracture energy",
                           "must be positive (N/mm)");
        prm.leave_subsection();

        // Convexity and the other checks of the model itself (Hoffman; the
        // others check nothing the entries above have not).
        try
          {
            m.create_model();
          }
        catch (const std::exception &e)
          {
            throw InputError(section, "Strengths", e.what());
          }
      }
    } // namespace



    const Registry<MaterialModelCreator> &
    material_model_registry()
    {
      // The list of ply models: one line per model, in the order of the
      // input's Selection and help text.
      static const Registry<MaterialModelCreator> registry = [] {
        Registry<MaterialModelCreator> r("ply material model");
        r.add("linear elastic", "", [](const MaterialParameters &m) {
          return std::make_shared<const LinearElasticMaterial>(m.elastic);
        });
        r.add("Hoffman",
              "the anisotropic Hoffman criterion, seed eqs. 1-5, with a "
              "smeared crack or the seed's homothetic softening",
              [](const MaterialParameters &m)
                -> std::shared_ptr<const MaterialModel> {
                auto hoffman =
                  std::make_shared<const HoffmanMaterial>(m.hoffman);
                if (m.softening_model == "smeared crack" && m.hoffman.softening)
                  return std::make_shared<const SmearedCrackMaterial>(
                    hoffman, m.smeared_crack);
                return hoffman;
              });
        r.add("Rankine",
              "maximum principal stress with a smeared crack or the seed's "
              "scalar damage",
              [](const MaterialParameters &m)
                -> std::shared_ptr<const MaterialModel> {
                auto rankine =
                  std::make_shared<const RankineMaterial>(m.rankine);
                if (m.softening_model == "smeared crack")
                  return std::make_shared<const SmearedCrackMaterial>(
                    rankine, m.smeared_crack);
                return rankine;
              });
        return r;
      }();
      return registry;
    }



    std::shared_ptr<const MaterialModel>
    MaterialParameters::create_model() const
    {
      return material_model_registry().get(model).create(*this);
    }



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
          declare_model_parameters(prm);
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
          parse_model_parameters(prm, m);
          prm.leave_subsection();
          materials.push_back(m);
        }
      prm.leave_subsection();
      return materials;
    }
  } // namespace material
} // namespace plyfrac
