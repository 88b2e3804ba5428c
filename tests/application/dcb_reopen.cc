// A DCB opened, closed into contact and reopened under crack-opening path
// following (issue 24): IM7/8552 arms of 1.5 mm (2-D plane strain, Q2, one
// cell per arm through the thickness, 0.5 mm along the 30 mm), both DE,
// the bilinear law between them, a starter crack to x = 10 mm; the far
// end held in x, the arm ends at x = 0 moved apart by delta(t) = 0.4 h(t)
// mm, each turn on a step end (0.025 s steps):
//   h: 0 -> 1 over t = 0-1 (first loading: the crack grows),
//      1 -> 0.25 over 1-1.6 (unloading, the arms still open),
//      0.25 -> -0.25 in the one step 1.6-1.625 (closed and pressed into
//      contact within a step: the case of issue 24, item 4),
//      -0.25 -> 1 over 1.625-2.625 (reopening),
//      1 -> 1.5 over 2.625-3.625 (first loading again: the crack grows).
// Path following acts on first loading and load-controls the rest; failed
// points that close or open within an increment make it redo itself in
// halves (Solver/Static/Contact sub-steps, default 1024).
// Checked, from the statistics.csv the run writes:
//  - the crack grows while first loading (delaminated area at t = 1 above
//    the starter crack's 10 mm^2);
//  - unloading follows a straight line P = k delta + c (least squares over
//    its rows; the largest deviation within 0.5 % of P(1));
//  - the arms are pressed into contact at t = 1.625 (P < 0);
//  - the reopening carries no cohesive traction: its rows with delta >=
//    0.1 mm lie on the unloading line within 0.5 % of P(1), the
//    delaminated area never shrinks (no re-bonding), and the cycle t = 1 to
//    2.625 dissipates less than 0.5 % of the internal work at t = 1;
//  - the energy balance: back at delta(1) (t = 2.625) the internal work is
//    that of t = 1 within 0.5 % (the cycle, contact included, is elastic;
//    with Contact sub-steps = 1 it came out 91.6 mJ against 2.3 mJ); the
//    work of the supports equals the internal work at every row within
//    0.5 %;
//  - back at delta(1) the load is that of t = 1 within 0.5 %, and the
//    crack grows again after it;
//  - every row of statistics.csv has the header's number of fields.
// With an argument N: the same with Contact sub-steps = N (not in the
// ctest run).
#include <algorithm>
#include <cmath>

#include "../statistics_file.h"

using namespace plyfrac_tests;

namespace
{
  const std::string history =
    "if(t < 1, t, if(t < 1.6, 1 - 1.25 * (t - 1), if(t < 1.625, 0.25 - 20 * "
    "(t - 1.6), if(t < 2.625, -0.25 + 1.25 * (t - 1.625), 1 + 0.5 * (t - "
    "2.625)))))";

  /// delta(t) (mm): the opening of the arm ends.
  double
  opening(const double t)
  {
    const double h = t < 1.      ? t
                     : t < 1.6   ? 1. - 1.25 * (t - 1.)
                     : t < 1.625 ? 0.25 - 20. * (t - 1.6)
                     : t < 2.625 ? -0.25 + 1.25 * (t - 1.625)
                                 : 1. + 0.5 * (t - 2.625);
    return 0.4 * h;
  }

