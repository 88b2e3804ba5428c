// Elastic check of the 120 degree bend (issue 6, item 3): under a pure end
// moment, the radial (interlaminar) stress through the thickness matches
// Lekhnitskii's solution for a cylindrically anisotropic curved beam,
// extended to layers.
//
// Bend of prm/bend_120.prm: inner radius a = 10 mm, [0_4/90_4/0_4]
// T300/1034-C (three groups of four 0.25 mm plies, outer radius b = 13 mm),
// 2-D plane strain, 0 degree fibres along the arc, 90 degree fibres out of
// the plane, Q2 cells (1 per ply through the thickness, 48 along the arc).
//
// Closed form (derived again here). Pure bending: sigma_r and sigma_theta
// depend on r only, sigma_r theta = 0, u_theta = omega r theta. With
// sigma_r = psi / r, sigma_theta = psi' (equilibrium) and the plane strain
// compliances beta_rr, beta_tt, beta_rt of a layer (beta_ij = s_ij - s_iz
// s_jz / s_zz), compatibility eps_r = d(r eps_theta)/dr - omega gives
//   beta_tt (psi' + r psi'') - beta_rr psi / r = omega,
// so in each layer, with k = sqrt(beta_rr / beta_tt),
//   psi = C r^k + D r^-k + omega r / (beta_tt - beta_rr)      (k != 1),
//   psi = C r + D / r + omega r ln(r) / (2 beta)               (k = 1, the
//         90 degree plies, isotropic in the r-theta plane).
// Conditions: sigma_r = 0 at a and b; sigma_r and u_r = r (eps_theta -
// omega) continuous at the two ply-group interfaces; int sigma_theta r dr =
// M' (moment per unit width). Seven linear equations for C_i, D_i, omega.
// For one homogeneous layer this is Lekhnitskii's solution (and ASTM
// D6415's formula for the largest radial stress).
//
// The model: the end face theta = 120 deg carries the traction
// sigma_theta(r) e_theta of the closed form (Loads/Boundary traction); the
// base theta = 0 has u_theta = u_y = 0 (a plane section, as in pure bending)
// and one node pinned in x (the rigid translation). Then the exact field is
// the closed form everywhere, up to discretisation, and the test compares
// cell averages of sigma_r in the middle third of the arc (all 16 x 12
// cells) with the exact averages over the same radii. Tolerance 2 % of the
// largest |sigma_r| (the 2 %), for the FE mesh and for the whole
// bend as discrete elements (intact interior-penalty coupling).
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <sstream>

#include "../contact_blocks.h"

using namespace plyfrac_tests;

namespace
{
  constexpr double inner_radius = 10., outer_radius = 13.;
  constexpr double moment = 10.; // N mm per mm of width

  /// Plane strain compliances (1/MPa) in (r, theta) of a ply whose fibres
  /// follow the arc (0 deg) or point out of the plane (90 deg).
  struct LayerCompliance
  {
    double rr, tt, rt;
  };

  LayerCompliance
  layer_compliance(const bool fibres_along_arc)
  {
    const double E1 = 146800., E2 = 11400., nu = 0.3;
    // Material compliances: S11, S22 = S33, S12 = S13, S23.
    const double S11 = 1. / E1, S22 = 1. / E2, S12 = -nu / E1, S23 = -nu / E2;
    // r is the material 3 (through-thickness) axis in both plies.
    double s_rr = S22, s_tt, s_zz, s_rt, s_rz, s_tz;
    if (fibres_along_arc) // theta = 1, z = 2
      {
        s_tt = S11, s_zz = S22, s_rt = S12, s_rz = S23, s_tz = S12;
      }
    else // theta = 2, z = 1
      {
        s_tt = S22, s_zz = S11, s_rt = S23, s_rz = S12, s_tz = S12;
      }
    return {s_rr - s_rz * s_rz / s_zz,
            s_tt - s_tz * s_tz / s_zz,
            s_rt - s_rz * s_tz / s_zz};
  }

