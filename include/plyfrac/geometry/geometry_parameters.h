#ifndef plyfrac_geometry_geometry_parameters_h
#define plyfrac_geometry_geometry_parameters_h

#include <plyfrac/geometry/laminate.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace plyfrac
{
  namespace geometry
  {
    /// Which geometry builder makes the mesh.
    enum class GeometryType
    {
      laminate,
      bend,
      gmsh
    };

    /**
     * Parameters of subsection "Geometry": the stacking sequence and the
     * builder (flat laminate, curved bend of seed section 5.1, Gmsh file).
     *
     * Axes: on a flat laminate x runs along the length; in 3-D y is the
     * width and z the thickness; in 2-D (a cross-section) y is the thickness
     * and the width is out of plane. A 0 degree ply has its fibres along x,
     * a 90 degree ply along the width. In the bend the arc lies in the x-y
     * plane about the z axis, from angle 0 (base, boundary id 0) to the arc
     * angle (loaded end, boundary id 1); the thickness is radial (inner
     * surface 2, outer surface 3) and the width along z (faces 4 and 5).
     */
    struct GeometryParameters
    {
      GeometryType type = GeometryType::laminate;

      /// Ply angles (degrees), materials (names) and thicknesses (mm).
      Laminate                 laminate;
      std::vector<std::string> material_names;

      /// Extent along y (flat, 3-D) or z (bend, 3-D) in mm; in 2-D the
      /// out-of-plane width by which forces and energies are scaled.
      double width = 10.;

      // Flat laminate.
      double       length             = 100.;
      unsigned int cells_along_length = 50;
      unsigned int cells_along_width  = 4;
      /**
       * Give the end faces of each ply their own boundary id (laminate and
       * bend): ply k's faces on end 0 get 10 + 2k, on end 1 11 + 2k, so a
       * load or support can act on one ply's end (e.g. the arms of a DCB).
       */
      bool   end_faces_by_ply = false;
      double distortion       = 0.;

      // Bend.
      double       inner_radius    = 10.;
      double       arc_angle       = 120.;
      unsigned int cells_along_arc = 48;

      // Gmsh.
      std::string               mesh_file;
      std::vector<unsigned int> ply_physical_groups;
      /// Plies along circles about the origin (Gmsh/Polar frame).
      bool polar_frame = false;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /**
       * Read the subsection. @p known_materials are the names declared in
       * subsection "Materials". @p dim decides which ply angles are allowed
       * (2-D: 0 and 90 only). Throws InputError naming the entry.
       */
      void
      parse_parameters(dealii::ParameterHandler       &prm,
                       const std::vector<std::string> &known_materials,
                       const unsigned int              dim,
                       const std::string              &input_directory);
    };
  } // namespace geometry
} // namespace plyfrac

#endif
