// Crack bands embedded in a structure (issue 19, "Tests"): softening cells
// surrounded by cells that stay elastic, loaded through the elastic cells
// under displacement control (static Newton, direct solver), with the ply
// material's smeared-crack law.
//
// Materials. T300/1034-C elastic constants (E22 = 11400, G12 = G13 = 6184,
// G23 = 4380 MPa) in every cell (case 4b: isotropic E = 11400, nu = 0.3);
// the cells outside the band are `linear elastic`. The band is one of
//  - Hoffman with the seed's strengths (Yt = Zt = 66.5, Yc = Zc = 26.8,
//    S12 = S23 = S31 = 133.7 MPa), G_Ic = Matrix tension = 0.277 N/mm,
//    G_IIc = Shear = 0.788 N/mm,
//  - the same with Yc = Zc = 268 MPa,
//  - Rankine, f_t = 66.5 MPa, G_f = 0.277 N/mm (both modes).
// With new_model (below) the softening materials also set the entries of
// the smeared-crack law: Softening model = smeared crack, Mixed-mode
// exponent eta = 1.45 (Benzeggagh-Kenane), Crack penalty factor = 1e4.
// Mixed-mode references: G_c = G_Ic + (G_IIc - G_Ic) B^eta with B =
// G_II / (G_I + G_II) = s^2 / (n^2 + s^2) from the final crack jump
// (opening n, sliding s; the energy split of equal penalties, as the
// interlaminar law takes it) once the elastic parts have unloaded.
//
// Ply frame (source/geometry/mesh_builder.cc): in 2-D (x along, y across
// the laminate, z out of plane) a 90-degree ply has its fibres along z and
// ply directions 2 = x, 3 = y; a 0-degree ply 1 = x, 2 = -z, 3 = y. In 3-D
// (plate in x-y, z the thickness) a 90-degree ply has its fibres along y,
// 2 = -x, 3 = z. A 2-D model holds 0 and 90 degree plies only (the
// geometry rejects other angles), so the fibres lie in the model plane
// only at 0 degrees and the bands at 30 and 45 degrees to the fibres are
// 3-D plates.
//
// Every run prints the reaction of the moved face (its peak and last
// value), the external work W = int F . du (trapezoid over the load steps;
// once F ~ 0 it equals the dissipation) and the dissipated energy the model
// reports (StepReport::dissipated_energy). 2-D: Width = 1 mm (areas and
// forces per that width).
//
// 1. Mode I, aligned band (3 laws): a strip 1 mm long (y) of a 90-degree
//    ply, its softening column (normal x) of width h between two elastic
//    columns 0.25 mm wide; x = 0 on symmetry, x = L pulled along x to
//    0.025 mm in 200 steps: transverse tension sigma_22 across the fibres.
//    2-D plane stress Q1 and Q2, 3-D Q1 (0.25 mm thick, one cell through
//    z). Meshes h = 0.25 and 0.125 mm (the band one cell wide; 2 E22 G_Ic /
//    Yt^2 = 1.43 mm, and the whole strip, L = 0.5 + h, is shorter, so it
//    does not snap back). References: peak = Yt x A (2 %), last force < 2 %
//    of the peak, W and the dissipated energy = G_Ic x A (3 %).
// 2. Mode II, shear band (Hoffman): 2-D, a 0-degree ply, the band a row
//    (normal y = ply 3) of height h between two elastic rows 0.08 mm high,
//    6.4 mm long (x, cells 2 h long); y = 0 clamped, y = L moved along x to
//    0.04 mm in 250 steps (u_y = 0): sigma_13 (S31), the crack contains the
//    fibres and slides along them. h = 0.08 and 0.04 mm (2 G13 G_IIc /
//    S31^2 = 0.545 mm; L = 0.16 + h). References: peak = S x A, W and the
//    dissipated energy = G_IIc x A (3 %). The free ends x = 0 and x = 6.4
//    carry no shear, and the grips' couple puts sigma_yy ~ 6 tau L / B into
//    the band near them: over a length of order L at each end the band is
//    loaded differently, so the peak may be off by up to about L / B (3.1
//    to 3.8 %): its tolerance is 2 % + L / B. Rankine is left out: its
//    crack normal in shear is at 45 degrees to the band, and a single
//    crack at 45 degrees cannot take the band's simple shear (no
//    reference).
// 3. Mixed mode (Hoffman): the shear strip with u_y = u_x at y = L. The
//    crack (normal y) opens along (1, 1): n = s, B = 0.5, G_c = 0.4640
//    N/mm; W and the dissipated energy = G_c x A (3 %). With the T300
//    constants the strip is stiffer across the band than along it, so the
//    crack starts mostly in opening (B near 0.2) and ends at 0.5: it
//    dissipated 0.91 G_c(0.5) A, the energy of the mix it went through.
//    The strip therefore has E33 = G13 and no Poisson coupling, and the
//    mix stays 0.5 throughout.
// 4. Bands off the cells (not in the ctest run: run with the argument 4,
//    or 4a, 4a30, 4a45, 4b for a part;
//    they fail today, see main()). (a) A 3-D plate (x-y, 0.0625 mm thick, one
//    cell through z, z = 0 on symmetry) of one Hoffman ply (Yc = 268) whose
//    fibres run at 30 or 45 degrees to x, 0.25 mm wide, 0.875 (30) or 0.625
//    mm (45) long: softening in the cells within 0.15625 mm (2.5 coarse
//    cells) of the fibre line through the centre, so that the cells a
//    crack on the plane of any of them cuts soften too, the 2 x 2 centre
//    cells 5 % weaker (the
//    seed), the other cells elastic; x = 0 and x = L gripped (u_y = 0),
//    x = L pulled along x to 0.04 mm in 250 steps. The crack runs along the
//    fibres through the centre across the width: A = (W / sin a) t. The
//    gripped pieces end apart along x: opening Delta sin a, sliding
//    Delta cos a, B = cos^2 a (0.75, 0.5), G_c = 0.6137 and 0.4640 N/mm.
//    Meshes h = 0.0625 and 0.03125 mm. (b) An isotropic Rankine square
//    (a = 0.3 mm, 2-D plane stress) in pure shear: u_y = 0 on x = 0, u_y =
//    U on x = a, u_x = 0 on y = 0, u_x = U on y = a, the other components
//    free (the field u = U/a (y, x) meets all four, sigma_xx = sigma_yy =
//    0 on the faces), U to 0.018 mm in 200 steps. The principal stress is
//    at 45 degrees to the cells; softening in the cells within 1.5 a/9 of
//    the anti-diagonal, the cells on it next to the centre 5 % weaker, the
//    rest elastic; the crack runs along the anti-diagonal, A = a sqrt(2)
//    x Width, and the two triangles end apart along (1, 1): mode I. 9 x 9
//    and 18 x 18 cells. References: last force < 2 % of the peak, W and the
//    dissipated energy = G_c x A (5 %), the two meshes' dissipated
//    energies within 3 % of each other, and (a) every point past half its
//    softening within 3 h_0 of the fibre line through the centre (in the
//    band). The model's own cracked area is printed.
// 5. Crack normals: the 3-D shear band (a 90-degree ply, the band a column
//    normal to x, 6.4 mm long in y, 0.08 mm thick, Q1, h = 0.08; x = 0
//    clamped, x = L moved along y): in-plane shear sigma_12 (S12), sliding
//    along the fibres. For every point that softens the crack normal's
//    through-thickness component (ply frame 3) is below 1e-6 in magnitude;
//    peak S x A (2 % + L / B), W and dissipated energy G_IIc x A (3 %).
// 6. Closure and no healing (Hoffman Yc = 268, Rankine): the mode I strip
//    (2-D, Q1, h = 0.25) opened to U = 0.025 mm (fully cracked), pushed
//    back to -0.3 U (the band's compression, ~ 110 MPa, stays below Yc),
//    then opened to 1.25 U, 150 steps each. The least-squares slope dF/du
//    of the compressed steps with u < -0.075 U equals the intact slope of
//    the first step within 1 %; reopened (u > 0), the force stays below 1 %
//    of the peak.
//
// Runs that stop (Newton, return map) print the solver's message and count
// as a failure; their checks use the steps recorded up to there. Arguments:
// the numbers of the cases to run (default: all).