  /// The layered Lekhnitskii solution: psi(r) = C f(r) + D g(r) + omega h(r)
  /// in each layer.
  class LayeredCurvedBeam
  {
  public:
    LayeredCurvedBeam()
    {
      radii  = {10., 11., 12., 13.};
      layers = {layer_compliance(true),
                layer_compliance(false),
                layer_compliance(true)};
      solve();
    }

    double
    sigma_r(const double r) const
    {
      const unsigned int i = layer_of(r);
      return psi(i, r) / r;
    }

    double
    sigma_theta(const double r) const
    {
      const unsigned int i = layer_of(r);
      return dpsi(i, r);
    }

    /// Average of sigma_r over [r0, r1] with the weight r (a cell average).
    double
    mean_sigma_r(const double r0, const double r1) const
    {
      // 400-point midpoint rule of int psi dr / int r dr.
      const int n   = 400;
      double    sum = 0.;
      for (int j = 0; j < n; ++j)
        {
          const double r = r0 + (j + 0.5) * (r1 - r0) / n;
          sum += psi(layer_of(r), r) * (r1 - r0) / n;
        }
      return sum / (0.5 * (r1 * r1 - r0 * r0));
    }

    /// sigma_theta(r) as a FunctionParser expression in x, y.
    std::string
    sigma_theta_expression() const
    {
      std::ostringstream e;
      e << std::setprecision(17);
      const std::string r = "sqrt(x^2+y^2)";
      for (unsigned int i = 0; i < layers.size(); ++i)
        {
          const double k = exponent(i);
          if (i + 1 < layers.size())
            e << "if(" << r << "<" << radii[i + 1] << ",";
          if (isotropic(i))
            e << "(" << c[i] << ")-(" << d[i] << ")/(" << r << ")^2+("
              << omega / (2. * layers[i].tt) << ")*(log(" << r << ")+1)";
          else
            e << "(" << c[i] * k << ")*(" << r << ")^(" << k - 1 << ")-("
              << d[i] * k << ")*(" << r << ")^(" << -k - 1 << ")+("
              << omega / (layers[i].tt - layers[i].rr) << ")";
          if (i + 1 < layers.size())
            e << ",";
        }
      for (unsigned int i = 0; i + 1 < layers.size(); ++i)
        e << ")";
      return e.str();
    }

  private:
    std::vector<double>          radii;
    std::vector<LayerCompliance> layers;
    std::vector<double>          c, d;
    double                       omega = 0.;

    unsigned int
    layer_of(const double r) const
    {
      unsigned int i = 0;
      while (i + 1 < layers.size() && r >= radii[i + 1])
        ++i;
      return i;
    }
    bool
    isotropic(const unsigned int i) const
    {
      return std::abs(exponent(i) - 1.) < 1e-9;
    }
    double
    exponent(const unsigned int i) const
    {
      return std::sqrt(layers[i].rr / layers[i].tt);
    }

    /// Basis functions of psi in layer i: f, g (homogeneous) and h (omega),
    /// and their derivatives.
    std::array<double, 3>
    basis(const unsigned int i, const double r) const
    {
      const double k = exponent(i);
      if (isotropic(i))
        return {{r, 1. / r, r * std::log(r) / (2. * layers[i].tt)}};
      return {
        {std::pow(r, k), std::pow(r, -k), r / (layers[i].tt - layers[i].rr)}};
    }
    std::array<double, 3>
    basis_derivative(const unsigned int i, const double r) const
    {
      const double k = exponent(i);
      if (isotropic(i))
        return {{1., -1. / (r * r), (std::log(r) + 1.) / (2. * layers[i].tt)}};
      return {{k * std::pow(r, k - 1.),
               -k * std::pow(r, -k - 1.),
               1. / (layers[i].tt - layers[i].rr)}};
    }
    double
    psi(const unsigned int i, const double r) const
    {
      const auto b = basis(i, r);
      return c[i] * b[0] + d[i] * b[1] + omega * b[2];
    }
    double
    dpsi(const unsigned int i, const double r) const
    {
      const auto b = basis_derivative(i, r);
      return c[i] * b[0] + d[i] * b[1] + omega * b[2];
    }