  std::string
  dcb_text(const std::string &substeps)
  {
    return "set Dimension = 2\nset Plane assumption = plane strain\n"
           "subsection Geometry\n  set Type = laminate\n"
           "  set Stacking sequence = 0/0\n  set Ply thicknesses = 1.5, 1.5\n"
           "  set Ply materials = IM7-8552\n  set Cells per ply = 1\n"
           "  set Width = 1\n  set End faces by ply = true\n"
           "  subsection Laminate\n    set Length = 30\n"
           "    set Cells along length = 60\n  end\nend\n" +
           im7_8552_text() +
           "subsection Finite elements\n  set Degree = 2\nend\n"
           "subsection Discrete elements\n  set Region = all\n"
           "  subsection Interlaminar\n    set Law = bilinear\n"
           "    set Initial crack min = 0, 1.4\n"
           "    set Initial crack max = 10, 1.6\n  end\nend\n"
           "subsection Boundary conditions\n  set Symmetry = 11:x, 13:x\n"
           "  set Prescribed displacement = 10:y:-0.2:" +
           history + "; 12:y:0.2:" + history +
           "\nend\n"
           "subsection Solver\n  set Type = static\n  set End time = 3.625\n"
           "  subsection Static\n    set Load steps = 145\n"
           "    set Max Newton iterations = 30\n"
           "    set Linear solver = direct\n"
           "    set Path following = crack opening\n" +
           (substeps.empty()
              ? ""
              : "    set Contact sub-steps = " + substeps + "\n") +
           "  end\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // An argument sets Contact sub-steps (not in the ctest run).
  solver::SolidModel<2> model(
    model_from_text<2>(dcb_text(argc > 1 ? argv[1] : "")), MPI_COMM_WORLD);
  model.setup();
  const StatisticsTable table = run_with_statistics(model);
  if (!root())
    return failures();

  const auto t           = table.column("time_s");
  const auto increment   = table.column("increment");
  const auto P           = table.column("reaction_12_y_N");
  const auto delaminated = table.column("delaminated_area_mm2");
  const auto W_int       = table.column("internal_energy_mJ");
  const auto W_ext       = table.column("external_work_mJ");
  const auto dissipated  = table.column("dissipated_energy_mJ");
  // The report row of the load step ending at @p time.
  const auto at = [&](const double time) {
    for (unsigned int k = 0; k < t.size(); ++k)
      if (increment[k] == 0. && std::abs(t[k] - time) < 1e-9)
        return k;
    throw std::runtime_error("no report at t = " + std::to_string(time));
  };
  const unsigned int opened = at(1.), unloaded = at(1.6), closed = at(1.625),
                     reopened = at(2.625);

  // The unloading line P = k delta + c (least squares).
  double sx = 0., sy = 0., sxx = 0., sxy = 0., n = 0.;
  for (unsigned int k = opened; k <= unloaded; ++k)
    {
      const double x = opening(t[k]);
      sx += x;
      sy += P[k];
      sxx += x * x;
      sxy += x * P[k];
      n += 1.;
    }
  const double k_line = (n * sxy - sx * sy) / (n * sxx - sx * sx),
               c_line = (sy - k_line * sx) / n;
  const auto off_line = [&](const unsigned int k) {
    return std::abs(P[k] - k_line * opening(t[k]) - c_line) / P[opened];
  };
  double unloading_off = 0., reopening_off = 0.;
  for (unsigned int k = opened; k <= unloaded; ++k)
    unloading_off = std::max(unloading_off, off_line(k));
  for (unsigned int k = closed; k <= reopened; ++k)
    if (opening(t[k]) >= 0.1 - 1e-12)
      reopening_off = std::max(reopening_off, off_line(k));
  unsigned int shrinks = 0;
  double       balance = 0.;
  for (unsigned int k = 1; k < t.size(); ++k)
    {
      if (delaminated[k] < delaminated[k - 1] - 1e-12)
        ++shrinks;
      if (W_int[k] > 0.)
        balance = std::max(balance, std::abs(W_ext[k] - W_int[k]) / W_int[k]);
    }

  std::cout << "# DCB opened, closed and reopened: " << t.size()
            << " rows; P = " << std::setprecision(4) << P[opened]
            << " N at t = 1, " << P[unloaded] << " N at 1.6, " << P[closed]
            << " N at 1.625, " << P[reopened] << " N at 2.625, " << P.back()
            << " N at the end; unloading line P = " << k_line << " delta + "
            << c_line << " N; delaminated " << delaminated[opened] << ", "
            << delaminated[reopened] << ", " << delaminated.back()
            << " mm^2; internal work " << W_int[opened] << ", "
            << W_int[unloaded] << ", " << W_int[closed] << ", "
            << W_int[reopened] << " mJ at t = 1, 1.6, 1.625, 2.625; dissipated "
            << dissipated[opened] << ", " << dissipated[reopened] << " mJ"
            << std::endl;
  check("the crack grew while first loading (beyond the starter's 10 mm^2)",
        delaminated[opened] > 10.5);
  check_range("unloading: largest |P - (k delta + c)| / P(1)",
              unloading_off,
              0.,
              0.005,
              2);
  check("pressed into contact at t = 1.625 (P < 0)", P[closed] < 0.);
  check_range("reopening, delta >= 0.1 mm: largest |P - (k delta + c)| / P(1)",
              reopening_off,
              0.,
              0.005,
              2);
  check("the delaminated area never shrinks (no re-bonding; rows where it "
        "does: " +
          std::to_string(shrinks) + ")",
        shrinks == 0);
  check_range("dissipation of the cycle t = 1 to 2.625 / internal work at "
              "t = 1",
              (dissipated[reopened] - dissipated[opened]) / W_int[opened],
              0.,
              0.005,
              2);
  check_relative("internal work back at delta(1), t = 2.625 (mJ; that at "
                 "t = 1)",
                 W_int[reopened],
                 W_int[opened],
                 0.005,
                 4);
  check_range("largest |work of the supports - internal work| / internal "
              "work",
              balance,
              0.,
              0.005,
              2);
  check_relative("load back at delta(1), t = 2.625 (N; that at t = 1)",
                 P[reopened],
                 P[opened],
                 0.005,
                 4);
  check("the crack grows again after t = 2.625",
        delaminated.back() > delaminated[reopened] + 0.5);
  check_statistics_rows(table);
  return failures();
}