#include <plyfrac/solver/time_function.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "../band_mesh.h"

using namespace plyfrac_tests;

namespace
{
  /// The smeared-crack entries of the new material law (issue 19); false
  /// leaves them out, for a library that does not know them yet.
  constexpr bool new_model = true;

  /// Diagnostic: print a map of the largest fracture indicator per cell
  /// (0-9, '.' = intact) of the plates and the square.
  const bool print_maps = std::getenv("PLYFRAC_MAPS") != nullptr;

  constexpr double Yt = 66.5, S = 133.7, G_I = 0.277, G_II = 0.788, eta = 1.45;

  /// Benzeggagh-Kenane critical energy (N/mm) at the mode mix B.
  double
  bk_energy(const double B)
  {
    return G_I + (G_II - G_I) * std::pow(B, eta);
  }

  std::string
  num(const double x)
  {
    std::ostringstream s;
    s << std::setprecision(12) << x;
    return s.str();
  }

  /// A softening law of the band.
  struct Law
  {
    std::string label;
    std::string model; // "Hoffman" or "Rankine"
    double      Yc;    // Hoffman: Yc = Zc (MPa)
  };

  const Law hoffman_seed{"Hoffman, Yc = Zc = 26.8", "Hoffman", 26.8};
  const Law hoffman_268{"Hoffman, Yc = Zc = 268", "Hoffman", 268.};
  const Law rankine{"Rankine", "Rankine", 0.};

  /// Elastic constants: the defaults (T300/1034-C) or isotropic E = 11400,
  /// nu = 0.3.
  /**
   * Case 3: orthotropic constants with E33 = G13 = 11400 MPa and no Poisson
   * coupling, so that the strip's opening (across y = ply 3) and sliding
   * (along x = ply 1) are equally stiff: the crack then opens in the
   * proportion of the applied displacement all along the softening, and
   * G_c(B) of that proportion is the exact reference.
   */
  const std::string proportional_elastic_text =
    "    set Symmetry = orthotropic\n    set E11 = 146800\n"
    "    set E22 = 11400\n    set E33 = 11400\n    set G12 = 6184\n"
    "    set G13 = 11400\n    set G23 = 4380\n    set nu12 = 0\n"
    "    set nu13 = 0\n    set nu23 = 0\n";