    void
    solve()
    {
      const unsigned int         n = layers.size(), size = 2 * n + 1;
      dealii::FullMatrix<double> A(size, size);
      dealii::Vector<double>     rhs(size), x(size);
      // Unknowns: C_0, D_0, C_1, D_1, ..., omega.
      unsigned int row = 0;
      // sigma_r r = psi: row of psi in layer i at r (coefficients).
      auto psi_row = [&](const unsigned int i, const double r, const double s) {
        const auto b = basis(i, r);
        A(row, 2 * i) += s * b[0];
        A(row, 2 * i + 1) += s * b[1];
        A(row, size - 1) += s * b[2];
      };
      // u_r = r (beta_rt sigma_r + beta_tt sigma_theta - omega).
      auto u_row = [&](const unsigned int i, const double r, const double s) {
        const auto  b  = basis(i, r);
        const auto  db = basis_derivative(i, r);
        const auto &L  = layers[i];
        for (unsigned int j = 0; j < 2; ++j)
          A(row, 2 * i + j) += s * r * (L.rt * b[j] / r + L.tt * db[j]);
        A(row, size - 1) += s * r * (L.rt * b[2] / r + L.tt * db[2] - 1.);
      };
      psi_row(0, radii[0], 1.);
      ++row;
      psi_row(n - 1, radii[n], 1.);
      ++row;
      for (unsigned int i = 0; i + 1 < n; ++i)
        {
          psi_row(i, radii[i + 1], 1.);
          psi_row(i + 1, radii[i + 1], -1.);
          ++row;
          u_row(i, radii[i + 1], 1.);
          u_row(i + 1, radii[i + 1], -1.);
          ++row;
        }
      // Moment: int psi' r dr = [psi r] - int psi dr = -int psi dr, since
      // psi vanishes at a and b; integrated by 2000-point Gauss-free
      // midpoint sums of the basis in each layer.
      for (unsigned int i = 0; i < n; ++i)
        {
          const int    m  = 2000;
          const double dr = (radii[i + 1] - radii[i]) / m;
          for (int j = 0; j < m; ++j)
            {
              const double r  = radii[i] + (j + 0.5) * dr;
              const auto   db = basis_derivative(i, r);
              A(row, 2 * i) += db[0] * r * dr;
              A(row, 2 * i + 1) += db[1] * r * dr;
              A(row, size - 1) += db[2] * r * dr;
            }
        }
      rhs(row) = moment;
      dealii::FullMatrix<double> inverse(size, size);
      inverse.invert(A);
      inverse.vmult(x, rhs);
      c.resize(n);
      d.resize(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          c[i] = x(2 * i);
          d[i] = x(2 * i + 1);
        }
      omega = x(size - 1);
    }
  };

  /// The bend as one mesh (Geometry/Type = bend).
  const std::string bend_geometry =
    "subsection Geometry\n  set Type = bend\n"
    "  set Stacking sequence = [0_4/90_4/0_4]\n"
    "  set Ply thicknesses = 0.25\n  set Cells per ply = 1\n"
    "  set Width = 10\n  subsection Bend\n"
    "    set Inner radius = 10\n    set Arc angle = 120\n"
    "    set Cells along arc = 48\n  end\nend\n";

