#ifndef plyfrac_tests_t300_dcb_3d_h
#define plyfrac_tests_t300_dcb_3d_h

#include <string>

namespace plyfrac_tests
{
  /**
   * A 3-D DCB of two 1 mm T300/1034-C plies (20 x 2 mm, Q1, 40 x 2 cells
   * per ply, every cell a DE, bilinear law, starter crack 8 mm) opened by
   * crack-opening path following to 1.2 mm, solved by Linear solver =
   * direct (KLU).
   */
  inline std::string
  t300_dcb_3d_text()
  {
    return "set Dimension = 3\n"
           "subsection Geometry\n  set Stacking sequence = 0/0\n"
           "  set Ply thicknesses = 1\n  set Cells per ply = 1\n"
           "  set Width = 2\n  set Cells along width = 2\n"
           "  set End faces by ply = true\n"
           "  subsection Laminate\n    set Length = 20\n"
           "    set Cells along length = 40\n  end\nend\n"
           "subsection Finite elements\n  set Degree = 1\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n"
           "    set Initial crack min = -1, -1, 0.9\n"
           "    set Initial crack max = 8, 3, 1.1\n  end\nend\n"
           "subsection Boundary conditions\n  set Symmetry = 11:x, 13:x, 2:y\n"
           "  set Prescribed displacement = 10:z:-1:t; 12:z:1:t\nend\n"
           "subsection Solver\n  set Type = static\n  set End time = 0.6\n"
           "  subsection Static\n    set Load steps = 24\n"
           "    set Max Newton iterations = 30\n"
           "    set Linear solver = direct\n"
           "    set Path following = crack opening\n  end\nend\n";
  }
} // namespace plyfrac_tests

#endif