  std::string
  elastic_text(const bool isotropic)
  {
    if (!isotropic)
      return "";
    const double E = 11400., nu = 0.3, G = E / (2. * (1. + nu));
    return "    set E11 = " + num(E) + "\n    set E22 = " + num(E) +
           "\n    set G12 = " + num(G) + "\n    set G23 = " + num(G) +
           "\n    set nu12 = " + num(nu) + "\n    set nu23 = " + num(nu) + "\n";
  }

  /// Subsection Materials/<name> of @p law, strengths scaled by @p scale.
  std::string
  softening_material(const std::string &name,
                     const Law         &law,
                     const double       scale,
                     const bool         isotropic = false,
                     const std::string &elastic   = "")
  {
    std::string t = "  subsection " + name + "\n" +
                    (elastic.empty() ? elastic_text(isotropic) : elastic) +
                    "    set Model = " + law.model + "\n";
    if (new_model)
      t += "    set Softening model = smeared crack\n"
           "    set Mixed-mode exponent = 1.45\n"
           "    set Crack penalty factor = 1e4\n";
    if (law.model == "Hoffman")
      t += "    subsection Strengths\n      set Xt = " + num(1730. * scale) +
           "\n      set Xc = " + num(1380. * scale) +
           "\n      set Yt = " + num(Yt * scale) +
           "\n      set Yc = " + num(law.Yc * scale) +
           "\n      set Zt = " + num(Yt * scale) +
           "\n      set Zc = " + num(law.Yc * scale) +
           "\n      set S12 = " + num(S * scale) +
           "\n      set S23 = " + num(S * scale) +
           "\n      set S31 = " + num(S * scale) +
           "\n    end\n    subsection Fracture energies\n"
           "      set Matrix tension = " +
           num(G_I) + "\n      set Shear = " + num(G_II) + "\n    end\n";
    else
      t += "    subsection Rankine\n      set Tensile strength = " +
           num(Yt * scale) + "\n      set Fracture energy = " + num(G_I) +
           "\n    end\n";
    return t + "  end\n";
  }

  std::string
  elastic_material(const std::string &name,
                   const bool         isotropic = false,
                   const std::string &elastic   = "")
  {
    return "  subsection " + name + "\n" +
           (elastic.empty() ? elastic_text(isotropic) : elastic) +
           "    set Model = linear elastic\n  end\n";
  }

  /**
   * Parameter text of a model on the Gmsh file @p mesh whose physical
   * groups 1, 2, ... are the plies of @p materials (names; all at @p angle
   * degrees); @p materials_text is the body of subsection Materials,
   * @p bc that of Boundary conditions.
   */
  std::string
  model_text(const unsigned int              dim,
             const unsigned int              degree,
             const std::string              &mesh,
             const double                    angle,
             const std::vector<std::string> &materials,
             const std::string              &materials_text,
             const std::string              &bc,
             const unsigned int              steps,
             const double                    end_time = 1.)
  {
    std::string stacking, names, groups;
    for (unsigned int p = 0; p < materials.size(); ++p)
      {
        stacking += (p ? "/" : "") + num(angle);
        names += (p ? ", " : "") + materials[p];
        groups += (p ? ", " : "") + std::to_string(p + 1);
      }
    return "set Dimension = " + std::to_string(dim) +
           "\nset Plane assumption = plane stress\n"
           "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = " +
           stacking +
           "\n  set Ply thicknesses = 1\n"
           "  set Ply materials = " +
           names +
           "\n  set Width = 1\n"
           "  subsection Gmsh\n    set Mesh file = " +
           mesh + "\n    set Ply physical groups = " + groups +
           "\n  end\nend\n"
           "subsection Materials\n  set Names = " +
           names + "\n" + materials_text +
           "end\n"
           "subsection Finite elements\n  set Degree = " +
           std::to_string(degree) +
           "\nend\n"
           "subsection Boundary conditions\n" +
           bc +
           "end\n"
           "subsection Solver\n  set Type = static\n  set End time = " +
           num(end_time) + "\n  subsection Static\n    set Load steps = " +
           std::to_string(steps) +
           "\n    set Max Newton iterations = 30\n"
           "    set Linear solver = direct\n  end\nend\n";
  }

  /// A prescribed displacement that does work: u_component of boundary
  /// `boundary` = amplitude x history(t) (mm).
  struct Drive
  {
    unsigned int boundary, component;
    double       amplitude;
  };

  /// What a run gives.
  struct Result
  {
    /// Per recorded step: time, load factor history(t), displacement of
    /// the first drive (mm), its reaction (N).
    std::vector<double> time, lambda, u, force;
    double              work       = 0.; // int sum R . du (mJ)
    double              dissipated = 0.; // the model's, last step (mJ)
    double              crack_area = 0.; // cracked area, all plies (mm^2)
    double              peak = 0., last = 0.;
    std::string         stop;
    unsigned int        n_cells = 0, n_dofs = 0;
  };