  /**
   * The bend as two concentric meshes that share no nodes (Gmsh, polar
   * frame): the inner 0_4 group (r = 10 ... 11 mm, 48 cells along the
   * arc) and the 90_4/0_4 groups (r = 11 ... 13 mm, 27 cells along the
   * arc, 1.78 times longer), one cell per ply, tied at r = 11 mm where
   * sigma_r is largest (Contact/Tied surfaces = 21:22). Boundary ids as
   * the bend's: 0 at theta = 0 (the default id of faces without a
   * group), 1 at theta = 120 degrees, 2 inside, 3 outside.
   */
  std::string
  tied_geometry(const bool tied = true)
  {
    const double arc    = 120. * dealii::numbers::PI / 180.;
    const auto   sector = [arc](const double r0, const double r1) {
      return [arc, r0, r1](const double s, const double t) {
        const double r = r0 + (r1 - r0) * t, theta = arc * s;
        return dealii::Point<2>(r * std::cos(theta), r * std::sin(theta));
      };
    };
    if (tied)
      write_grid_mesh(
        "curved_beam_tied.msh",
        {{48, 4, sector(10., 11.), {1, 2, 3, 4}, 0, 1, 2, 21},
         {27, 8, sector(11., 13.), {5, 6, 7, 8, 9, 10, 11, 12}, 0, 1, 22, 3}});
    else
      write_grid_mesh("curved_beam_tied.msh",
                      {{48,
                        12,
                        sector(10., 13.),
                        {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12},
                        0,
                        1,
                        2,
                        3}});
    return "subsection Geometry\n  set Type = gmsh\n"
           "  set Stacking sequence = [0_4/90_4/0_4]\n"
           "  set Ply thicknesses = 0.25\n  set Width = 10\n"
           "  subsection Gmsh\n    set Mesh file = curved_beam_tied.msh\n"
           "    set Ply physical groups = 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, "
           "12\n"
           "    set Polar frame = true\n  end\nend\n" +
           std::string(tied
                         ? "subsection Contact\n  set Tied surfaces = 21:22\n"
                           "  set Tie tolerance = 0.02\nend\n"
                         : "");
  }

  std::string
  case_text(const std::string &geometry,
            const std::string &traction,
            const bool         discrete)
  {
    return "set Dimension = 2\nset Plane assumption = plane strain\n" +
           geometry + "subsection Finite elements\n  set Degree = 2\nend\n" +
           std::string(discrete ? "subsection Discrete elements\n"
                                  "  set Region = all\nend\n"
                                : "") +
           "subsection Boundary conditions\n  set Symmetry = 0:y\n"
           "  set Pinned points = 10, 0 : x\nend\n"
           "subsection Loads\n  subsection Boundary traction\n"
           "    set Boundary id = 1\n    set Traction = " +
           traction +
           "\n  end\nend\n"
           "subsection Solver\n  set Type = static\n"
           "  subsection Static\n    set Load steps = 1\n"
           "    set Linear solver = direct\n  end\nend\n";
  }

  /// Records the last displacement.
  class LastState : public Recorder<2>
  {
  public:
    void
    report(const solver::SolidModel<2> &model,
           const solver::StepReport<2> &r,
           const solver::VectorType    &u,
           const solver::VectorType    &v) override
    {
      Recorder<2>::report(model, r, u, v);
      displacement = u;
    }
    solver::VectorType displacement;
  };

