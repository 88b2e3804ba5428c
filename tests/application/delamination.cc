// One interlaminar interface in the FE/DE model (issue 4, items 4, 5 and
// 10): two 0.25 mm plies, both DE (FE_DGQ, interior penalty), the interface
// between them with the extrinsic bilinear law (IM7/8552: N = 62.3 MPa,
// S = 92.3 MPa, G_Ic = 0.277, G_IIc = 0.788 N/mm, friction 0.3), under
// displacement control (2-D plane strain, static Newton with GMRES):
//  - mode I: pulled apart, unloaded to a small opening and reloaded;
//  - mode II: sheared off;
//  - friction: opened in mode I, closed into compression, then slid;
//  - mode I again with the top ply one refinement level finer (hanging
//    interlaminar faces): the same peak as the matching mesh (0.1 %).
//
// Checks: the peak reaction is N * area (mode I) or S * area (mode II)
// within 1 % (the law starts from the traction of the load step at which
// the quadratic criterion holds, so the peak may overshoot by up to one
// load increment); the opening from onset to zero traction is 2 G_c / t0
// for the onset traction t0 (linear softening, extrapolated from the last
// two softening steps, 1 %); the interface separates completely and does
// not re-bond on reloading; the energy dissipated by the interface equals
// the work of the support, and both equal G_c * area (to
// 0.5 %); once failed and closed, the sliding face carries mu |sigma_n|
// (1e-6).
#include <array>

#include "../tests.h"

using namespace plyfrac_tests;

namespace
{
  /// Area-weighted mean local jump and traction of the interface points,
  /// and whether all of them soften, at every step.
  struct InterfaceRecorder : public Recorder<2>
  {
    InterfaceRecorder()
        : Recorder<2>(true)
    {}
    void
    report(const solver::SolidModel<2> &model,
           const solver::StepReport<2> &r,
           const solver::VectorType    &u,
           const solver::VectorType    &v) override
    {
      Recorder<2>::report(model, r, u, v);
      Eigen::Vector3d jump           = Eigen::Vector3d::Zero(),
                      traction       = Eigen::Vector3d::Zero(),
                      onset_jump     = Eigen::Vector3d::Zero(),
                      onset_traction = Eigen::Vector3d::Zero();
      double area                    = 0.;
      bool   softening               = true;
      for (const auto &p : model.interface_points())
        {
          jump += p.area * p.state.jump;
          traction += p.area * p.state.traction;
          onset_jump += p.area * p.state.onset_jump;
          onset_traction += p.area * p.state.onset_traction;
          area += p.area;
          softening = softening &&
                      p.state.status == interface::InterfaceStatus::softening;
        }
      if (area > 0.)
        for (Eigen::Vector3d *x :
             {&jump, &traction, &onset_jump, &onset_traction})
          *x /= area;
      jumps.push_back(jump);
      tractions.push_back(traction);
      onset_jumps.push_back(onset_jump);
      onset_tractions.push_back(onset_traction);
      all_softening.push_back(softening);
    }
    std::vector<Eigen::Vector3d> jumps, tractions, onset_jumps, onset_tractions;
    std::vector<bool>            all_softening;
  };

  /**
   * Opening (mm, component @p c of the local jump) from onset to zero
   * traction, extrapolated linearly from the last two steps on which
   * every point softens with at least a tenth of the onset traction;
   * also returns |t0| (MPa).
   */
  std::pair<double, double>
  softening_opening(const InterfaceRecorder &rec, const unsigned int c)
  {
    int last = -1, before = -1;
    for (unsigned int i = 0; i < rec.jumps.size(); ++i)
      if (rec.all_softening[i] && std::abs(rec.tractions[i][c]) >
                                    0.1 * std::abs(rec.onset_tractions[i][c]))
        {
          before = last;
          last   = i;
        }
    if (before < 0)
      return {0., 0.};
    const double j0 = rec.jumps[before][c], j1 = rec.jumps[last][c];
    const double t0 = rec.tractions[before][c], t1 = rec.tractions[last][c];
    const double zero = j1 - t1 * (j1 - j0) / (t1 - t0);
    return {std::abs(zero - rec.onset_jumps[last][c]),
            std::abs(rec.onset_tractions[last][c])};
  }