  /// Run @p text, record every step, print a summary line.
  template <int dim>
  Result
  run(const std::string                                          &name,
      const std::string                                          &text,
      const std::vector<Drive>                                   &drives,
      const std::string                                          &history,
      const std::function<void(const solver::SolidModel<dim> &)> &after = {})
  {
    const auto              start = std::chrono::steady_clock::now();
    solver::SolidModel<dim> model(model_from_text<dim>(text), MPI_COMM_WORLD);
    model.setup();
    Recorder<dim> recorder(true);
    Result        r;
    r.stop    = run_static_until_stop(model, recorder);
    r.n_cells = model.triangulation.n_global_active_cells();
    r.n_dofs  = model.space->dof_handler.n_dofs();
    const solver::TimeFunction f(history);
    double                     lambda_old = 0., power_old = 0.;
    std::vector<double>        reaction_old(drives.size(), 0.);
    for (const auto &report : recorder.reports)
      {
        if (!(report.time > 0.))
          continue;
        const double        lambda = f.value(report.time);
        std::vector<double> reaction(drives.size(), 0.);
        for (unsigned int d = 0; d < drives.size(); ++d)
          {
            const auto found = report.reactions.find(drives[d].boundary);
            if (found != report.reactions.end())
              reaction[d] = found->second[drives[d].component];
          }
        double power = 0.;
        for (unsigned int d = 0; d < drives.size(); ++d)
          power += drives[d].amplitude * reaction[d];
        r.work += 0.5 * (power + power_old) * (lambda - lambda_old);
        lambda_old = lambda;
        power_old  = power;
        r.time.push_back(report.time);
        r.lambda.push_back(lambda);
        r.u.push_back(drives[0].amplitude * lambda);
        r.force.push_back(reaction[0]);
        r.peak       = std::max(r.peak, reaction[0]);
        r.dissipated = report.dissipated_energy;
        r.crack_area = 0.;
        for (const double a : report.cracked_area)
          r.crack_area += a;
      }
    if (!r.force.empty())
      r.last = r.force.back();
    if (after)
      after(model);
    // Wall time per run on request (PLYFRAC_TIMES set): ctest merges stderr
    // into the compared output, so never by default.
    if (std::getenv("PLYFRAC_TIMES"))
      std::cerr << name << ": "
                << std::chrono::duration<double>(
                     std::chrono::steady_clock::now() - start)
                     .count()
                << " s" << std::endl;
    if (root())
      {
        std::cout << "# " << name << ": " << r.n_cells << " cells, " << r.n_dofs
                  << " DoFs, " << r.time.size() << " steps recorded"
                  << std::setprecision(4) << "; peak " << r.peak << " N, last "
                  << r.last << " N, W = " << r.work << " mJ, dissipated "
                  << r.dissipated << " mJ" << std::endl;
        if (!r.stop.empty())
          std::cout << "  run stopped: " << r.stop.substr(0, r.stop.find('\n'))
                    << std::endl;
      }
    check("  the run reaches its last load step", r.stop.empty());
    return r;
  }

  /// The map of print_maps: @p nx x @p ny cells of size @p h from the
  /// origin (in the x-y plane), top row first.
  template <int dim>
  void
  print_map(const solver::SolidModel<dim> &model,
            const unsigned int             nx,
            const unsigned int             ny,
            const double                   h)
  {
    std::vector<std::string> rows(ny, std::string(nx, '.'));
    for (const auto &p : model.fracture_points())
      {
        const unsigned int i =
                             std::min<unsigned int>(nx - 1, p.location[0] / h),
                           j =
                             std::min<unsigned int>(ny - 1, p.location[1] / h);
        const char c = '0' + std::min(9, int(9.999 * p.fracture_indicator));
        if (rows[j][i] == '.' || rows[j][i] < c)
          rows[j][i] = c;
      }
    for (unsigned int j = ny; j-- > 0;)
      std::cout << "  | " << rows[j] << std::endl;
    if (std::string(std::getenv("PLYFRAC_MAPS")) != "2")
      return;
    // The map's column and row of a cell centre.
    const auto map_cell = [&](const dealii::Point<dim> &x) {
      return std::make_pair(std::min<unsigned int>(nx - 1, x[0] / h),
                            std::min<unsigned int>(ny - 1, x[1] / h));
    };
    // The failure mode per cell (1-6, the largest), 'S' where a point is
    // past its strength but kept elastic (crack tracking).
    std::vector<std::string> modes(ny, std::string(nx, '.'));
    for (const auto &cell : model.triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int q = 0; q < (1u << dim); ++q)
          {
            const auto &state = model.material_state(cell, q);
            const auto [i, j] = map_cell(cell->center());
            if (state.failure_mode != 0)
              modes[j][i] =
                std::max<char>(modes[j][i] == 'S' ? '0' : modes[j][i],
                               '0' + state.failure_mode);
            else if (state.failure_index >= 1. && modes[j][i] == '.')
              modes[j][i] = 'S';
          }
    for (unsigned int j = ny; j-- > 0;)
      std::cout << "  | " << modes[j] << std::endl;
    // Which crack plane (a letter per distinct point on it) each cell uses.
    std::vector<std::string> planes(ny, std::string(nx, '.'));
    std::vector<std::pair<Eigen::Vector3d, char>> seen;
    for (const auto &cell : model.triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int q = 0; q < (1u << dim); ++q)
          {
            const auto &state = model.material_state(cell, q);
            if (state.failure_mode == 0 ||
                state.crack_strain_direction.squaredNorm() == 0.)
              continue;
            char letter = 0;
            for (const auto &s : seen)
              if ((s.first - state.crack_point).norm() < 1e-12)
                letter = s.second;
            if (letter == 0)
              {
                letter = 'a' + seen.size() % 26;
                seen.emplace_back(state.crack_point, letter);
                std::cout << "  plane " << letter << ": point "
                          << state.crack_point.transpose() << ", normal (ply) "
                          << state.crack_normal.transpose() << ", mode "
                          << state.failure_mode << std::endl;
              }
            const auto [i, j] = map_cell(cell->center());
            planes[j][i]      = letter;
          }
    for (unsigned int j = ny; j-- > 0;)
      std::cout << "  | " << planes[j] << std::endl;
  }

