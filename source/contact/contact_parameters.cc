#include <plyfrac/base/entry_parsing.h>
#include <plyfrac/base/input_error.h>
#include <plyfrac/contact/contact_parameters.h>

#include <deal.II/base/utilities.h>

namespace plyfrac
{
  namespace contact
  {
    using namespace dealii;

    template <int dim>
    void
    ContactParameters<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      prm.declare_entry("Surfaces",
                        "",
                        Patterns::List(Patterns::Integer(0)),
                        "Boundary ids of the surfaces in penalty contact "
                        "(explicit solver): every face of these ids may touch "
                        "every face of another id, wherever the bodies move; "
                        "the pairs come from the global search. Empty = none.");
      prm.declare_entry(
        "Opened DE faces",
        "false",
        Patterns::Bool(),
        "Explicit solver: the faces of the DE region that have opened (crack "
        "faces, and interlaminar faces all of whose points have failed) join "
        "the global search with both of their sides, from the step after "
        "they open: they meet each other and the Surfaces wherever the "
        "fragments move, with the penalty and friction below (in the "
        "statistics under the boundary id 200 + the ply's index). Faces of cells that share a vertex do not "
        "meet, except the two sides of one face. An opened face's own law "
        "then no longer acts. False: opened faces touch only their own "
        "partner, through the failed state of their law (small sliding).");
      prm.declare_entry("Tied surfaces",
                        "",
                        Patterns::Anything(),
                        "Pairs 'a:b' of boundary ids separated by ';': "
                        "independently meshed bodies that share no nodes, "
                        "joined where these surfaces meet. Every Gauss point "
                        "of the surface with the smaller faces is coupled, "
                        "for the whole run, to the closest point of the "
                        "other surface's cell found on the initial mesh "
                        "(also on another rank), exactly like a face shared "
                        "by the two cells: the interlaminar law of "
                        "Discrete elements/Interlaminar where both cells are "
                        "DE plies of different ids, else the unbreakable "
                        "interior-penalty coupling of the DE faces (the FE-DE "
                        "transition). Static and explicit solvers.");
      prm.declare_entry("Tie tolerance",
                        "1e-6",
                        Patterns::Double(0.),
                        "Largest distance (mm) between a tied Gauss point and "
                        "the partner surface at t = 0; a point farther away "
                        "is an input error.");
      prm.declare_entry(
        "Penalty factor",
        "0.1",
        Patterns::Double(0.),
        "Normal contact penalty (MPa/mm) = this factor (dimensionless) x the "
        "largest Young's modulus of the materials / the narrowest width "
        "across a contact face of the cells (the impactor: of the face's "
        "cell). The default 0.1 keeps a contact point's frequency at about "
        "0.2 of the mesh's highest one, so that it is resolved by the "
        "stable time step and does not lower it; sliding with friction "
        "then stays in contact (user guide, \"Contact between bodies\"). "
        "Stiffer penalties (3 and more) follow wave fronts across a contact "
        "more closely but chatter under friction and shorten the stable "
        "step (factor 3: to about 0.7).");
      prm.declare_entry("Tangential penalty ratio",
                        "1",
                        Patterns::Double(0.),
                        "Tangential (stick) penalty / normal penalty "
                        "(dimensionless).");
      prm.declare_entry("Friction coefficient",
                        "0",
                        Patterns::Double(0.),
                        "Coulomb friction coefficient mu (dimensionless): a "
                        "point slips when its tangential traction reaches mu "
                        "times its contact pressure.");
      prm.declare_entry(
        "Normal damping ratio",
        "0.2",
        Patterns::Double(0., 1.),
        "Viscous damping of the contact pressure, as a fraction of the "
        "critical damping c = 2 sqrt(eps_n rho h / 2) of a contact point's "
        "penalty spring eps_n (MPa/mm) against the surface layer of its cell "
        "(width h in mm, the largest density rho of the materials in "
        "t/mm^3): the pressure is eps_n (-g) - c dg/dt, never negative "
        "(dimensionless; 0 = undamped). Without it a body resting or "
        "sliding on another under a steady load bounces on the penalty "
        "springs (chatter), and an impactor's force drops to zero between "
        "bounces. It dissipates energy at every impact and lowers the "
        "rebound (the contact_energy_mJ column includes its work).");
      prm.declare_entry("Search buffer",
                        "0",
                        Patterns::Double(0.),
                        "Faces whose boxes are closer than this (mm) are "
                        "paired; 0 = the largest contact face's diameter.");
      prm.declare_entry("Safety fraction",
                        "0.5",
                        Patterns::Double(0., 1.),
                        "The search is redone when a face has moved by this "
                        "fraction of the buffer since the last one "
                        "(dimensionless).");
      prm.enter_subsection("Impactor");
      prm.declare_entry("Radius",
                        "0",
                        Patterns::Double(0.),
                        "Radius of a rigid spherical impactor (mm); 0 = none.");
      prm.declare_entry("Mass", "0", Patterns::Double(0.), "Its mass (t).");
      prm.declare_entry("Center",
                        "0, 0, 0",
                        Patterns::Anything(),
                        "Its initial centre (mm).");
      prm.declare_entry("Velocity",
                        "0, 0, 0",
                        Patterns::Anything(),
                        "Its initial velocity (mm/s).");
      prm.declare_entry("Surfaces",
                        "",
                        Patterns::List(Patterns::Integer(0)),
                        "Boundary ids of the faces it may hit (penalty from "
                        "Contact/Penalty factor, frictionless).");
      prm.leave_subsection();
      prm.leave_subsection();
    }



