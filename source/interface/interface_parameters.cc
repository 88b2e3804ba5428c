#include <plyfrac/base/entry_parsing.h>
#include <plyfrac/base/input_error.h>
#include <plyfrac/interface/interface_parameters.h>

#include <deal.II/base/utilities.h>

#include <utility>

namespace plyfrac
{
  namespace interface
  {
    using namespace dealii;

    namespace
    {
      const std::string section = "Discrete elements/Interlaminar";

    } // namespace



    void
    InterlaminarParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Discrete elements");
      prm.enter_subsection("Interlaminar");
      // "intact" (no law: the intact coupling everywhere), then the
      // registered laws.
      const Registry<InterfaceLawCreator> &laws = interface_law_registry();
      prm.declare_entry("Law",
                        "intact",
                        Patterns::Selection("intact|" + laws.selection()),
                        "Law of the faces between DE cells of different "
                        "plies: 'intact' (never delaminate), " +
                          laws.enumeration() +
                          ". After failure: penalty contact and Coulomb "
                          "friction, never re-bonding.");
      const InterfaceParameters                                      d;
      const std::pair<const char *, std::pair<double, const char *>> entries[] =
        {{"Normal strength", {d.normal_strength, "MPa"}},
         {"Shear strength", {d.shear_strength, "MPa"}},
         {"Mode I energy", {d.mode_I_energy, "N/mm"}},
         {"Mode II energy", {d.mode_II_energy, "N/mm"}},
         {"BK exponent", {d.bk_exponent, "dimensionless"}},
         {"Normal stiffness", {d.normal_stiffness, "N/mm^3; contact penalty"}},
         {"Shear stiffness", {d.shear_stiffness, "N/mm^3; stick penalty"}},
         {"Friction coefficient", {d.friction_coefficient, "dimensionless"}}};
      prm.declare_entry("Initial crack min",
                        "",
                        Patterns::List(Patterns::Double(), 0, 3),
                        "Lower corner (mm) of a box of pre-existing "
                        "delamination: interlaminar faces whose centre lies "
                        "in the box start failed (contact and friction only), "
                        "e.g. the starter crack of a DCB; empty = none. "
                        "Initial crack max must exceed it in every "
                        "coordinate.");
      prm.declare_entry("Initial crack max",
                        "",
                        Patterns::List(Patterns::Double(), 0, 3),
                        "Upper corner (mm) of the box of pre-existing "
                        "delamination (see Initial crack min).");
      for (const auto &e : entries)
        prm.declare_entry(e.first,
                          Utilities::to_string(e.second.first),
                          Patterns::Double(0.),
                          std::string("Interlaminar ") + e.first + " (" +
                            e.second.second +
                            "). Defaults: IM7/8552 (benchmarks of NASA "
                            "CompDam); friction 0.3 has no source.");
      prm.leave_subsection();
      prm.leave_subsection();
    }



    void
    InterlaminarParameters::parse_parameters(ParameterHandler  &prm,
                                             const unsigned int dim)
    {
      prm.enter_subsection("Discrete elements");
      prm.enter_subsection("Interlaminar");
      law                            = prm.get("Law");
      interface.normal_strength      = prm.get_double("Normal strength");
      interface.shear_strength       = prm.get_double("Shear strength");
      interface.mode_I_energy        = prm.get_double("Mode I energy");
      interface.mode_II_energy       = prm.get_double("Mode II energy");
      interface.bk_exponent          = prm.get_double("BK exponent");
      interface.normal_stiffness     = prm.get_double("Normal stiffness");
      interface.shear_stiffness      = prm.get_double("Shear stiffness");
      interface.friction_coefficient = prm.get_double("Friction coefficient");
      has_initial_crack              = !prm.get("Initial crack min").empty() ||
                          !prm.get("Initial crack max").empty();
      if (has_initial_crack)
        {
          initial_crack_min = parse_point(prm.get("Initial crack min"),
                                          section,
                                          "Initial crack min",
                                          dim);
          initial_crack_max = parse_point(prm.get("Initial crack max"),
                                          section,
                                          "Initial crack max",
                                          dim);
        }
      for (unsigned int d = 0; has_initial_crack && d < dim; ++d)
        if (!(initial_crack_max[d] > initial_crack_min[d]))
          throw InputError(section,
                           "Initial crack max",
                           "must exceed Initial crack min in every "
                           "coordinate (mm)");
      if (has_initial_crack && law == "intact")
        throw InputError(section,
                         "Initial crack max",
                         "an initial crack needs a Law other than intact");
      try
        {
          interface.check();
        }
      catch (const std::exception &e)
        {
          throw InputError(section, "Law", e.what());
        }
      prm.leave_subsection();
      prm.leave_subsection();
    }



    template <int dim>
    bool
    InterlaminarParameters::in_initial_crack(const Point<dim> &center) const
    {
      if (!has_initial_crack)
        return false;
      for (unsigned int d = 0; d < dim; ++d)
        if (center[d] < initial_crack_min[d] ||
            center[d] > initial_crack_max[d])
          return false;
      return true;
    }



    template bool
    InterlaminarParameters::in_initial_crack<2>(const Point<2> &) const;
    template bool
    InterlaminarParameters::in_initial_crack<3>(const Point<3> &) const;
  } // namespace interface
} // namespace plyfrac