  /// Peak, last force and energies of a run against strength x A and
  /// G x A.
  void
  check_band(const Result &r,
             const double  peak_reference,
             const double  peak_tolerance,
             const double  energy_reference,
             const double  energy_tolerance)
  {
    if (peak_reference > 0.)
      check_relative("  peak force (N; strength x A)",
                     r.peak,
                     peak_reference,
                     peak_tolerance,
                     4);
    check_range("  last force / peak", r.last / r.peak, -0.02, 0.02, 3);
    check_relative("  external work int F du (mJ; G x A)",
                   r.work,
                   energy_reference,
                   energy_tolerance,
                   4);
    check_relative("  dissipated energy, model (mJ; G x A)",
                   r.dissipated,
                   energy_reference,
                   energy_tolerance,
                   4);
  }

  /**
   * The strip of cases 1-3, 5 and 6: across the band (along x if
   * @p normal_axis is 0, along y if 1) the cells [side | band | side]
   * (side width @p side, band width h, refinement level @p level halves
   * every cell), along it @p length in cells of @p along; in 3-D one cell
   * of @p thickness through z. Physical groups: 1 elastic, 2 band; sides
   * x = 0, x = x_max, y = 0, y = y_max, z = 0, z = t in 10 .. 15.
   */
  void
  write_strip(const std::string &file,
              const unsigned int dim,
              const unsigned int normal_axis,
              const double       side,
              const double       h,
              const double       length,
              const double       along,
              const double       thickness,
              const unsigned int level)
  {
    const unsigned int r = 1u << level;
    const unsigned int n_side =
      static_cast<unsigned int>(std::round(side / h)) * r;
    const std::vector<double> across =
      axis_nodes({{side, n_side}, {h / r, 1}, {side, n_side}});
    const std::vector<double> parallel = axis_nodes(
      {{length, static_cast<unsigned int>(std::round(length / along)) * r}});
    BoxMesh mesh;
    mesh.x   = (normal_axis == 0 ? across : parallel);
    mesh.y   = (normal_axis == 0 ? parallel : across);
    mesh.z   = axis_nodes({{thickness, 1}});
    mesh.tag = [=](unsigned int i, unsigned int j, unsigned int) {
      return (normal_axis == 0 ? i : j) == n_side ? 2u : 1u;
    };
    mesh.side_tags = {{10, 11, 12, 13, 14, 15}};
    write_box_mesh(file, mesh, dim);
  }

  /// Case 1: mode I across an aligned band.
  template <int dim>
  void
  mode_I(const Law &law, const unsigned int degree, const unsigned int level)
  {
    const double h = 0.25 / (1u << level), U = 0.025, B = 1.,
                 t = (dim == 3 ? 0.25 : 1.), A = B * t;
    write_strip("crack_bands.msh", dim, 0, 0.25, 0.25, B, 0.25, 0.25, level);
    const std::string bc =
      std::string("  set Symmetry = 10:x\n  set Pinned points = ") +
      (dim == 2 ? "0, 0 : y" : "0, 0, 0 : yz; 0, 1, 0 : z") +
      "\n  set Prescribed displacement = 11:x:" + num(U) + ":ramp(1)\n";
    const std::string text = model_text(dim,
                                        degree,
                                        "crack_bands.msh",
                                        90.,
                                        {"elastic", "band"},
                                        elastic_material("elastic") +
                                          softening_material("band", law, 1.),
                                        bc,
                                        200);
    const Result      r =
      run<dim>(std::to_string(dim) + "-D, Q" + std::to_string(degree) +
                 ", mode I, " + law.label + ", h = " + num(h) + " mm",
               text,
               {{11, 0, U}},
               "ramp(1)");
    check_band(r, Yt * A, 0.02, G_I * A, 0.03);
  }

