#include <plyfrac/base/input_error.h>
#include <plyfrac/discretization/discrete_region.h>

#include <deal.II/base/utilities.h>

#include <algorithm>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

    namespace
    {
      /// "x, y[, z]" as a point (mm); throws InputError for @p entry.
      Point<3>
      parse_point(const std::string &text,
                  const std::string &entry,
                  const unsigned int dim,
                  const std::string &section = "Discrete elements")
      {
        const auto parts = Utilities::split_string_list(text);
        if (parts.size() != dim)
          throw InputError(section,
                           entry,
                           "'" + text + "' must have " + std::to_string(dim) +
                             " coordinates (mm)");
        Point<3> p;
        for (unsigned int d = 0; d < dim; ++d)
          try
            {
              p[d] = Utilities::string_to_double(parts[d]);
            }
          catch (...)
            {
              throw InputError(section,
                               entry,
                               "'" + parts[d] + "' is not a number");
            }
        return p;
      }
    } // namespace



    void
    DiscreteRegionParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Discrete elements");
      prm.declare_entry("Region",
                        "none",
                        Patterns::Selection("none|all|box|plies"),
                        "Cells of the discrete-element region, where every "
                        "face may open (FE_DGQ): 'none' (all FE), 'all', "
                        "'box' (cell centres inside Box min .. Box max) or "
                        "'plies' (the plies listed in Plies). Transition "
                        "faces between FE and DE cells never open.");
      prm.declare_entry("Box min",
                        "0, 0, 0",
                        Patterns::Anything(),
                        "Lower corner of the DE box (mm), dim coordinates.");
      prm.declare_entry("Box max",
                        "0, 0, 0",
                        Patterns::Anything(),
                        "Upper corner of the DE box (mm), dim coordinates.");
      prm.declare_entry("Plies",
                        "",
                        Patterns::List(Patterns::Integer(0)),
                        "Plies of the DE region for Region = plies (0 = "
                        "first ply of the stacking sequence).");
      prm.declare_entry("Penalty factor",
                        "0",
                        Patterns::Double(0.),
                        "Interior-penalty factor eta of the intact coupling "
                        "eta (n.C.n)/h (dimensionless; 0 = 2 p (p+1) for "
                        "degree p). Larger values stiffen the coupling and "
                        "shorten the stable explicit time step.");
      prm.declare_entry("Open faces of cracked cells",
                        "false",
                        Patterns::Bool(),
                        "When a point of a DE cell passes its material's "
                        "Crack limit, open the cell's faces to DE cells of "
                        "the same ply whose outward normal lies within 45 "
                        "degrees of the crack normal (the crack direction of "
                        "the material: fibre or acoustic tensor): they then "
                        "carry penalty contact and Coulomb friction only "
                        "(Interlaminar Normal stiffness, Shear stiffness and "
                        "Friction coefficient; N/mm^3, dimensionless), never "
                        "tension, and never close again. false = cracks stay "
                        "smeared in their cells (the default: the bend "
                        "cases' published results are for it).");
      prm.declare_entry(
        "Crack tracking",
        "true",
        Patterns::Bool(),
        "With Open faces of cracked cells: cracks grow as planes. A cracked "
        "DE cell that touches no cracked cell of a ply with the same fibre "
        "angle starts a crack: the plane through its centre normal to its "
        "crack direction. A cracked cell that such a plane crosses continues "
        "it; one that only touches a crack opens nothing. Each crack opens "
        "the faces that separate the cells on either side of its plane: one "
        "connected zig-zag along the crack direction whatever its angle to "
        "the mesh (doc/crack_faces.md). false = each cracked cell opens its "
        "faces within 45 degrees of its crack normal, wherever the smeared "
        "band runs.");
      prm.enter_subsection("Interlaminar");
      prm.declare_entry("Law",
                        "intact",
                        Patterns::Selection(
                          "intact|bilinear|brittle|penalty bond"),
                        "Law of the faces between DE cells of different "
                        "plies: 'intact' (never delaminate), 'bilinear' "
                        "(quadratic-stress onset, then bilinear mixed-mode "
                        "softening with the Benzeggagh-Kenane energy), "
                        "'brittle' (onset, then release) or 'penalty bond' "
                        "(the seed's law: penalty springs Kn, Ks up to onset). "
                        "After failure: penalty contact and Coulomb "
                        "friction, never re-bonding.");
      const interface::InterfaceParameters                            d;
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
    DiscreteRegionParameters::parse_parameters(ParameterHandler  &prm,
                                               const unsigned int dim,
                                               const unsigned int n_plies)
    {
      prm.enter_subsection("Discrete elements");
      const std::string type = prm.get("Region");
      region                 = type == "all"     ? RegionType::all
                               : type == "box"   ? RegionType::box
                               : type == "plies" ? RegionType::plies
                                                 : RegionType::none;
      penalty                = prm.get_double("Penalty factor");
      plies.clear();
      for (const std::string &p :
           Utilities::split_string_list(prm.get("Plies")))
        {
          const unsigned int ply = Utilities::string_to_int(p);
          if (ply >= n_plies)
            throw InputError("Discrete elements",
                             "Plies",
                             "ply " + p + " does not exist: the laminate has " +
                               std::to_string(n_plies) + " plies (0 .. " +
                               std::to_string(n_plies - 1) + ")");
          plies.push_back(ply);
        }
      if (region == RegionType::plies && plies.empty())
        throw InputError("Discrete elements",
                         "Plies",
                         "Region = plies needs at least one ply");
      if (region == RegionType::box)
        {
          box_min = parse_point(prm.get("Box min"), "Box min", dim);
          box_max = parse_point(prm.get("Box max"), "Box max", dim);
          for (unsigned int d = 0; d < dim; ++d)
            if (!(box_max[d] > box_min[d]))
              throw InputError("Discrete elements",
                               "Box max",
                               "must exceed Box min in every coordinate (mm)");
        }
      open_cracked_faces = prm.get_bool("Open faces of cracked cells");
      track_cracks       = prm.get_bool("Crack tracking");
      prm.enter_subsection("Interlaminar");
      interlaminar_law               = prm.get("Law");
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
          const std::string section = "Discrete elements/Interlaminar";
          initial_crack_min         = parse_point(prm.get("Initial crack min"),
                                          "Initial crack min",
                                          dim,
                                          section);
          initial_crack_max         = parse_point(prm.get("Initial crack max"),
                                          "Initial crack max",
                                          dim,
                                          section);
        }
      for (unsigned int d = 0; has_initial_crack && d < dim; ++d)
        if (!(initial_crack_max[d] > initial_crack_min[d]))
          throw InputError("Discrete elements/Interlaminar",
                           "Initial crack max",
                           "must exceed Initial crack min in every "
                           "coordinate (mm)");
      if (has_initial_crack && interlaminar_law == "intact")
        throw InputError("Discrete elements/Interlaminar",
                         "Initial crack max",
                         "an initial crack needs a Law other than intact");
      try
        {
          interface.check();
        }
      catch (const std::exception &e)
        {
          throw InputError("Discrete elements/Interlaminar", "Law", e.what());
        }
      prm.leave_subsection();
      prm.leave_subsection();
    }



    template <int dim>
    bool
    DiscreteRegionParameters::contains(const Point<dim>  &center,
                                       const unsigned int ply) const
    {
      switch (region)
        {
          case RegionType::all:
            return true;
          case RegionType::plies:
            return std::find(plies.begin(), plies.end(), ply) != plies.end();
          case RegionType::box:
            for (unsigned int d = 0; d < dim; ++d)
              if (center[d] < box_min[d] || center[d] > box_max[d])
                return false;
            return true;
          default:
            return false;
        }
    }



    template <int dim>
    bool
    DiscreteRegionParameters::in_initial_crack(const Point<dim> &center) const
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
    DiscreteRegionParameters::in_initial_crack<2>(const Point<2> &) const;
    template bool
    DiscreteRegionParameters::in_initial_crack<3>(const Point<3> &) const;
    template bool
    DiscreteRegionParameters::contains<2>(const Point<2> &,
                                          const unsigned int) const;
    template bool
    DiscreteRegionParameters::contains<3>(const Point<3> &,
                                          const unsigned int) const;
  } // namespace discretization
} // namespace plyfrac