    template <int dim>
    void
    ContactParameters<dim>::parse_parameters(ParameterHandler &prm)
    {
      const std::string section = "Contact";
      prm.enter_subsection(section);
      surfaces = parse_boundary_ids(prm.get("Surfaces"), section, "Surfaces");
      opened_faces = prm.get_bool("Opened DE faces");
      tied.clear();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Tied surfaces"), ';'))
        {
          const auto parts = Utilities::split_string_list(item, ':');
          const auto ids   = parts.size() == 2
                               ? parse_boundary_ids(parts[0] + "," + parts[1],
                                                  section,
                                                  "Tied surfaces")
                               : std::vector<types::boundary_id>();
          if (ids.size() != 2 || ids[0] == ids[1])
            throw InputError(section,
                             "Tied surfaces",
                             "'" + item +
                               "' is not a pair a:b of two different "
                               "boundary ids");
          tied.emplace_back(ids[0], ids[1]);
        }
      tie_tolerance    = prm.get_double("Tie tolerance");
      penalty_factor   = prm.get_double("Penalty factor");
      tangential_ratio = prm.get_double("Tangential penalty ratio");
      friction         = prm.get_double("Friction coefficient");
      damping_ratio    = prm.get_double("Normal damping ratio");
      buffer           = prm.get_double("Search buffer");
      safety_fraction  = prm.get_double("Safety fraction");
      prm.enter_subsection("Impactor");
      const std::string impactor = section + "/Impactor";
      impactor_radius            = prm.get_double("Radius");
      impactor_mass              = prm.get_double("Mass");
      impactor_center            = Point<dim>(
        parse_components<dim>(prm.get("Center"), impactor, "Center"));
      impactor_velocity =
        parse_components<dim>(prm.get("Velocity"), impactor, "Velocity");
      impactor_surfaces =
        parse_boundary_ids(prm.get("Surfaces"), impactor, "Surfaces");
      prm.leave_subsection();
      prm.leave_subsection();
      if ((!surfaces.empty() || opened_faces) && !(penalty_factor > 0.))
        throw InputError(section,
                         "Penalty factor",
                         "must be positive when Surfaces are given");
      if (impactor_radius > 0. && !(impactor_mass > 0.))
        throw InputError(impactor, "Mass", "an impactor needs a mass > 0 (t)");
      if (impactor_radius > 0. && impactor_surfaces.empty())
        throw InputError(impactor,
                         "Surfaces",
                         "an impactor needs the boundary ids it may hit");
    }



    template struct ContactParameters<2>;
    template struct ContactParameters<3>;
  } // namespace contact
} // namespace plyfrac