  /**
   * Cases 2 and 3 (2-D) and 5 (3-D): the shear strip, its moved side
   * displaced along the band (mode II) or also across it by as much
   * (@p mixed). 2-D: a 0-degree ply (fibres along x, ply direction 3 =
   * y), the band a row (normal y), y = 0 clamped, y = L moved along x:
   * sigma_13 (S31), the crack plane contains the fibres and slides along
   * them. 3-D: a 90-degree ply (fibres along y, 2 = -x), the band a column
   * (normal x), x = 0 clamped, x = L moved along y: in-plane shear
   * sigma_12 (S12), sliding along the fibres; also the crack normals.
   */
  template <int dim>
  void
  shear_band(const Law &law, const unsigned int level, const bool mixed)
  {
    const double side = 0.08, h = side / (1u << level), B = 6.4,
                 t = (dim == 3 ? 0.08 : 1.), A = B * t, L = 2 * side + h,
                 U            = 0.04;
    const unsigned int normal = (dim == 2 ? 1 : 0), along = 1 - normal;
    const unsigned int fixed = 10 + 2 * normal, moved = fixed + 1;
    write_strip("crack_bands.msh",
                dim,
                normal,
                side,
                side,
                B,
                (dim == 2 ? 2. * side : side),
                t,
                level);
    const std::string bc =
      "  set Clamped = " + std::to_string(fixed) +
      "\n  set Prescribed displacement = " + std::to_string(moved) + ":" +
      (normal == 0 ? "x" : "y") + ":" + num(mixed ? U : 0.) + ":ramp(1); " +
      std::to_string(moved) + ":" + (along == 0 ? "x" : "y") + ":" + num(U) +
      ":ramp(1)\n";
    const std::string text = model_text(
      dim,
      1,
      "crack_bands.msh",
      (dim == 2 ? 0. : 90.),
      {"elastic", "band"},
      mixed ? elastic_material("elastic", false, proportional_elastic_text) +
                softening_material(
                  "band", law, 1., false, proportional_elastic_text)
            : elastic_material("elastic") + softening_material("band", law, 1.),
      bc,
      250);
    const std::string name =
      std::to_string(dim) + "-D, Q1, " +
      (mixed ? "mixed mode (opening = sliding)" : "mode II") + ", " +
      law.label + ", h = " + num(h) + " mm";
    unsigned int n_soft = 0, n_out = 0;
    double       max_n3  = 0.;
    const auto   normals = [&](const solver::SolidModel<dim> &model) {
      const unsigned int n_q = model.space->quadrature[0].size();
      for (const auto &cell : model.space->dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() &&
            model.parameters.materials[model.ply_of(cell).material].model !=
              "linear elastic")
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const auto &s = model.material_state(cell, q);
              if (s.failure_mode == 0)
                continue;
              ++n_soft;
              max_n3 = std::max(max_n3, std::abs(s.crack_normal[2]));
              if (std::abs(s.crack_normal[2]) >= 1e-6)
                ++n_out;
            }
    };
    std::vector<Drive> drives = {{moved, along, U}};
    if (mixed)
      drives.push_back({moved, normal, U});
    const Result r =
      run<dim>(name,
               text,
               drives,
               "ramp(1)",
               dim == 3
                 ? normals
                 : std::function<void(const solver::SolidModel<dim> &)>());
    if (mixed)
      {
        // Final jump along (1, 1): opening n = sliding s.
        const double Bmix = 0.5, Gc = bk_energy(Bmix);
        if (root())
          std::cout << "  mode mix B = s^2/(n^2 + s^2) = " << Bmix
                    << ", G_c = " << std::setprecision(5) << Gc << " N/mm"
                    << std::endl;
        check_band(r, 0., 0., Gc * A, 0.03);
      }
    else
      check_band(r, S * A, 0.02 + L / B, G_II * A, 0.03);
    if (dim == 3)
      {
        if (root())
          std::cout << "  softening points " << n_soft << ", largest |n_3| "
                    << std::setprecision(3) << max_n3 << std::endl;
        check("  some points soften", n_soft > 0);
        check("  every crack normal in the ply plane (|n_3| < 1e-6)",
              n_out == 0);
      }
  }

  /// Distance of @p (x, y) from the line through the origin along
  /// (cos a, sin a).
  double
  line_distance(const double x, const double y, const double a)
  {
    return std::abs(-std::sin(a) * x + std::cos(a) * y);
  }

  /**
   * Case 4(a): a 3-D plate of one ply at @p angle degrees to x, pulled
   * along x between grips: softening in the cells within 2.5 h_0 (h_0 =
   * 0.0625 mm, the coarse cells) of the fibre line through the centre (a
   * crack on the plane of any of them has the cells it cuts in the band),
   * the 2 x 2 centre cells 5 % weaker, the rest elastic.
   */
  double
  off_axis_plate(const Law &law, const double angle, const unsigned int level)
  {
    const double a = angle * M_PI / 180., W = 0.25,
                 Lx = (angle < 40. ? 0.875 : 0.625), t = 0.0625, h0 = 0.0625,
                 h = h0 / (1u << level), U = 0.04;
    const unsigned int nx = std::round(Lx / h), ny = std::round(W / h);
    BoxMesh            mesh;
    mesh.x   = axis_nodes({{Lx, nx}});
    mesh.y   = axis_nodes({{W, ny}});
    mesh.z   = axis_nodes({{t, 1}});
    mesh.tag = [=](unsigned int i, unsigned int j, unsigned int) {
      const double x = (i + 0.5) * h - 0.5 * Lx, y = (j + 0.5) * h - 0.5 * W;
      return std::hypot(x, y) < 0.75 * h         ? 3u
             : line_distance(x, y, a) < 2.5 * h0 ? 2u
                                                 : 1u;
    };
    mesh.side_tags = {{10, 11, 12, 13, 14, 15}};
    write_box_mesh("crack_bands.msh", mesh, 3);
    const std::string bc = "  set Symmetry = 10:x, 10:y, 14:z\n"
                           "  set Prescribed displacement = 11:x:" +
                           num(U) + ":ramp(1); 11:y:0:ramp(1)\n";
    const std::string text = model_text(3,
                                        1,
                                        "crack_bands.msh",
                                        angle,
                                        {"elastic", "ply", "seed"},
                                        elastic_material("elastic") +
                                          softening_material("ply", law, 1.) +
                                          softening_material("seed", law, 0.95),
                                        bc,
                                        250);
    // Cracked (or nearly) points: their distance from the fibre line
    // through the centre.
    double     max_distance = 0.;
    const auto path         = [&](const solver::SolidModel<3> &model) {
      for (const auto &p : model.fracture_points())
        if (p.fracture_indicator > 0.5)
          max_distance = std::max(max_distance,
                                  line_distance(p.location[0] - 0.5 * Lx,
                                                p.location[1] - 0.5 * W,
                                                a));
    };
    const Result r =
      run<3>("3-D plate, Q1, fibres at " + num(angle) + " degrees to x, " +
               law.label + ", h = " + num(h) + " mm",
             text,
             {{11, 0, U}},
             "ramp(1)",
             [&](const solver::SolidModel<3> &model) {
               path(model);
               if (print_maps && root())
                 print_map(model, nx, ny, h);
             });
    const double B = std::cos(a) * std::cos(a), Gc = bk_energy(B),
                 A = W / std::sin(a) * t;
    if (root())
      std::cout << "  crack area (W / sin a) t = " << std::setprecision(5) << A
                << " mm^2 (model's cracked area " << r.crack_area
                << "), mode mix B = cos^2 a = " << B << ", G_c = " << Gc
                << " N/mm" << std::endl;
    check_range("  last force / peak", r.last / r.peak, -0.02, 0.02, 3);
    check_relative(
      "  external work int F du (mJ; G_c x A)", r.work, Gc * A, 0.05, 4);
    check_relative("  dissipated energy, model (mJ; G_c x A)",
                   r.dissipated,
                   Gc * A,
                   0.05,
                   4);
    check_range("  largest distance of a cracking point from the fibre "
                "line through the centre (mm; the softening band and half "
                "a cell)",
                max_distance,
                0.,
                3. * h0,
                3);
    return r.dissipated;
  }

  /**
   * Case 4(b): the isotropic Rankine square in pure shear, @p n x @p n
   * cells: softening in the cells within 1.5 h_0 (h_0 = a / 9) of the
   * anti-diagonal, the cells on it next to the centre 5 % weaker, the
   * rest elastic; the crack runs along the anti-diagonal.
   */
  double
  rankine_square(const unsigned int n)
  {
    const double a = 0.3, h = a / n, h0 = a / 9., U = 0.018,
                 A = a * std::sqrt(2.);
    BoxMesh mesh;
    mesh.x   = axis_nodes({{a, n}});
    mesh.y   = mesh.x;
    mesh.tag = [=](unsigned int i, unsigned int j, unsigned int) {
      const int    d = int(i) - int(j), k = int(i + j) + 1 - int(n);
      const double distance = std::abs(k) * h / std::sqrt(2.);
      return (k == 0 && std::abs(d) <= 1) ? 3u : distance < 1.5 * h0 ? 2u : 1u;
    };
    mesh.side_tags = {{10, 11, 12, 13, 0, 0}};
    write_box_mesh("crack_bands.msh", mesh, 2);
    const std::string bc = "  set Prescribed displacement = 10:y:0:ramp(1); "
                           "11:y:" +
                           num(U) + ":ramp(1); 12:x:0:ramp(1); 13:x:" + num(U) +
                           ":ramp(1)\n";
    const std::string text =
      model_text(2,
                 1,
                 "crack_bands.msh",
                 0.,
                 {"elastic", "band", "seed"},
                 elastic_material("elastic", true) +
                   softening_material("band", rankine, 1., true) +
                   softening_material("seed", rankine, 0.95, true),
                 bc,
                 200);
    const Result r = run<2>("2-D, Q1, isotropic Rankine square in pure shear, "
                            "crack at 45 degrees to the cells, " +
                              std::to_string(n) + " x " + std::to_string(n) +
                              " cells (h = " + num(h) + " mm)",
                            text,
                            {{11, 1, U}, {13, 0, U}},
                            "ramp(1)",
                            [&](const solver::SolidModel<2> &model) {
                              if (print_maps && root())
                                print_map(model, n, n, h);
                            });
    if (root())
      std::cout << "  crack area a sqrt(2) x Width = " << std::setprecision(5)
                << A << " mm^2 (model's cracked area " << r.crack_area << ")"
                << std::endl;
    check_range("  last force / peak", r.last / r.peak, -0.02, 0.02, 3);
    check_relative(
      "  external work int F du (mJ; G_f x A)", r.work, G_I * A, 0.05, 4);
    check_relative("  dissipated energy, model (mJ; G_f x A)",
                   r.dissipated,
                   G_I * A,
                   0.05,
                   4);
    return r.dissipated;
  }

  /// Case 6: open, close into compression, reopen.
  void
  closure(const Law &law)
  {
    const double U = 0.025, c = 0.3, o = 1.25;
    write_strip("crack_bands.msh", 2, 0, 0.25, 0.25, 1., 0.25, 1., 0);
    // Load factor: 0 -> 1 (t = 1) -> -c (t = 2) -> o (t = 3).
    const std::string history = "if(t <= 1, t, if(t <= 2, 1 - " + num(1. + c) +
                                " * (t - 1), " + num(-c) + " + " + num(c + o) +
                                " * (t - 2)))";
    const std::string bc = "  set Symmetry = 10:x\n"
                           "  set Pinned points = 0, 0 : y\n"
                           "  set Prescribed displacement = 11:x:" +
                           num(U) + ":" + history + "\n";
    const std::string text = model_text(2,
                                        1,
                                        "crack_bands.msh",
                                        90.,
                                        {"elastic", "band"},
                                        elastic_material("elastic") +
                                          softening_material("band", law, 1.),
                                        bc,
                                        450,
                                        3.);
    const Result      r = run<2>("2-D, Q1, mode I opened, closed, reopened, " +
                              law.label + ", h = 0.25 mm",
                            text,
                            {{11, 0, U}},
                            history);
    if (r.u.empty())
      return;
    const double intact = r.force[0] / r.u[0];
    // Least-squares slope over the compressed steps of t in (1, 2].
    double       su = 0., sf = 0., suu = 0., suf = 0.;
    unsigned int m        = 0;
    double       open_max = -1e300, opened = 0.;
    for (unsigned int k = 0; k < r.u.size(); ++k)
      {
        if (r.time[k] <= 1. + 1e-12)
          opened = r.force[k];
        if (r.time[k] > 1. + 1e-12 && r.time[k] <= 2. + 1e-12 &&
            r.u[k] < -U * c / 4.)
          {
            su += r.u[k];
            sf += r.force[k];
            suu += r.u[k] * r.u[k];
            suf += r.u[k] * r.force[k];
            ++m;
          }
        if (r.time[k] > 2. + 1e-12 && r.u[k] > 0.)
          open_max = std::max(open_max, r.force[k]);
      }
    const double slope = m > 1 ? (m * suf - su * sf) / (m * suu - su * su) : 0.;
    if (root())
      std::cout << "  force at the end of opening / peak "
                << std::setprecision(3) << opened / r.peak << std::endl;
    check_relative("  compressive slope of the closed crack (N/mm; the "
                   "intact slope of the first step)",
                   slope,
                   intact,
                   0.01,
                   5);
    check_range(
      "  largest force when reopened / peak", open_max / r.peak, -1., 0.01, 3);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (root())
    std::cout << "# smeared-crack entries set: " << (new_model ? "yes" : "no")
              << std::endl;

  // Arguments: the numbers of the cases to run. Default (the ctest run):
  // 1, 2, 3, 5 and 6. Case 4, the bands oblique to the cells (4a the
  // plies, 4b the Rankine square), fails today: with the crack embedded in
  // its Q1 cells and tracked, the 45 degree ply separates on both meshes
  // with the energy within 4 % (drift 5 %), but in the 30 degree ply cracks
  // start at the grips and the square's corners hold its crack
  // (doc/theory/material.md, section 8, "Crack tracking"). It runs with the
  // argument 4 (4a, 4b) and is the open part of issue 19; PLYFRAC_MAPS=1
  // prints the cracked cells, PLYFRAC_MAPS=2 also the modes and planes.
  const std::vector<std::string> arguments(argv + 1, argv + argc);
  const auto                     wanted = [&](const std::string &c) {
    if (arguments.empty())
      return c[0] != '4';
    return std::find(arguments.begin(), arguments.end(), c) != arguments.end();
  };
  const std::vector<Law> laws = {hoffman_seed, hoffman_268, rankine};

  if (wanted("1") && root())
    std::cout << "# 1. mode I, band aligned with the cells" << std::endl;
  if (wanted("1"))
    for (const Law &law : laws)
      for (unsigned int level = 0; level < 2; ++level)
        {
          mode_I<2>(law, 1, level);
          mode_I<2>(law, 2, level);
          mode_I<3>(law, 1, level);
        }

  if (wanted("2") && root())
    std::cout << "# 2. mode II, shear band" << std::endl;
  if (wanted("2"))
    for (const Law &law : {hoffman_seed, hoffman_268})
      for (unsigned int level = 0; level < 2; ++level)
        shear_band<2>(law, level, false);

  if (wanted("3") && root())
    std::cout << "# 3. mixed mode" << std::endl;
  if (wanted("3"))
    for (const Law &law : {hoffman_seed, hoffman_268})
      for (unsigned int level = 0; level < 2; ++level)
        shear_band<2>(law, level, true);

  if (wanted("4") && root())
    std::cout << "# 4. bands at 30 and 45 degrees to the cells" << std::endl;
  // The dissipated energy of the fine mesh against the coarse one.
  const auto check_drift = [](const double coarse, const double fine) {
    check_relative("  drift of the dissipated energy h -> h/2 (mJ; "
                   "reference h)",
                   fine,
                   coarse,
                   0.03,
                   4);
  };
  if (wanted("4") || wanted("4a") || wanted("4a30") || wanted("4a45"))
    for (const double angle : {30., 45.})
      {
        if (wanted(angle < 40. ? "4a45" : "4a30"))
          continue;
        const double coarse = off_axis_plate(hoffman_268, angle, 0);
        check_drift(coarse, off_axis_plate(hoffman_268, angle, 1));
      }
  if (wanted("4") || wanted("4b"))
    {
      const double coarse = rankine_square(9);
      check_drift(coarse, rankine_square(18));
    }

  if (wanted("5") && root())
    std::cout << "# 5. crack normals of a 3-D band in in-plane shear"
              << std::endl;
  if (wanted("5"))
    for (const Law &law : {hoffman_seed, hoffman_268})
      shear_band<3>(law, 0, false);

  if (wanted("6") && root())
    std::cout << "# 6. closure and no healing" << std::endl;
  if (wanted("6"))
    for (const Law &law : {hoffman_268, rankine})
      closure(law);

  return failures();
}
