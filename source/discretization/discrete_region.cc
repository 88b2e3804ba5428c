#include <plyfrac/base/entry_parsing.h>
#include <plyfrac/base/input_error.h>
#include <plyfrac/discretization/discrete_region.h>

#include <deal.II/base/utilities.h>

#include <algorithm>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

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
          box_min = parse_point(prm.get("Box min"),
                                "Discrete elements",
                                "Box min",
                                dim);
          box_max = parse_point(prm.get("Box max"),
                                "Discrete elements",
                                "Box max",
                                dim);
          for (unsigned int d = 0; d < dim; ++d)
            if (!(box_max[d] > box_min[d]))
              throw InputError("Discrete elements",
                               "Box max",
                               "must exceed Box min in every coordinate (mm)");
        }
      open_cracked_faces = prm.get_bool("Open faces of cracked cells");
      track_cracks       = prm.get_bool("Crack tracking");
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



    template bool
    DiscreteRegionParameters::contains<2>(const Point<2> &,
                                          const unsigned int) const;
    template bool
    DiscreteRegionParameters::contains<3>(const Point<3> &,
                                          const unsigned int) const;
  } // namespace discretization
} // namespace plyfrac
