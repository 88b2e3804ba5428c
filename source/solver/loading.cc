#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/loading.h>

#include <deal.II/base/utilities.h>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      const std::string component_names = "xyz";

      unsigned int
      parse_component(const std::string &text,
                      const unsigned int dim,
                      const std::string &section,
                      const std::string &entry)
      {
        const std::string t = Utilities::trim(text);
        if (t.size() == 1 && component_names.find(t[0]) < dim)
          return component_names.find(t[0]);
        throw InputError(section,
                         entry,
                         "'" + t + "' is not a displacement component of a " +
                           std::to_string(dim) + "-D model (x, y" +
                           (dim == 3 ? ", z)" : ")"));
      }



      template <int dim>
      Tensor<1, dim>
      parse_vector(ParameterHandler  &prm,
                   const std::string &section,
                   const std::string &entry)
      {
        const auto values = Utilities::string_to_double(
          Utilities::split_string_list(prm.get(entry)));
        if (values.size() < dim || values.size() > 3)
          throw InputError(section,
                           entry,
                           "needs " + std::to_string(dim) +
                             " comma-separated components in a " +
                             std::to_string(dim) + "-D model");
        Tensor<1, dim> v;
        for (unsigned int d = 0; d < dim; ++d)
          v[d] = values[d];
        return v;
      }



      TimeFunction
      parse_history(ParameterHandler  &prm,
                    const std::string &section,
                    const std::string &entry)
      {
        try
          {
            return TimeFunction(prm.get(entry));
          }
        catch (const std::invalid_argument &e)
          {
            throw InputError(section, entry, e.what());
          }
      }



      void
      declare_vector(ParameterHandler  &prm,
                     const std::string &name,
                     const std::string &help)
      {
        prm.declare_entry(name,
                          "0, 0, 0",
                          Patterns::List(Patterns::Double(), 2, 3),
                          help + " Two components in 2-D, three in 3-D; a "
                                 "third component is ignored in 2-D.");
      }

      const std::string history_help =
        " Time history: constant, ramp(T), triangle(t_peak, t_end), "
        "smoothstep(T) or an expression in t (times in s).";
    } // namespace



    template <int dim>
    void
    LoadingParameters<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      prm.declare_entry("Clamped",
                        "",
                        Patterns::List(Patterns::Integer(0)),
                        "Boundary ids on which all displacements are zero.");
      prm.declare_entry("Symmetry",
                        "",
                        Patterns::Anything(),
                        "Symmetry (roller) planes as 'id:component' pairs "
                        "separated by commas, e.g. '2:y, 4:z': the normal "
                        "displacement component is zero on that boundary.");
      prm.declare_entry(
        "Prescribed displacement",
        "",
        Patterns::Anything(),
        "Prescribed displacements 'id:component:amplitude:history' separated "
        "by ';', e.g. '1:y:-0.5:ramp(1)': u_component = amplitude (mm) times "
        "the history (constant, ramp(T), triangle(t_peak, t_end), "
        "smoothstep(T) or an expression in t; t in s).");
      prm.leave_subsection();

      prm.enter_subsection("Loads");
      prm.enter_subsection("Point load");
      prm.declare_entry("Position",
                        "0, 0, 0",
                        Patterns::List(Patterns::Double(), 2, 3),
                        "Point (mm); the load acts on the nearest mesh "
                        "vertex.");
      declare_vector(prm, "Force", "Force vector (N).");
      prm.declare_entry("History",
                        "constant",
                        Patterns::Anything(),
                        history_help);
      prm.leave_subsection();
      prm.enter_subsection("Patch load");
      prm.declare_entry("Boundary id",
                        "-1",
                        Patterns::Integer(-1),
                        "Boundary id carrying the patch load (-1 = none).");
      declare_vector(prm, "Patch center", "Centre of the patch box (mm).");
      prm.declare_entry("Patch size",
                        "1e30, 1e30, 1e30",
                        Patterns::List(Patterns::Double(0.), 2, 3),
                        "Extent of the patch box (mm): faces of the boundary "
                        "id whose centres lie inside carry the load.");
      declare_vector(prm,
                     "Total force",
                     "Total force (N), spread as a uniform traction "
                     "(MPa) over the patch.");
      prm.declare_entry("History",
                        "constant",
                        Patterns::Anything(),
                        history_help);
      prm.leave_subsection();
      prm.enter_subsection("Body force");
      declare_vector(prm, "Force density", "Body force density (N/mm^3).");
      prm.declare_entry("History",
                        "constant",
                        Patterns::Anything(),
                        history_help);
      prm.leave_subsection();
      prm.leave_subsection();
    }



    template <int dim>
    void
    LoadingParameters<dim>::parse_parameters(ParameterHandler &prm)
    {
      const std::string bc = "Boundary conditions";
      prm.enter_subsection(bc);
      clamped.clear();
      for (const int id : Utilities::string_to_int(
             Utilities::split_string_list(prm.get("Clamped"))))
        clamped.push_back(id);

      symmetry.clear();
      for (const std::string &pair :
           Utilities::split_string_list(prm.get("Symmetry")))
        {
          const auto parts = Utilities::split_string_list(pair, ':');
          if (parts.size() != 2)
            throw InputError(bc,
                             "Symmetry",
                             "'" + pair + "' is not of the form id:component");
          int id = -1;
          try
            {
              id = Utilities::string_to_int(parts[0]);
            }
          catch (...)
            {}
          if (id < 0)
            throw InputError(bc,
                             "Symmetry",
                             "'" + parts[0] + "' is not a boundary id");
          symmetry.emplace_back(id,
                                parse_component(parts[1], dim, bc, "Symmetry"));
        }

      prescribed.clear();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Prescribed displacement"),
                                        ';'))
        {
          const auto parts = Utilities::split_string_list(item, ':');
          if (parts.size() < 4)
            throw InputError(bc,
                             "Prescribed displacement",
                             "'" + item +
                               "' is not of the form "
                               "id:component:amplitude:history");
          PrescribedDisplacement p;
          try
            {
              p.boundary  = Utilities::string_to_int(parts[0]);
              p.amplitude = Utilities::string_to_double(parts[2]);
            }
          catch (...)
            {
              throw InputError(bc,
                               "Prescribed displacement",
                               "cannot read the boundary id or the amplitude "
                               "in '" +
                                 item + "'");
            }
          p.component =
            parse_component(parts[1], dim, bc, "Prescribed displacement");
          std::string history = parts[3];
          for (unsigned int i = 4; i < parts.size(); ++i)
            history += ":" + parts[i];
          try
            {
              p.history = TimeFunction(history);
            }
          catch (const std::invalid_argument &e)
            {
              throw InputError(bc, "Prescribed displacement", e.what());
            }
          prescribed.push_back(p);
        }
      prm.leave_subsection();

      prm.enter_subsection("Loads");
      prm.enter_subsection("Point load");
      point_position =
        Point<dim>(parse_vector<dim>(prm, "Loads/Point load", "Position"));
      point_force   = parse_vector<dim>(prm, "Loads/Point load", "Force");
      point_history = parse_history(prm, "Loads/Point load", "History");
      prm.leave_subsection();
      prm.enter_subsection("Patch load");
      patch_boundary = prm.get_integer("Boundary id");
      patch_center =
        Point<dim>(parse_vector<dim>(prm, "Loads/Patch load", "Patch center"));
      patch_size    = parse_vector<dim>(prm, "Loads/Patch load", "Patch size");
      patch_force   = parse_vector<dim>(prm, "Loads/Patch load", "Total force");
      patch_history = parse_history(prm, "Loads/Patch load", "History");
      prm.leave_subsection();
      prm.enter_subsection("Body force");
      body_force = parse_vector<dim>(prm, "Loads/Body force", "Force density");
      body_history = parse_history(prm, "Loads/Body force", "History");
      prm.leave_subsection();
      prm.leave_subsection();
    }



    template struct LoadingParameters<2>;
    template struct LoadingParameters<3>;
  } // namespace solver
} // namespace plyfrac
