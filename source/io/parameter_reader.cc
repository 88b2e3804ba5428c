#include <plyfrac/base/error_text.h>
#include <plyfrac/base/input_error.h>
#include <plyfrac/io/input_location.h>
#include <plyfrac/io/parameter_reader.h>
#include <plyfrac/io/probe_fields.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace plyfrac
{
  namespace io
  {
    using namespace dealii;

    namespace
    {
      void
      declare_top_level(ParameterHandler &prm)
      {
        prm.declare_entry("Dimension",
                          "2",
                          Patterns::Integer(2, 3),
                          "Space dimension: 2 (a cross-section in the x-y "
                          "plane, width out of plane) or 3 (solid).");
        prm.declare_entry("Plane assumption",
                          "plane stress",
                          Patterns::Selection("plane stress|plane strain"),
                          "2-D only: 'plane stress' (no stress across the "
                          "width: narrow strip) or 'plane strain' (no strain "
                          "across the width: wide plate, cylindrical "
                          "bending).");
        prm.declare_entry(
          "Kinematics",
          "small strain",
          Patterns::Selection("small strain|finite"),
          "'small strain' (linear strain sym(grad u) and Cauchy stress; a "
          "rigid rotation produces stress) or 'finite' (total Lagrangian: "
          "Green-Lagrange strain, second Piola-Kirchhoff stress in the "
          "reference fibre frame, the geometric tangent; rigid rotations "
          "carry no stress; the interlaminar and crack laws act in the "
          "co-rotated interface frame, also on Contact/Tied surfaces; "
          "doc/theory/kinematics.md).");
        prm.declare_entry("Minimum Jacobian",
                          "0.01",
                          Patterns::Double(0., 1.),
                          "Kinematics = finite: a quadrature point whose "
                          "volume ratio det F (dimensionless) falls below "
                          "this marks an inverted cell; the run stops "
                          "naming the cell.");
        prm.declare_entry(
          "Inverted cells",
          "stop",
          Patterns::Selection("stop|erode"),
          "Kinematics = finite, explicit runs: what a cell with a point "
          "below Minimum Jacobian does. 'stop': the run stops naming the "
          "cell. 'erode': the cell is removed from then on, as explicit "
          "codes do (its internal forces and its DE faces go, its mass "
          "stays on its nodes); the elastic energy it held (mJ) is reported "
          "as eroded energy, part of the internal work.");
        prm.enter_subsection("Finite elements");
        prm.declare_entry("Degree",
                          "2",
                          Patterns::Integer(1, 2),
                          "Polynomial degree of the displacement (1 or 2); "
                          "Q1 cells in thin plies lock in bending.");
        prm.declare_entry("Global refinements",
                          "0",
                          Patterns::Integer(0, 8),
                          "Uniform refinements of the built mesh (each "
                          "halves the cell size).");
        prm.declare_entry("Refined plies",
                          "",
                          Patterns::List(Patterns::Integer(0)),
                          "Plies (0 = first of the stacking sequence) whose "
                          "cells are refined once more after the global "
                          "refinements, e.g. to mesh the arms of a DCB one "
                          "level apart (neighbouring cells may differ by one "
                          "level only).");
        prm.leave_subsection();

        prm.enter_subsection("Output");
        prm.declare_entry("Directory",
                          "output",
                          Patterns::Anything(),
                          "Folder for results; the run copies its input "
                          "(original.prm) and the full parameter set "
                          "(parameters.prm) there. A run locks it "
                          "(.plyfrac.lock): a second run into it refuses to "
                          "start while the first goes on. A rerun first "
                          "removes the files of the earlier run of the same "
                          "Base name (<Base name>.pvd, <Base name>_*.vtu, "
                          ".pvtu, .pvd, .csv, statistics.csv, summary.json, "
                          "original.prm, parameters.prm, the PNGs of "
                          "plyfrac-plot); other files stay.");
        prm.declare_entry("Base name",
                          "solution",
                          Patterns::Anything(),
                          "Base name of the .pvd/.pvtu/.vtu files.");
        prm.declare_entry("Write fields",
                          "true",
                          Patterns::Bool(),
                          "Write VTU/PVTU/PVD files for ParaView.");
        prm.declare_entry("Field interval",
                          "0",
                          Patterns::Integer(0),
                          "Write fields every this many steps (0: only the "
                          "first and the last step).");
        prm.declare_entry("Statistics interval",
                          "1",
                          Patterns::Integer(1),
                          "Append a line to statistics.csv every this many "
                          "steps.");
        prm.declare_entry("Probe points",
                          "",
                          Patterns::Anything(),
                          "Points (mm) whose fields (Probe fields) enter "
                          "statistics.csv and summary.json, separated by "
                          "';', each 'x, y' or 'x, y, z'.");
        prm.declare_entry(
          "Probe fields",
          "displacement",
          Patterns::Anything(),
          "The fields written at every probe point, separated by ',': "
          "displacement (mm; columns probe<k>_ux_mm, ...), velocity (mm/s; "
          "explicit runs), stress (the six global components, MPa), "
          "ply_stress (the six in the ply frame, MPa) or any cell field of "
          "the .vtu files by its name (" +
            probe_field_help() +
            "; stresses in MPa, the others dimensionless): the value of the "
            "cell holding the point, as ParaView shows it; columns "
            "probe<k>_<field>[_<unit>].");
        prm.declare_entry(
          "Checkpoint interval",
          "0",
          Patterns::Integer(0),
          "Write a checkpoint into Directory/checkpoint every this many "
          "steps (explicit: time steps; static: load steps, at their end; "
          "0: none). Resume with 'plyfrac --resume Directory', on any "
          "number of MPI ranks. A checkpoint is also written on SIGTERM or "
          "SIGINT (Ctrl-C), at the end of the step, after which the run "
          "stops.");
        prm.declare_entry(
          "Checkpoint minutes",
          "0",
          Patterns::Double(0.),
          "Write a checkpoint every this many minutes of wall-clock time "
          "(0: none), besides Checkpoint interval.");
        prm.declare_entry("Progress interval",
                          "10",
                          Patterns::Double(0.),
                          "Wall-clock seconds between progress lines (0: "
                          "none): step, time, the time step (explicit) or "
                          "the step's Newton iterations (static), the share "
                          "done and the time left, estimated from the steps "
                          "since the first.");
        prm.declare_entry("Plots",
                          "false",
                          Patterns::Bool(),
                          "At the end of the run, write PNG plots into the "
                          "output folder with plyfrac-plot (installed beside "
                          "plyfrac; needs Python 3 with matplotlib, Debian's "
                          "python3-matplotlib): load against displacement "
                          "(N, mm), energies (mJ) and damaged areas (mm^2) "
                          "over time (s), the C-scan and the fracture map of "
                          "the last field output. A failure to plot is a "
                          "warning; the results stay.");
        prm.declare_entry("Print timing",
                          "true",
                          Patterns::Bool(),
                          "Print wall times (s) per phase of the run (bulk, "
                          "faces, ties, contact search and forces, commit, "
                          "crack insertion, assembly, linear solve, stable "
                          "time step, refinement, output) and the "
                          "throughput at the end (turn off for reproducible "
                          "output).");
        prm.leave_subsection();
      }



      void
      declare_all(ParameterHandler               &prm,
                  const std::vector<std::string> &names,
                  const solver::LoadCounts       &loads)
      {
        declare_top_level(prm);
        geometry::GeometryParameters::declare_parameters(prm);
        material::MaterialParameters::declare_parameters(prm, names);
        solver::LoadingParameters<3>::declare_parameters(prm, loads);
        solver::SolverParameters::declare_parameters(prm);
        contact::ContactParameters<3>::declare_parameters(prm);
        discretization::DiscreteRegionParameters::declare_parameters(prm);
        interface::InterlaminarParameters::declare_parameters(prm);
      }



      /// The text of deal.II's exception after "Additional information:".
      std::string
      plain_message(const std::string &what)
      {
        const std::string out = plain_error_text(what);
        // deal.II says "Line <12> of file <case.prm>: ..."; say it plainly.
        const std::string line = "Line <", file = "> of file <", colon = ">: ";
        // (Some of its messages lack the closing '>' of the file name.)
        const std::size_t a    = out.find(file);
        std::size_t       b    = out.find(colon);
        std::size_t       skip = colon.size();
        if (b == std::string::npos && a != std::string::npos)
          {
            b    = out.find(": ", a + file.size());
            skip = 2;
          }
        if (out.compare(0, line.size(), line) == 0 && a != std::string::npos &&
            b != std::string::npos && a < b)
          return out.substr(a + file.size(), b - a - file.size()) + ", line " +
                 out.substr(line.size(), a - line.size()) + ": " +
                 out.substr(b + skip);
        return out;
      }



      std::vector<Point<3>>
      parse_points(const std::string &text, const unsigned int dim)
      {
        std::vector<Point<3>> points;
        for (const std::string &item : Utilities::split_string_list(text, ';'))
          {
            std::vector<double> c;
            try
              {
                c = Utilities::string_to_double(
                  Utilities::split_string_list(item));
              }
            catch (...)
              {
                throw InputError("Output",
                                 "Probe points",
                                 "cannot read the point '" + item + "'");
              }
            if (c.size() < dim || c.size() > 3)
              throw InputError("Output",
                               "Probe points",
                               "the point '" + item + "' needs " +
                                 std::to_string(dim) + " coordinates");
            Point<3> p;
            for (unsigned int d = 0; d < c.size(); ++d)
              p[d] = c[d];
            points.push_back(p);
          }
        return points;
      }



      /// Inverted cells = erode needs an explicit run with finite
      /// kinematics and no refinement (the erosion flags are per cell).
      template <int dim>
      void
      check_erosion(const solver::ModelParameters<dim> &model)
      {
        if (!model.erode_inverted_cells)
          return;
        if (!model.finite_kinematics())
          throw InputError("",
                           "Inverted cells",
                           "erode needs Kinematics = finite (in small strain "
                           "no cell inverts: det F is not evaluated)");
        if (model.solver.type != solver::SolverType::explicit_dynamics)
          throw InputError("",
                           "Inverted cells",
                           "erode works with the explicit solver only "
                           "(Solver/Type = explicit); a static run stops at "
                           "an inverted cell");
        if (model.solver.refinement_threshold > 0.)
          throw InputError("",
                           "Inverted cells",
                           "erode cannot be combined with refinement "
                           "(Solver/Refinement/Failure index threshold > 0) "
                           "yet");
      }



      template <int dim>
      void
      parse_model(ParameterHandler               &prm,
                  const std::vector<std::string> &names,
                  const solver::LoadCounts       &loads,
                  const std::string              &input_directory,
                  const std::vector<Point<3>>    &probes,
                  solver::ModelParameters<dim>   &model)
      {
        if (dim == 2)
          model.assumption = prm.get("Plane assumption") == "plane strain"
                               ? material::PlaneAssumption::plane_strain
                               : material::PlaneAssumption::plane_stress;
        else
          model.assumption = material::PlaneAssumption::three_dimensional;
        model.kinematics           = prm.get("Kinematics") == "finite"
                                       ? solver::Kinematics::finite
                                       : solver::Kinematics::small_strain;
        model.minimum_jacobian     = prm.get_double("Minimum Jacobian");
        model.erode_inverted_cells = prm.get("Inverted cells") == "erode";
        prm.enter_subsection("Finite elements");
        model.degree             = prm.get_integer("Degree");
        model.global_refinements = prm.get_integer("Global refinements");
        model.refined_plies.clear();
        for (const std::string &p :
             Utilities::split_string_list(prm.get("Refined plies")))
          model.refined_plies.push_back(Utilities::string_to_int(p));
        prm.leave_subsection();
        model.materials = material::MaterialParameters::parse_parameters(prm);
        model.geometry.parse_parameters(prm, names, dim, input_directory);
        model.loading.parse_parameters(prm, loads);
        model.solver.parse_parameters(prm);
        // Load-point control needs monotonic histories; crack-opening
        // control needs each step to be first loading or not.
        if (model.solver.type == solver::SolverType::static_implicit &&
            model.solver.load_point_control)
          model.loading.check_monotonic_histories(model.solver.end_time,
                                                  "load point");
        if (model.solver.type == solver::SolverType::static_implicit &&
            model.solver.path_following)
          model.loading.first_loading_steps(model.solver.end_time,
                                            model.solver.load_steps);
        model.contact.parse_parameters(prm);
        if (model.contact.active() &&
            model.solver.type != solver::SolverType::explicit_dynamics)
          throw InputError(
            !model.contact.surfaces.empty() || model.contact.opened_faces
              ? "Contact"
              : "Contact/Impactor",
            !model.contact.surfaces.empty() ? "Surfaces"
            : model.contact.opened_faces    ? "Opened DE faces"
                                            : "Radius",
            "contact works with the explicit solver only (Solver/"
            "Type = explicit; Tied surfaces work with both)");
        if (!model.contact.tied.empty() &&
            model.solver.refinement_threshold > 0.)
          throw InputError("Contact",
                           "Tied surfaces",
                           "tied surfaces cannot be combined with refinement "
                           "(Solver/Refinement/Failure index threshold > 0) "
                           "yet");
        model.discrete.parse_parameters(prm,
                                        dim,
                                        model.geometry.laminate.plies.size());
        model.interlaminar.parse_parameters(prm, dim);
        check_erosion(model);
        for (const unsigned int ply : model.refined_plies)
          if (ply >= model.geometry.laminate.plies.size())
            throw InputError("Finite elements",
                             "Refined plies",
                             "ply " + std::to_string(ply) +
                               " does not exist: the laminate has " +
                               std::to_string(
                                 model.geometry.laminate.plies.size()) +
                               " plies");
        model.probes.clear();
        for (const Point<3> &p : probes)
          {
            Point<dim> q;
            for (unsigned int d = 0; d < dim; ++d)
              q[d] = p[d];
            model.probes.push_back(q);
          }
      }



      /// Whether @p text has a line that sets an entry or includes a file.
      bool
      sets_an_entry(const std::string &text)
      {
        std::istringstream lines(text);
        std::string        line;
        while (std::getline(lines, line))
          {
            const std::size_t first = line.find_first_not_of(" \t");
            if (first != std::string::npos &&
                (line.compare(first, 4, "set ") == 0 ||
                 line.compare(first, 8, "include ") == 0))
              return true;
          }
        return false;
      }



      /**
       * No entry may give a value that is not a number to compute with:
       * ParameterHandler's Double pattern takes "nan" and "inf". Scans the
       * `set` lines (comments stripped) for the words nan, inf and
       * infinity, and throws InputFileError naming the file, the line and
       * the entry.
       */
      void
      refuse_non_finite_values(const std::string &text, const std::string &name)
      {
        std::istringstream       lines(text);
        std::string              line;
        std::vector<std::string> path;
        unsigned int             number = 0;
        const std::regex         word("[A-Za-z]+");
        while (std::getline(lines, line))
          {
            ++number;
            line = Utilities::trim(line.substr(0, line.find('#')));
            if (line.rfind("subsection ", 0) == 0)
              path.push_back(Utilities::trim(line.substr(11)));
            else if (line == "end" && !path.empty())
              path.pop_back();
            else if (line.rfind("set ", 0) == 0 &&
                     line.find('=') != std::string::npos)
              {
                const std::string entry =
                  Utilities::trim(line.substr(4, line.find('=') - 4));
                const std::string value = line.substr(line.find('=') + 1);
                for (std::sregex_iterator w(value.begin(), value.end(), word),
                     end;
                     w != end;
                     ++w)
                  {
                    std::string lower = w->str();
                    std::transform(lower.begin(),
                                   lower.end(),
                                   lower.begin(),
                                   [](const unsigned char c) {
                                     return std::tolower(c);
                                   });
                    if (lower == "nan" || lower == "inf" || lower == "infinity")
                      {
                        std::string full;
                        for (const auto &p : path)
                          full += p + "/";
                        throw InputFileError(
                          name + ", line " + std::to_string(number) +
                          ", entry '" + full + entry + "': '" + w->str() +
                          "' is not a finite number");
                      }
                  }
              }
          }
      }



      /**
       * No line may be longer than a person writes (deal.II's parser and
       * the checks here handle lines of any length, but a megabyte of one
       * entry name is a broken file): throws InputFileError naming the file
       * and line.
       */
      void
      refuse_long_lines(const std::string &text, const std::string &name)
      {
        const std::size_t  limit = 10000;
        std::istringstream lines(text);
        std::string        line;
        for (unsigned int number = 1; std::getline(lines, line); ++number)
          if (line.size() > limit)
            throw InputFileError(name + ", line " + std::to_string(number) +
                                 ": a line of " + std::to_string(line.size()) +
                                 " characters (at most " +
                                 std::to_string(limit) + ")");
      }



      /**
       * ParameterHandler follows `include <file>` lines (file names as
       * given, from the working directory) without end when a file includes
       * itself, directly or through others: throws InputFileError naming
       * the file and line of the include that closes the cycle. @p chain
       * holds the files being read, outermost first.
       */
      void
      refuse_include_cycles(const std::string        &text,
                            const std::string        &name,
                            std::vector<std::string> &chain)
      {
        const auto canonical = [](const std::string &file) {
          std::error_code error;
          const auto      path = std::filesystem::weakly_canonical(file, error);
          return error ? file : path.string();
        };
        chain.push_back(canonical(name));
        std::istringstream lines(text);
        std::string        line;
        for (unsigned int number = 1; std::getline(lines, line); ++number)
          {
            const std::size_t first = line.find_first_not_of(" \t");
            if (first == std::string::npos ||
                line.compare(first, 8, "include ") != 0)
              continue;
            std::string file = line.substr(first + 8);
            file.erase(0, file.find_first_not_of(" \t"));
            const std::size_t hash = file.find('#');
            if (hash != std::string::npos)
              file.erase(hash);
            file.erase(file.find_last_not_of(" \t\r") + 1);
            const std::string path = canonical(file);
            if (std::find(chain.begin(), chain.end(), path) != chain.end())
              throw InputFileError(name + ", line " + std::to_string(number) +
                                   ": 'include " + file +
                                   "' includes a file that is already being "
                                   "read (an include cycle)");
            std::ifstream in(file);
            if (!in)
              continue; // deal.II names the missing file
            std::stringstream included;
            included << in.rdbuf();
            refuse_include_cycles(included.str(), file, chain);
          }
        chain.pop_back();
      }



      RunParameters
      parse_text(const std::string &text,
                 const std::string &name,
                 const std::string &input_directory)
      {
        refuse_long_lines(text, name);
        {
          std::vector<std::string> chain;
          refuse_include_cycles(text, name, chain);
        }
        refuse_non_finite_values(text, name);
        RunParameters run;
        run.input_file = name;
        run.input_text = text;

        // Pass 1: the dimension and the material names decide what is
        // declared in pass 2.
        std::vector<std::string> names;
        {
          ParameterHandler first;
          declare_top_level(first);
          material::MaterialParameters::declare_parameters(first, {});
          try
            {
              std::istringstream in(text);
              first.parse_input(in, name, "", true);
            }
          catch (const std::exception &e)
            {
              throw InputFileError(plain_message(e.what()));
            }
          run.dimension = first.get_integer("Dimension");
          names         = material::MaterialParameters::parse_names(first);
        }

        ParameterHandler prm;
        // The numbered loads ("Loads/Point load 2", ...) the text gives.
        solver::LoadCounts loads;
        try
          {
            loads = solver::LoadCounts::scan(text);
          }
        catch (const std::invalid_argument &e)
          {
            throw InputFileError(name + ", " + e.what());
          }
        declare_all(prm, names, loads);
        try
          {
            std::istringstream in(text);
            prm.parse_input(in, name, "", false);
          }
        catch (const std::exception &e)
          {
            throw InputFileError(plain_message(e.what()));
          }

        try
          {
            prm.enter_subsection("Output");
            run.output.directory = prm.get("Directory");
            run.output.base_name = prm.get("Base name");
            if (run.output.base_name.empty() ||
                run.output.base_name.find('/') != std::string::npos)
              throw InputError("Output",
                               "Base name",
                               "needs a file name without '/' (the files "
                               "are <Base name>.pvd, ...), not '" +
                                 run.output.base_name + "'");
            run.output.write_fields   = prm.get_bool("Write fields");
            run.output.field_interval = prm.get_integer("Field interval");
            run.output.statistics_interval =
              prm.get_integer("Statistics interval");
            run.output.progress_interval = prm.get_double("Progress interval");
            run.output.checkpoint_interval =
              prm.get_integer("Checkpoint interval");
            run.output.checkpoint_minutes =
              prm.get_double("Checkpoint minutes");
            run.output.print_timing = prm.get_bool("Print timing");
            run.output.plots        = prm.get_bool("Plots");
            run.output.probe_fields =
              Utilities::split_string_list(prm.get("Probe fields"), ',');
            const auto probes =
              parse_points(prm.get("Probe points"), run.dimension);
            prm.leave_subsection();
            if (run.dimension == 2)
              parse_model(
                prm, names, loads, input_directory, probes, run.model_2d);
            else
              parse_model(
                prm, names, loads, input_directory, probes, run.model_3d);
          }
        catch (const InputError &e)
          {
            const unsigned int line = locate_entry(text, e.subsection, e.entry);
            std::ostringstream message;
            message << name;
            if (line > 0)
              message << ", line " << line;
            message << ", entry '" << e.path() << "': " << e.what();
            throw InputFileError(message.str());
          }

        std::ostringstream full;
        prm.print_parameters(full, ParameterHandler::PRM);
        run.full_parameters = full.str();
        return run;
      }
    } // namespace



    RunParameters
    read_parameters_from_text(const std::string &text,
                              const std::string &name,
                              const std::string &input_directory)
    {
      return parse_text(text, name, input_directory);
    }



    RunParameters
    read_parameters(const std::string &filename)
    {
      if (std::filesystem::is_directory(filename))
        throw InputFileError("'" + filename +
                             "' is a directory, not a parameter file");
      std::ifstream in(filename);
      if (!in)
        throw InputFileError("cannot open the parameter file '" + filename +
                             "'");
      std::stringstream buffer;
      buffer << in.rdbuf();
      if (!sets_an_entry(buffer.str()))
        throw InputFileError("the parameter file '" + filename +
                             "' sets no entry (it is empty or only comments); "
                             "plyfrac --print-parameters writes a template");
      const std::size_t slash = filename.rfind('/');
      const std::string directory =
        slash == std::string::npos ? "." : filename.substr(0, slash);
      return parse_text(buffer.str(), filename, directory);
    }



    std::string
    default_parameters()
    {
      ParameterHandler prm;
      declare_all(prm, {"T300-1034C"}, solver::LoadCounts());
      std::ostringstream out;
      prm.print_parameters(out, ParameterHandler::PRM);
      return out.str();
    }


    unsigned int
    locate_entry(const std::string &text,
                 const std::string &subsection,
                 const std::string &entry)
    {
      const std::vector<std::string> path =
        subsection.empty() ? std::vector<std::string>()
                           : Utilities::split_string_list(subsection, '/');
      std::vector<std::string> stack;
      std::istringstream       in(text);
      std::string              line;
      unsigned int             number = 0;
      while (std::getline(in, line))
        {
          ++number;
          std::string l = line.substr(0, line.find('#'));
          l             = Utilities::trim(l);
          if (l.rfind("subsection ", 0) == 0)
            stack.push_back(Utilities::trim(l.substr(11)));
          else if (l == "end" && !stack.empty())
            stack.pop_back();
          else if (l.rfind("set ", 0) == 0)
            {
              const std::size_t eq   = l.find('=');
              const std::string name = Utilities::trim(
                l.substr(4,
                         eq == std::string::npos ? std::string::npos : eq - 4));
              if (name == entry && stack == path)
                return number;
            }
        }
      return 0;
    }

  } // namespace io
} // namespace plyfrac
