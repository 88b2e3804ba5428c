#include <plyfrac/base/entry_parsing.h>
#include <plyfrac/base/error_text.h>
#include <plyfrac/base/input_error.h>
#include <plyfrac/base/stream_capture.h>
#include <plyfrac/solver/loading.h>

#include <deal.II/base/utilities.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <iostream>
#include <sstream>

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
        return parse_components<dim>(prm.get(entry), section, entry);
      }



      /// A force: as parse_vector(), and in 2-D a third component only as 0
      /// (the defaults are written for 3-D).
      template <int dim>
      Tensor<1, dim>
      parse_force(ParameterHandler  &prm,
                  const std::string &section,
                  const std::string &entry)
      {
        const Tensor<1, dim> force = parse_vector<dim>(prm, section, entry);
        const auto parts = Utilities::split_string_list(prm.get(entry));
        if (dim == 2 && parts.size() == 3 &&
            Utilities::string_to_double(parts[2]) != 0.)
          throw InputError(section,
                           entry,
                           "has a z component (" + parts[2] +
                             ") in a 2-D model: give two components");
        return force;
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



      void
      declare_history(ParameterHandler &prm)
      {
        prm.declare_entry("History",
                          "constant",
                          Patterns::Anything(),
                          history_help);
      }
    } // namespace



    template <int dim>
    void
    LoadingParameters<dim>::declare_parameters(ParameterHandler &prm,
                                               const LoadCounts &counts)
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
      prm.declare_entry(
        "Pinned points",
        "",
        Patterns::Anything(),
        "Points where displacement components are zero, as 'coordinates : "
        "components' separated by ';', e.g. '10, 0 : x' (coordinates in mm; "
        "components x, y, z or several, e.g. 'xy'). Every node at the point "
        "is held: use it to remove a rigid-body mode.");
      prm.leave_subsection();

      prm.enter_subsection("Loads");
      for (unsigned int k = 0; k < counts.point; ++k)
        {
          prm.enter_subsection(section_name("Point load", k));
          prm.declare_entry("Position",
                            "0, 0, 0",
                            Patterns::List(Patterns::Double(), 2, 3),
                            "Point (mm); the load acts on the nearest mesh "
                            "vertex.");
          declare_vector(prm, "Force", "Force vector (N); 0 = none.");
          declare_history(prm);
          prm.leave_subsection();
        }
      for (unsigned int k = 0; k < counts.patch; ++k)
        {
          prm.enter_subsection(section_name("Patch load", k));
          prm.declare_entry("Boundary id",
                            "-1",
                            Patterns::Integer(-1),
                            "Boundary id carrying the patch load (-1 = "
                            "none).");
          declare_vector(prm, "Patch center", "Centre of the patch box (mm).");
          prm.declare_entry("Patch size",
                            "1e30, 1e30, 1e30",
                            Patterns::List(Patterns::Double(0.), 2, 3),
                            "Extent of the patch box (mm): faces of the "
                            "boundary id whose centres lie inside carry the "
                            "load.");
          declare_vector(prm,
                         "Total force",
                         "Total force (N), spread as a uniform traction "
                         "(MPa) over the patch.");
          declare_history(prm);
          prm.leave_subsection();
        }
      for (unsigned int k = 0; k < counts.traction; ++k)
        {
          prm.enter_subsection(section_name("Boundary traction", k));
          prm.declare_entry("Boundary id",
                            "-1",
                            Patterns::Integer(-1),
                            "Boundary id carrying the traction (-1 = none).");
          prm.declare_entry(
            "Traction",
            "0; 0; 0",
            Patterns::Anything(),
            "Traction vector (MPa) as expressions in x, y (and z in 3-D; "
            "mm), one per component separated by ';', e.g. '0; -2*x' (a "
            "third component is ignored in 2-D). Functions as in deal.II's "
            "FunctionParser, with if(condition, a, b).");
          declare_history(prm);
          prm.leave_subsection();
        }
      for (unsigned int k = 0; k < counts.body; ++k)
        {
          prm.enter_subsection(section_name("Body force", k));
          declare_vector(prm,
                         "Force density",
                         "Body force density (N/mm^3); 0 = none.");
          declare_history(prm);
          prm.leave_subsection();
        }
      prm.leave_subsection();

      prm.enter_subsection("Initial conditions");
      prm.declare_entry("Velocity",
                        "",
                        Patterns::Anything(),
                        "Initial velocity (mm/s) of the explicit solver: dim "
                        "expressions in x, y (, z) (mm) separated by ';', "
                        "e.g. 'if(x < 0, 1000, -1000); 0'; empty = at rest. "
                        "Prescribed DoFs keep their prescribed motion.");
      prm.leave_subsection();
    }



    template <int dim>
    void
    LoadingParameters<dim>::parse_parameters(ParameterHandler &prm,
                                             const LoadCounts &counts)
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
      parse_pinned_points(prm.get("Pinned points"));
      prm.leave_subsection();

      prm.enter_subsection("Loads");
      point_loads.clear();
      for (unsigned int k = 0; k < counts.point; ++k)
        {
          PointLoad<dim> load;
          load.section = "Loads/" + section_name("Point load", k);
          prm.enter_subsection(section_name("Point load", k));
          load.position =
            Point<dim>(parse_vector<dim>(prm, load.section, "Position"));
          load.force   = parse_force<dim>(prm, load.section, "Force");
          load.history = parse_history(prm, load.section, "History");
          prm.leave_subsection();
          if (load.force.norm() > 0.)
            point_loads.push_back(load);
        }
      patch_loads.clear();
      for (unsigned int k = 0; k < counts.patch; ++k)
        {
          PatchLoad<dim> load;
          load.section = "Loads/" + section_name("Patch load", k);
          prm.enter_subsection(section_name("Patch load", k));
          load.boundary = prm.get_integer("Boundary id");
          load.center =
            Point<dim>(parse_vector<dim>(prm, load.section, "Patch center"));
          load.size    = parse_vector<dim>(prm, load.section, "Patch size");
          load.force   = parse_force<dim>(prm, load.section, "Total force");
          load.history = parse_history(prm, load.section, "History");
          prm.leave_subsection();
          if (load.boundary >= 0 && load.force.norm() > 0.)
            patch_loads.push_back(load);
        }
      traction_loads.clear();
      for (unsigned int k = 0; k < counts.traction; ++k)
        {
          TractionLoad<dim> load;
          load.section = "Loads/" + section_name("Boundary traction", k);
          prm.enter_subsection(section_name("Boundary traction", k));
          load.boundary = prm.get_integer("Boundary id");
          load.traction =
            parse_vector_field(prm.get("Traction"), load.section, "Traction");
          load.history = parse_history(prm, load.section, "History");
          prm.leave_subsection();
          if (load.boundary >= 0)
            traction_loads.push_back(load);
        }
      body_forces.clear();
      for (unsigned int k = 0; k < counts.body; ++k)
        {
          BodyForce<dim> load;
          load.section = "Loads/" + section_name("Body force", k);
          prm.enter_subsection(section_name("Body force", k));
          load.density = parse_force<dim>(prm, load.section, "Force density");
          load.history = parse_history(prm, load.section, "History");
          prm.leave_subsection();
          if (load.density.norm() > 0.)
            body_forces.push_back(load);
        }
      prm.leave_subsection();

      prm.enter_subsection("Initial conditions");
      const std::string velocity = Utilities::trim(prm.get("Velocity"));
      initial_velocity =
        velocity.empty()
          ? nullptr
          : parse_vector_field(velocity, "Initial conditions", "Velocity");
      prm.leave_subsection();
    }



    namespace
    {
      /// Calls @p f(history, subsection, entry, prefix) for the history of
      /// every load and prescribed displacement, with the entry that sets it
      /// and a prefix naming the boundary for a prescribed displacement.
      template <int dim, typename Function>
      void
      for_each_history(const LoadingParameters<dim> &loading, Function f)
      {
        for (const auto &load : loading.point_loads)
          f(load.history, load.section, "History", "");
        for (const auto &load : loading.patch_loads)
          f(load.history, load.section, "History", "");
        for (const auto &load : loading.traction_loads)
          f(load.history, load.section, "History", "");
        for (const auto &load : loading.body_forces)
          f(load.history, load.section, "History", "");
        for (const PrescribedDisplacement &p : loading.prescribed)
          f(p.history,
            "Boundary conditions",
            "Prescribed displacement",
            "the history of boundary " + std::to_string(p.boundary) + ": ");
      }
    } // namespace



    template <int dim>
    void
    LoadingParameters<dim>::check_monotonic_histories(
      const double       end_time,
      const std::string &mode) const
    {
      const std::string why =
        "Path following = " + mode +
        " solves for the load factor t, which falls in a snap-back: every "
        "history must be monotonic over [0, End time] (this one rises and "
        "falls); run a reversing history without path following, or split "
        "the run";
      for_each_history(*this,
                       [&](const TimeFunction &h,
                           const std::string  &section,
                           const std::string  &entry,
                           const std::string  &prefix) {
                         if (!h.monotonic(end_time))
                           throw InputError(section, entry, prefix + why);
                       });
    }



    template <int dim>
    double
    LoadingParameters<dim>::load_level(const double t) const
    {
      double level = 0.;
      for_each_history(*this,
                       [&](const TimeFunction &h,
                           const std::string &,
                           const std::string &,
                           const std::string &) {
                         level += std::abs(h.value(t));
                       });
      return level;
    }



    template <int dim>
    std::vector<bool>
    LoadingParameters<dim>::first_loading_steps(
      const double       end_time,
      const unsigned int load_steps) const
    {
      // Sampled within each step: a turn shorter than a 64th of a step
      // goes unseen.
      const unsigned int  n = 64;
      std::vector<double> level(load_steps * n + 1);
      double              largest = 0.;
      for (unsigned int i = 0; i < level.size(); ++i)
        {
          level[i] = load_level(end_time * i / (load_steps * n));
          largest  = std::max(largest, level[i]);
        }
      const double      tolerance = 1e-9 * largest;
      std::vector<bool> first(load_steps, true);
      double            maximum = level[0];
      for (unsigned int k = 0; k < load_steps; ++k)
        {
          bool rises = true, below = true;
          for (unsigned int j = 0; j < n; ++j)
            {
              const double a = level[k * n + j], b = level[k * n + j + 1];
              rises = rises && b >= a - tolerance && a >= maximum - tolerance;
              below = below && b <= maximum + tolerance;
            }
          if (!rises && !below)
            {
              std::ostringstream s;
              s << "Path following = crack opening follows first loading and "
                   "load-controls unloading and reloading up to the earlier "
                   "maximum; load step "
                << k + 1 << " (t = " << end_time * k / load_steps << " to "
                << end_time * (k + 1) / load_steps
                << " s) has both: the loads' histories turn, or pass their "
                   "earlier maximum, inside it. Choose End time and Load "
                   "steps so that every turn and every return to the "
                   "earlier maximum falls on the end of a step";
              throw InputError("Solver/Static", "Load steps", s.str());
            }
          first[k] = rises;
          for (unsigned int j = 0; j <= n; ++j)
            maximum = std::max(maximum, level[k * n + j]);
        }
      return first;
    }



    template <int dim>
    std::string
    LoadingParameters<dim>::section_name(const std::string &kind,
                                         const unsigned int k)
    {
      return k == 0 ? kind : kind + " " + std::to_string(k + 1);
    }



    LoadCounts
    LoadCounts::scan(const std::string &text)
    {
      LoadCounts                                                counts;
      std::istringstream                                        in(text);
      std::string                                               line;
      const std::pair<const char *, unsigned int LoadCounts::*> kinds[] = {
        {"Point load", &LoadCounts::point},
        {"Patch load", &LoadCounts::patch},
        {"Boundary traction", &LoadCounts::traction},
        {"Body force", &LoadCounts::body}};
      const unsigned int max_loads   = 100;
      unsigned int       line_number = 0;
      while (std::getline(in, line))
        {
          ++line_number;
          // "subsection <kind> <N>", any spacing, a comment after '#'.
          line = Utilities::trim(line.substr(0, line.find('#')));
          std::istringstream words(line);
          std::string        word;
          if (!(words >> word) || word != "subsection")
            continue;
          std::string rest;
          std::getline(words, rest);
          rest                   = Utilities::trim(rest);
          const std::size_t last = rest.find_last_of(' ');
          if (last == std::string::npos)
            continue;
          const std::string number = rest.substr(last + 1);
          if (number.empty() ||
              number.find_first_not_of("0123456789") != std::string::npos)
            continue;
          const std::string kind = Utilities::trim(rest.substr(0, last));
          for (const auto &[name, member] : kinds)
            if (kind == name)
              {
                const std::string where =
                  "line " + std::to_string(line_number) +
                  ", subsection 'Loads/" + kind + " " + number + "': ";
                if (number.size() > 3 || std::stoul(number) > max_loads)
                  throw std::invalid_argument(where + "at most " +
                                              std::to_string(max_loads) +
                                              " loads of a kind");
                if (std::stoul(number) < 2)
                  throw std::invalid_argument(
                    where + "the first load of a kind is 'subsection " + kind +
                    "' (no number), the further ones '" + kind + " 2', '" +
                    kind + " 3', ...");
                counts.*member =
                  std::max<unsigned int>(counts.*member, std::stoul(number));
              }
        }
      return counts;
    }



    template <int dim>
    void
    LoadingParameters<dim>::parse_pinned_points(const std::string &text)
    {
      const std::string section = "Boundary conditions";
      const std::string entry   = "Pinned points";
      pinned.clear();
      for (const std::string &item : Utilities::split_string_list(text, ';'))
        {
          const auto parts = Utilities::split_string_list(item, ':');
          if (parts.size() != 2 || parts[1].empty())
            throw InputError(section,
                             entry,
                             "'" + item +
                               "' is not of the form 'coordinates : "
                               "components'");
          std::vector<double> x;
          try
            {
              x = Utilities::string_to_double(
                Utilities::split_string_list(parts[0]));
            }
          catch (...)
            {}
          if (x.size() != dim)
            throw InputError(section,
                             entry,
                             "'" + parts[0] + "' is not a point of " +
                               std::to_string(dim) + " coordinates");
          Point<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            p[d] = x[d];
          for (const char c : parts[1])
            pinned.emplace_back(
              p, parse_component(std::string(1, c), dim, section, entry));
        }
    }



    template <int dim>
    std::shared_ptr<FunctionParser<dim>>
    LoadingParameters<dim>::parse_vector_field(const std::string &text,
                                               const std::string &section,
                                               const std::string &entry)
    {
      auto components = Utilities::split_string_list(text, ';');
      if (components.size() < dim || components.size() > 3)
        throw InputError(section,
                         entry,
                         "needs " + std::to_string(dim) +
                           " expressions separated by ';' in a " +
                           std::to_string(dim) + "-D model");
      components.resize(dim);
      auto function = std::make_shared<FunctionParser<dim>>(dim);
      // muParser's own report of a parse error goes to std::cerr: keep it
      // there only as part of our message.
      StreamCapture muted;
      try
        {
          function->initialize(dim == 2 ? "x,y" : "x,y,z",
                               components,
                               std::map<std::string, double>());
          Vector<double> value(dim);
          function->vector_value(Point<dim>(), value);
        }
      catch (const std::exception &e)
        {
          // deal.II's message: keep its "Additional information" only.
          const std::string why = plain_error_text(e.what(), 300);
          throw InputError(section,
                           entry,
                           "cannot evaluate '" + text +
                             "' as expressions in x, y" +
                             (dim == 3 ? ", z" : "") + ": " + why);
        }
      return function;
    }



    template struct LoadingParameters<2>;
    template struct LoadingParameters<3>;
  } // namespace solver
} // namespace plyfrac
