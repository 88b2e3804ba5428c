#include <plyfrac/base/input_error.h>
#include <plyfrac/geometry/geometry_parameters.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace plyfrac
{
  namespace geometry
  {
    namespace
    {
      /// @p value if it is > 0, else an InputError naming the entry (a
      /// zero extent gave a misleading message much later).
      double
      positive(const double       value,
               const std::string &section,
               const std::string &entry,
               const std::string &unit)
      {
        if (!(value > 0.))
          {
            std::ostringstream s;
            s << "must be > 0 " << unit << ", not " << value;
            throw InputError(section, entry, s.str());
          }
        return value;
      }
    } // namespace


    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::List;
    using dealii::Patterns::Selection;

    void
    GeometryParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      prm.declare_entry("Type",
                        "laminate",
                        Selection("laminate|bend|gmsh"),
                        "Which mesh to build: 'laminate' (flat plate or strip "
                        "along x), 'bend' (curved laminate of seed section "
                        "5.1), 'gmsh' (quad/hex mesh read from a .msh file).");
      prm.declare_entry("Stacking sequence",
                        "0/90/0",
                        Anything(),
                        "Ply angles in degrees, bottom (inner) ply first, "
                        "separated by '/': e.g. 0/90/0, [0_4/90_4/0_4] (a_n "
                        "repeats a n times), [0/90]s (mirrored). 0 degrees = "
                        "fibres along x (along the arc in a bend), 90 = along "
                        "the width. In 2-D only 0 and 90 are possible.");
      prm.declare_entry("Ply thicknesses",
                        "1",
                        List(Double(0.)),
                        "Thickness of each ply (mm), bottom first; a single "
                        "value applies to every ply.");
      prm.declare_entry("Ply materials",
                        "T300-1034C",
                        List(Anything()),
                        "Material name of each ply (names of subsection "
                        "Materials), bottom first; a single name applies to "
                        "every ply.");
      prm.declare_entry("Cells per ply",
                        "2",
                        List(Integer(1)),
                        "Cells through the thickness of each ply; a single "
                        "value applies to every ply.");
      prm.declare_entry("Width",
                        "10",
                        Double(0.),
                        "Width (mm): in 3-D the extent along y (laminate) or "
                        "along z (bend); in 2-D the out-of-plane width, by "
                        "which forces, reactions and energies are scaled so "
                        "that they are totals (N, mJ).");
      prm.declare_entry("Cells along width",
                        "4",
                        Integer(1),
                        "Cells across the width (3-D only).");

      prm.declare_entry("End faces by ply",
                        "false",
                        dealii::Patterns::Bool(),
                        "Laminate and bend: give the end faces of each ply k "
                        "their own boundary id, 10 + 2k on end 0 (x = 0, or "
                        "the base of the bend) and 11 + 2k on end 1, instead "
                        "of 0 and 1, so that a load or support can act on one "
                        "ply's end (e.g. the arms of a DCB).");
      prm.enter_subsection("Laminate");
      prm.declare_entry("Length", "100", Double(0.), "Length along x (mm).");
      prm.declare_entry("Cells along length",
                        "50",
                        Integer(1),
                        "Cells along x.");
      prm.declare_entry("Distortion",
                        "0",
                        Double(0., 0.4),
                        "Pseudo-random displacement of interior vertices as a "
                        "fraction of the local cell size (0 = regular mesh), "
                        "e.g. for patch tests.");
      prm.leave_subsection();

      prm.enter_subsection("Bend");
      prm.declare_entry("Inner radius", "10", Double(0.), "Inner radius (mm).");
      prm.declare_entry("Arc angle",
                        "120",
                        Double(0., 359.),
                        "Angle of the arc (degrees).");
      prm.declare_entry("Cells along arc",
                        "48",
                        Integer(1),
                        "Cells along the "
                        "arc.");
      prm.leave_subsection();

      prm.enter_subsection("Gmsh");
      prm.declare_entry("Mesh file",
                        "",
                        Anything(),
                        "Gmsh .msh file (ASCII, format 2 or 4) with quad (2-D) "
                        "or hex (3-D) cells; a relative path is looked up from "
                        "the current folder, then from the parameter file's. "
                        "Lengths in mm.");
      prm.declare_entry("Ply physical groups",
                        "",
                        List(Integer(0)),
                        "Physical group tag of the cells of each ply of the "
                        "stacking sequence, in the same order. Physical "
                        "groups of boundary faces become boundary ids.");
      prm.declare_entry("Polar frame",
                        "false",
                        dealii::Patterns::Bool(),
                        "The plies follow circles about the origin (2-D; the "
                        "z axis in 3-D), as in Type = bend: the laminate "
                        "frame is polar (along the arc, radial; fibre angles "
                        "from the arc direction) and all cell faces follow "
                        "those circles (a polar manifold). The mesh's "
                        "vertices should lie on the circles.");
      prm.leave_subsection();
      prm.leave_subsection();
    }



    namespace
    {
      template <typename T>
      std::vector<T>
      expand_to_plies(const std::vector<T> &values,
                      const unsigned int    n_plies,
                      const std::string    &entry)
      {
        if (values.size() == 1)
          return std::vector<T>(n_plies, values[0]);
        if (values.size() != n_plies)
          throw InputError("Geometry",
                           entry,
                           "has " + std::to_string(values.size()) +
                             " values, but the stacking sequence has " +
                             std::to_string(n_plies) +
                             " plies: give one value or one per ply");
        return values;
      }



      bool
      file_exists(const std::string &name)
      {
        std::ifstream f(name);
        return f.good();
      }
    } // namespace



    void
    GeometryParameters::parse_parameters(
      dealii::ParameterHandler       &prm,
      const std::vector<std::string> &known_materials,
      const unsigned int              dim,
      const std::string              &input_directory)
    {
      using dealii::Utilities::split_string_list;
      using dealii::Utilities::string_to_double;
      using dealii::Utilities::string_to_int;

      prm.enter_subsection("Geometry");
      const std::string type_name = prm.get("Type");
      type = (type_name == "laminate" ? GeometryType::laminate
              : type_name == "bend"   ? GeometryType::bend
                                      : GeometryType::gmsh);

      std::vector<double> angles;
      try
        {
          angles = Laminate::parse_stacking_sequence(prm.get("Stacking "
                                                             "sequence"));
        }
      catch (const std::invalid_argument &e)
        {
          throw InputError("Geometry", "Stacking sequence", e.what());
        }
      const unsigned int        n_plies = angles.size();
      const std::vector<double> thicknesses =
        expand_to_plies(string_to_double(
                          split_string_list(prm.get("Ply thicknesses"))),
                        n_plies,
                        "Ply thicknesses");
      const std::vector<std::string> materials =
        expand_to_plies(split_string_list(prm.get("Ply materials")),
                        n_plies,
                        "Ply materials");
      const std::vector<int> cells =
        expand_to_plies(string_to_int(
                          split_string_list(prm.get("Cells per ply"))),
                        n_plies,
                        "Cells per ply");
      width = positive(prm.get_double("Width"), "Geometry", "Width", "(mm)");
      cells_along_width = prm.get_integer("Cells along width");
      end_faces_by_ply  = prm.get_bool("End faces by ply");

      material_names = known_materials;
      laminate.plies.clear();
      for (unsigned int p = 0; p < n_plies; ++p)
        {
          Ply ply;
          ply.angle     = angles[p];
          ply.thickness = thicknesses[p];
          ply.cells     = cells[p];
          if (!(ply.thickness > 0.))
            throw InputError("Geometry",
                             "Ply thicknesses",
                             "ply thicknesses must be positive (mm)");
          const auto found = std::find(known_materials.begin(),
                                       known_materials.end(),
                                       materials[p]);
          if (found == known_materials.end())
            throw InputError("Geometry",
                             "Ply materials",
                             "the material '" + materials[p] + "' of ply " +
                               std::to_string(p) +
                               " is not among the names of subsection "
                               "Materials ('Names')");
          ply.material = found - known_materials.begin();
          if (dim == 2)
            {
              const double a = std::fmod(std::abs(ply.angle), 180.);
              if (a != 0. && a != 90.)
                throw InputError(
                  "Geometry",
                  "Stacking sequence",
                  "ply " + std::to_string(p) + " has the angle " +
                    std::to_string(ply.angle) +
                    " degrees; a 2-D model is a cross-section (plane strain "
                    "or plane stress) and can only hold 0 and 90 degree "
                    "plies: other angles couple in-plane and out-of-plane "
                    "shear and need a 3-D model");
            }
          laminate.plies.push_back(ply);
        }

      prm.enter_subsection("Laminate");
      length             = positive(prm.get_double("Length"),
                        "Geometry/Laminate",
                        "Length",
                        "(mm)");
      cells_along_length = prm.get_integer("Cells along length");
      distortion         = prm.get_double("Distortion");
      prm.leave_subsection();

      prm.enter_subsection("Bend");
      inner_radius    = positive(prm.get_double("Inner radius"),
                              "Geometry/Bend",
                              "Inner radius",
                              "(mm)");
      arc_angle       = positive(prm.get_double("Arc angle"),
                           "Geometry/Bend",
                           "Arc angle",
                           "(degrees)");
      cells_along_arc = prm.get_integer("Cells along arc");
      prm.leave_subsection();

      prm.enter_subsection("Gmsh");
      mesh_file = prm.get("Mesh file");
      ply_physical_groups.clear();
      for (const int tag :
           string_to_int(split_string_list(prm.get("Ply physical groups"))))
        ply_physical_groups.push_back(tag);
      polar_frame = prm.get_bool("Polar frame");
      prm.leave_subsection();
      prm.leave_subsection();

      if (type == GeometryType::gmsh)
        {
          if (mesh_file.empty())
            throw InputError("Geometry/Gmsh",
                             "Mesh file",
                             "Geometry/Type is gmsh but no mesh file is given");
          if (!file_exists(mesh_file) && mesh_file[0] != '/' &&
              file_exists(input_directory + "/" + mesh_file))
            mesh_file = input_directory + "/" + mesh_file;
          if (!file_exists(mesh_file))
            throw InputError("Geometry/Gmsh",
                             "Mesh file",
                             "cannot open the mesh file '" + mesh_file + "'");
          if (ply_physical_groups.size() != n_plies)
            throw InputError("Geometry/Gmsh",
                             "Ply physical groups",
                             "needs one physical group tag per ply of the "
                             "stacking sequence (" +
                               std::to_string(n_plies) + ")");
        }
    }
  } // namespace geometry
} // namespace plyfrac
