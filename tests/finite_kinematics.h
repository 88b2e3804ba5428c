// Helpers of the finite-kinematics tests (issue 21): rigid motions,
// parameter-file numbers, an isotropic material, Newton's order and the
// tangent against a central difference of the internal force.
#ifndef plyfrac_tests_finite_kinematics_h
#define plyfrac_tests_finite_kinematics_h

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "tests.h"

namespace plyfrac_tests
{
  /// u = (Q - I) X for a rotation Q (mm).
  template <int dim>
  class RigidMotion : public dealii::Function<dim>
  {
  public:
    explicit RigidMotion(const dealii::Tensor<2, dim> &Q)
        : dealii::Function<dim>(dim)
        , Q(Q)
    {}

    double
    value(const dealii::Point<dim> &p, const unsigned int c) const override
    {
      double x = 0.;
      for (unsigned int j = 0; j < dim; ++j)
        x += Q[c][j] * p[j];
      return x - p[c];
    }

  private:
    const dealii::Tensor<2, dim> Q;
  };

  /// Rotation by @p angle (rad) about the unit axis @p a (3-D), or about z.
  template <int dim>
  dealii::Tensor<2, dim>
  rotation(const double angle, const dealii::Tensor<1, 3> &a)
  {
    const double           c = std::cos(angle), s = std::sin(angle);
    dealii::Tensor<2, dim> Q;
    if constexpr (dim == 2)
      {
        Q[0][0] = c;
        Q[0][1] = -s;
        Q[1][0] = s;
        Q[1][1] = c;
      }
    else
      {
        // Rodrigues: Q = c I + s [a]x + (1 - c) a a^T.
        const double cross[3][3] = {{0, -a[2], a[1]},
                                    {a[2], 0, -a[0]},
                                    {-a[1], a[0], 0}};
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            Q[i][j] =
              (i == j ? c : 0.) + s * cross[i][j] + (1. - c) * a[i] * a[j];
      }
    return Q;
  }

  /// @p x as the parameter file reads it (all digits).
  inline std::string
  number(const double x)
  {
    std::ostringstream s;
    s << std::setprecision(17) << x;
    return s.str();
  }

  /// An isotropic ply material "iso" (MPa, t/mm^3).
  inline std::string
  iso_material(const double E, const double nu, const double rho)
  {
    const std::string e = number(E), g = number(E / (2. * (1. + nu))),
                      n = number(nu);
    return "subsection Materials\n  set Names = iso\n  subsection iso\n"
           "    set Symmetry = orthotropic\n    set E11 = " +
           e + "\n    set E22 = " + e + "\n    set E33 = " + e +
           "\n    set G12 = " + g + "\n    set G13 = " + g +
           "\n    set G23 = " + g + "\n    set nu12 = " + n +
           "\n    set nu13 = " + n + "\n    set nu23 = " + n +
           "\n    set Density = " + number(rho) + "\n  end\nend\n";
  }

  /// The largest order log(r_k+1 / r_k) / log(r_k / r_k-1) of a Newton
  /// residual history above round-off: every residual of the triple above
  /// @p floor (N; negative: 1e-11 of the first residual); 0 if no triple
  /// qualifies.
  inline double
  newton_order(const std::vector<double> &r, const double floor = -1.)
  {
    const double limit = floor < 0. ? 1e-11 * r[0] : floor;
    double       order = 0.;
    for (unsigned int k = 1; k + 1 < r.size(); ++k)
      if (r[k + 1] > limit && r[k] < r[k - 1])
        order = std::max(order,
                         std::log(r[k + 1] / r[k]) / std::log(r[k] / r[k - 1]));
    return order;
  }

  /// Relative max-norm difference of K(u) du and the central difference
  /// of the internal force at @p u (step @p relative_step times the size
  /// of u), with Dirichlet DoFs of du zero.
  template <int dim>
  double
  tangent_error(solver::SolidModel<dim>  &model,
                const solver::VectorType &u,
                const double              relative_step = 1e-6)
  {
    solver::VectorType du, up, um, fp, fm, Kdu;
    for (solver::VectorType *x : {&du, &up, &um, &fp, &fm, &Kdu})
      model.initialize_vector(*x);
    for (const auto i : model.space->locally_owned_dofs)
      du(i) = std::sin(0.37 * i + 0.1);
    model.zero_dirichlet(du);
    model.hanging_constraints.distribute(du);
    const double h = relative_step * u.linfty_norm() / du.linfty_norm();
    up             = u;
    up.add(h, du);
    um = u;
    um.add(-h, du);
    up.update_ghost_values();
    um.update_ghost_values();
    du.update_ghost_values();
    model.internal_force(up, fp);
    model.internal_force(um, fm);
    model.tangent_action(u, du, Kdu);
    fp.add(-1., fm);
    fp *= 0.5 / h;
    model.zero_dirichlet(fp);
    model.zero_dirichlet(Kdu);
    fp.add(-1., Kdu);
    return fp.linfty_norm() / Kdu.linfty_norm();
  }

  /// The elastica of a cantilever under a tip force of fixed direction
  /// (alpha = P L^2 / EI): tip deflection v / L, shortening u / L and end
  /// rotation theta(1) (rad), by shooting on theta'(0).
  inline std::array<double, 3>
  elastica(const double alpha)
  {
    const unsigned int n     = 4000;
    const auto         shoot = [&](const double k0) {
      // State theta, theta', x, y along s in [0, 1] (RK4).
      std::array<double, 4> y   = {{0., k0, 0., 0.}};
      const auto            rhs = [&](const std::array<double, 4> &z) {
        return std::array<double, 4>{
          {z[1], -alpha * std::cos(z[0]), std::cos(z[0]), std::sin(z[0])}};
      };
      const double ds = 1. / n;
      for (unsigned int i = 0; i < n; ++i)
        {
          std::array<double, 4> k[4], z = y;
          k[0] = rhs(z);
          for (unsigned int j = 0; j < 4; ++j)
            z[j] = y[j] + 0.5 * ds * k[0][j];
          k[1] = rhs(z);
          for (unsigned int j = 0; j < 4; ++j)
            z[j] = y[j] + 0.5 * ds * k[1][j];
          k[2] = rhs(z);
          for (unsigned int j = 0; j < 4; ++j)
            z[j] = y[j] + ds * k[2][j];
          k[3] = rhs(z);
          for (unsigned int j = 0; j < 4; ++j)
            y[j] += ds / 6. * (k[0][j] + 2. * k[1][j] + 2. * k[2][j] + k[3][j]);
        }
      return y;
    };
    // theta'(1) < 0 at k0 = 0 and > 0 at k0 = alpha: bisection.
    double lo = 0., hi = alpha;
    for (unsigned int i = 0; i < 60; ++i)
      {
        const double mid               = 0.5 * (lo + hi);
        (shoot(mid)[1] < 0. ? lo : hi) = mid;
      }
    const auto y = shoot(0.5 * (lo + hi));
    return {{y[3], 1. - y[2], y[0]}};
  }
} // namespace plyfrac_tests

#endif