  /// Runs the case and checks it; returns the largest cell-mean |sigma_r|
  /// (MPa).
  double
  check_radial_stress(const LayeredCurvedBeam &exact,
                      const std::string       &name,
                      const std::string       &geometry,
                      const std::string       &traction,
                      const bool               discrete,
                      const unsigned int       expected_cells)
  {
    solver::SolidModel<2> model(model_from_text<2>(
                                  case_text(geometry, traction, discrete)),
                                MPI_COMM_WORLD);
    model.setup();
    LastState state;
    solver::run_static(model, state);
    const auto fields = model.cell_fields(state.displacement);

    const double arc     = 120. * dealii::numbers::PI / 180.;
    double       largest = 0., largest_exact = 0., worst = 0.;
    unsigned int n_cells = 0;
    for (const auto &cell : model.triangulation.active_cell_iterators())
      {
        const auto   centre = cell->center();
        const double theta  = std::atan2(centre[1], centre[0]);
        if (theta < arc / 3. || theta > 2. * arc / 3.)
          continue;
        double r0 = 1e30, r1 = 0.;
        for (const unsigned int v : cell->vertex_indices())
          {
            r0 = std::min(r0, cell->vertex(v).norm());
            r1 = std::max(r1, cell->vertex(v).norm());
          }
        // sigma_r = e_r . sigma e_r with e_r at the cell centre.
        const auto  &s  = fields.stress[cell->active_cell_index()];
        const double cs = std::cos(theta), sn = std::sin(theta);
        const double sigma_r =
          s[0] * cs * cs + s[1] * sn * sn + 2. * s[3] * cs * sn;
        const double reference = exact.mean_sigma_r(r0, r1);
        worst                  = std::max(worst, std::abs(sigma_r - reference));
        largest                = std::max(largest, std::abs(sigma_r));
        largest_exact          = std::max(largest_exact, std::abs(reference));
        ++n_cells;
      }
    check(name + ": " + std::to_string(expected_cells) +
            " cells in the middle third of the arc",
          n_cells == expected_cells);
    check_relative(name + ": largest cell-mean |sigma_r| (MPa)",
                   largest,
                   largest_exact,
                   0.02,
                   4);
    check_range(name + ": largest |sigma_r - closed form| / largest |sigma_r|",
                worst / largest_exact,
                0.,
                0.02,
                2);
    return largest;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const LayeredCurvedBeam                  exact;

  // The closed form itself: free surfaces, moment, and the largest radial
  // stress (at the radius where sigma_theta r changes sign).
  double    r_max = inner_radius, s_max = 0., m = 0.;
  const int n = 30000;
  for (int j = 0; j < n; ++j)
    {
      const double r  = inner_radius + (j + 0.5) * 3. / n;
      const double sr = exact.sigma_r(r);
      m += exact.sigma_theta(r) * r * 3. / n;
      if (std::abs(sr) > std::abs(s_max))
        {
          s_max = sr;
          r_max = r;
        }
    }
  std::cout << std::setprecision(4)
            << "# layered Lekhnitskii solution, M' = 10 N mm/mm: largest "
               "sigma_r = "
            << s_max << " MPa at r = " << r_max << " mm" << std::endl;
  check_relative("closed form: int sigma_theta r dr = M'", m, moment, 1e-6);
  check_range("closed form: sigma_r at the free surfaces (MPa)",
              std::abs(exact.sigma_r(inner_radius)) +
                std::abs(exact.sigma_r(outer_radius - 1e-12)),
              0.,
              1e-9);

  const double       arc = 120. * dealii::numbers::PI / 180.;
  const std::string  s   = exact.sigma_theta_expression();
  std::ostringstream traction;
  traction << std::setprecision(17) << "(" << -std::sin(arc) << ")*(" << s
           << "); (" << std::cos(arc) << ")*(" << s << ")";
  check_radial_stress(
    exact, "finite elements", bend_geometry, traction.str(), false, 16 * 12);
  check_radial_stress(
    exact, "discrete elements", bend_geometry, traction.str(), true, 16 * 12);
  const double single =
    check_radial_stress(exact,
                        "Gmsh mesh, polar frame, finite elements",
                        tied_geometry(false),
                        traction.str(),
                        false,
                        16 * 12);
  // Two concentric meshes tied at r = 11 mm (issue 5, item 2): 16 x 4
  // inner and 9 x 8 outer cells in the middle third.
  const double tied = check_radial_stress(exact,
                                          "tied meshes, finite elements",
                                          tied_geometry(),
                                          traction.str(),
                                          false,
                                          16 * 4 + 9 * 8);
  check_relative("tied meshes: largest cell-mean |sigma_r| (MPa; reference: "
                 "the single Gmsh mesh)",
                 tied,
                 single,
                 0.02,
                 4);
  return failures();
}