  /**
   * The mode-I text with its prescribed displacement replaced by
   * @p displacement and its number of load steps by @p steps.
   */
  std::string
  with_loading(std::string        text,
               const std::string &displacement,
               const std::string &steps)
  {
    const auto begin = text.find("3:y:0.02:");
    text.replace(begin, text.find("\nend\n", begin) - begin, displacement);
    text.replace(text.find("Load steps = 400"), 16, "Load steps = " + steps);
    return text;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        text =
    "set Dimension = 2\nset Plane assumption = plane strain\n"
    "subsection Geometry\n  set Stacking sequence = 0/0\n"
    "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
    "  set Width = 1\n  subsection Laminate\n    set Length = 1\n"
    "    set Cells along length = 1\n  end\nend\n"
    "subsection Finite elements\n  set Degree = 1\nend\n"
    "subsection Discrete elements\n  set Region = all\n"
    "  subsection Interlaminar\n    set Law = bilinear\n  end\nend\n"
    "subsection Boundary conditions\n  set Clamped = 2\n"
    "  set Prescribed displacement = 3:y:0.02:if(t<0.5, 2*t, if(t<0.75, "
    "1-(t-0.5)*3.6, 0.1+(t-0.75)*3.6))\nend\n"
    "subsection Solver\n  set Type = static\n"
    "  subsection Static\n    set Load steps = 400\n"
    "    set Max Newton iterations = 30\n  end\nend\n";
  solver::SolidModel<2> model(model_from_text<2>(text), MPI_COMM_WORLD);
  model.setup();
  InterfaceRecorder recorder;
  const auto        summary = solver::run_static(model, recorder);

  double peak = 0., after_failure = 0., after_reload = 0.;
  for (const auto &r : recorder.reports)
    {
      const double R = r.reactions.at(3)[1];
      peak           = std::max(peak, R);
      if (r.time > 0.3 && r.time <= 0.5)
        after_failure = std::max(after_failure, std::abs(R));
      if (r.time > 0.75)
        after_reload = std::max(after_reload, std::abs(R));
    }
  const auto  &last = recorder.reports.back();
  const double N = 62.3, Gc = 0.277;
  std::cout << "# Mode I, one interlaminar interface: " << summary.steps
            << " load steps, " << summary.linear_solver << std::endl;
  check_relative("peak reaction = N * area (N)", peak, N, 0.01, 4);
  const auto opening_I = softening_opening(recorder, 0);
  check_relative("opening from onset to zero traction = 2 G_c / t0 (mm)",
                 opening_I.first,
                 2. * Gc / opening_I.second,
                 0.01,
                 4);
  check_range("reaction after separation (N)", after_failure, 0., 1e-8, 1);
  check_range(
    "reaction on reloading: no re-bonding (N)", after_reload, 0., 1e-8, 1);
  check_relative("dissipated energy = work of the support (mJ)",
                 last.dissipated_energy,
                 last.external_work,
                 0.005,
                 4);
  check_relative("dissipated energy = G_c * area (mJ)",
                 last.dissipated_energy,
                 Gc,
                 0.005,
                 4);

  // Closing the separated faces into contact and opening them again: the
  // run gets through the switch to contact (on this machine the step that
  // first closes the gap is cut back once; whether it is depends on
  // round-off, so only completion is checked); contact pushes back
  // (compressive reaction), the faces never pull, and the contact work is
  // given back on reopening, so the work of the support returns to G_c *
  // area.
  std::string closing = text;
  closing.replace(closing.find("0.1+(t-0.75)*3.6"), 16, "-0.5+(t-0.75)*3");
  closing.replace(closing.find("1-(t-0.5)*3.6"), 13, "1-(t-0.5)*6");
  solver::SolidModel<2> model2(model_from_text<2>(closing), MPI_COMM_WORLD);
  model2.setup();
  Recorder<2> recorder2(true);
  const auto  summary2         = solver::run_static(model2, recorder2);
  double      most_compressive = 0., most_tensile_after = 0.;
  for (const auto &r : recorder2.reports)
    {
      const double R = r.reactions.at(3)[1];
      if (r.time > 0.3)
        {
          most_compressive   = std::min(most_compressive, R);
          most_tensile_after = std::max(most_tensile_after, R);
        }
    }
  std::cout << "# Closing into contact and reopening" << std::endl;
  check("the run gets through contact closure (400 load steps)",
        summary2.steps == 400);
  check("contact pushes back while closed (compressive reaction)",
        most_compressive < -1.);
  check_range("no tension across the failed interface (N)",
              most_tensile_after,
              0.,
              1e-8,
              1);
  check_relative("work of the support after reopening = G_c * area (mJ)",
                 recorder2.reports.back().external_work,
                 Gc,
                 0.005,
                 4);

  // Plies one refinement level apart (hanging interlaminar faces): the
  // same mode-I opening on 2 cells along the length, with the top ply
  // refined once (4 small faces on 2 large ones) and without.
  const auto opened = [&](const bool refined) {
    std::string t = text;
    t.replace(t.find("Cells along length = 1"), 22, "Cells along length = 2");
    if (refined)
      t.replace(t.find("set Degree = 1"),
                14,
                "set Degree = 1\n  set Refined plies = 1");
    t = with_loading(t, "3:y:0.02:ramp(0.5)", "200");
    solver::SolidModel<2> m(model_from_text<2>(t), MPI_COMM_WORLD);
    m.setup();
    Recorder<2> rec(true);
    solver::run_static(m, rec);
    double p = 0.;
    for (const auto &r : rec.reports)
      p = std::max(p, r.reactions.at(3)[1]);
    return std::array<double, 3>{{p,
                                  rec.reports.back().dissipated_energy,
                                  m.interface_statistics().delaminated_area}};
  };
  const auto matching = opened(false), hanging = opened(true);
  std::cout << "# Plies one level apart (hanging interlaminar faces)"
            << std::endl;
  check_relative("peak reaction, hanging / matching faces (N)",
                 hanging[0],
                 matching[0],
                 0.001,
                 4);
  check_relative(
    "dissipated energy = G_c * area (mJ)", hanging[1], Gc, 0.005, 4);
  check_relative("delaminated area (mm^2)", hanging[2], 1., 1e-12, 4);

  // Mode II: the top sheared along x, held in y.
  const std::string shear =
    with_loading(text, "3:x:0.04:t; 3:y:0:constant", "200");
  solver::SolidModel<2> model3(model_from_text<2>(shear), MPI_COMM_WORLD);
  model3.setup();
  InterfaceRecorder recorder3;
  const auto        summary3 = solver::run_static(model3, recorder3);
  double            peak_II  = 0.;
  for (const auto &r : recorder3.reports)
    peak_II = std::max(peak_II, r.reactions.at(3)[0]);
  const double S = 92.3, GIIc = 0.788;
  std::cout << "# Mode II, one interlaminar interface: " << summary3.steps
            << " load steps" << std::endl;
  check_relative("peak reaction = S * area (N)", peak_II, S, 0.01, 4);
  const auto opening_II = softening_opening(recorder3, 1);
  check_relative("slip from onset to zero traction = 2 G_IIc / t0 (mm)",
                 opening_II.first,
                 2. * GIIc / opening_II.second,
                 0.01,
                 4);
  check_range("reaction after separation (N)",
              std::abs(recorder3.reports.back().reactions.at(3)[0]),
              0.,
              1e-8,
              1);
  check_relative("dissipated energy = G_IIc * area (mJ)",
                 recorder3.reports.back().dissipated_energy,
                 GIIc,
                 0.005,
                 4);

  // Residual friction: opened in mode I, closed by 1 um into compression,
  // then slid by 10 um along x. (Opening increments of 0.11 um, as in mode
  // I: with 0.33 um increments Newton at onset sometimes creeps, depending
  // on round-off, and the run fails; see issue 4's note.)
  const std::string slide =
    with_loading(text,
                 "3:x:0.01:if(t<0.4, 0, (t-0.4)/0.6); 3:y:1:if(t<0.3, "
                 "0.02*t/0.3, if(t<0.4, 0.02-0.021*(t-0.3)/0.1, -0.001))",
                 "600");
  solver::SolidModel<2> model4(model_from_text<2>(slide), MPI_COMM_WORLD);
  model4.setup();
  Recorder<2> recorder4(true);
  solver::run_static(model4, recorder4);
  const auto  &end                   = recorder4.reports.back();
  const double pressure              = -end.reactions.at(3)[1];
  const double tangent               = std::abs(end.reactions.at(3)[0]);
  const double mu                    = 0.3;
  double       dissipated_at_closing = 0.;
  for (const auto &r : recorder4.reports)
    if (r.time <= 0.4 + 1e-12)
      dissipated_at_closing = r.dissipated_energy;
  std::cout << "# Friction on the failed interface" << std::endl;
  check("the closed face is compressed (N > 1)", pressure > 1.);
  check_relative(
    "sliding force = mu |normal force| (N)", tangent, mu * pressure, 1e-6, 4);
  // Friction work = mu |N| times the sliding: the 10 um of the support
  // less the elastic shear of the plies (2 * 0.25 mm / G12) and of the
  // stick spring (1 / Ks) under mu |N| (1 mm^2 face), within 1 %.
  const double compliance = 0.5 / 5290. + 1. / 1.54e5;
  check_relative("friction work = mu |N| (10 um - mu |N| c) (mJ)",
                 end.dissipated_energy - dissipated_at_closing,
                 mu * pressure * (0.01 - mu * pressure * compliance),
                 0.01,
                 4);
  return failures();
}
