#ifndef plyfrac_geometry_laminate_h
#define plyfrac_geometry_laminate_h

#include <string>
#include <vector>

namespace plyfrac
{
  namespace geometry
  {
    /// One ply of a laminate.
    struct Ply
    {
      /// Fibre angle (degrees) about the thickness normal, from the
      /// laminate's length axis (x on flat laminates, the arc in a bend).
      double angle = 0.;
      /// Thickness (mm).
      double thickness = 1.;
      /// Index into the list of material names.
      unsigned int material = 0;
      /// Cells through the ply's thickness.
      unsigned int cells = 1;
    };

    /**
     * A stack of plies, bottom (or inner) ply first. The ply index is the
     * cell's material_id.
     */
    struct Laminate
    {
      std::vector<Ply> plies;

      /**
       * Parse a stacking sequence, bottom ply first: angles separated by
       * '/', optional brackets, "a_n" repeats angle a n times, a trailing
       * "s" mirrors the whole sequence. Examples: "0/90/0",
       * "[0_4/90_4/0_4]", "[0/90]s" = 0/90/90/0.
       * Throws std::invalid_argument with a readable message.
       */
      static std::vector<double>
      parse_stacking_sequence(const std::string &sequence);

      /// Total thickness (mm).
      double
      thickness() const;

      /// Position of the bottom of ply i and, for i = n_plies, the top (mm).
      double
      ply_bottom(const unsigned int i) const;

      /// Ply index that contains the thickness coordinate t (mm).
      unsigned int
      ply_at(const double t) const;

      /// Step sizes of all cells through the thickness (mm), bottom first.
      std::vector<double>
      cell_sizes_through_thickness() const;
    };
  } // namespace geometry
} // namespace plyfrac

#endif
