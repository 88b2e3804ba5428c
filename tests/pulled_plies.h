// The snap-back case of the path-following tests: 1 x 1 mm plies of 2 mm
// (2-D plane strain, Q1, one cell each), the extrinsic bilinear
// interlaminar law, the bottom on rollers and the top pulled 0.04 mm per
// unit t through the thickness in 100 static load steps.
#ifndef plyfrac_tests_pulled_plies_h
#define plyfrac_tests_pulled_plies_h

#include <string>

namespace plyfrac_tests
{
  /**
   * The case's text with @p stacking (e.g. "0/0"), the DE region's
   * entries @p region (e.g. "  set Region = all\n") and
   * `Path following = ` @p path_following.
   */
  inline std::string
  pulled_plies_text(const std::string &stacking,
                    const std::string &region,
                    const std::string &path_following)
  {
    return "set Dimension = 2\nset Plane assumption = plane strain\n"
           "subsection Geometry\n  set Stacking sequence = " +
           stacking +
           "\n  set Ply thicknesses = 2\n  set Cells per ply = 1\n"
           "  set Width = 1\n  subsection Laminate\n    set Length = 1\n"
           "    set Cells along length = 1\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Discrete elements\n" +
           region +
           "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
           "subsection Boundary conditions\n  set Symmetry = 2:y, 0:x\n"
           "  set Prescribed displacement = 3:y:0.04:t\nend\n"
           "subsection Solver\n  set Type = static\n"
           "  subsection Static\n    set Load steps = 100\n"
           "    set Max Newton iterations = 30\n"
           "    set Path following = " +
           path_following + "\n  end\nend\n";
  }
} // namespace plyfrac_tests

#endif
