#include <plyfrac/material/crack_direction.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

namespace plyfrac
{
  namespace material
  {
    namespace
    {
      constexpr unsigned int voigt_index[3][3] = {{0, 3, 5},
                                                  {3, 1, 4},
                                                  {5, 4, 2}};
    } // namespace



    Eigen::Vector3d
    fibre_crack_normal(const FailureMode mode, const Vector6 &stress_ply)
    {
      if (mode == FailureMode::fibre_tension ||
          mode == FailureMode::fibre_compression)
        return Eigen::Vector3d::UnitX();

      // Transverse 2-3 block: normal traction s22 c^2 + s33 s^2 + 2 s23 c s
      // is largest along its major eigenvector.
      const double s22 = stress_ply[1], s33 = stress_ply[2],
                   s23          = stress_ply[4];
      const double theta_normal = 0.5 * std::atan2(2. * s23, s22 - s33);
      const double c = std::cos(theta_normal), s = std::sin(theta_normal);
      const double sigma_n = s22 * c * c + s33 * s * s + 2. * s23 * c * s;
      if (sigma_n > 0. || mode == FailureMode::matrix_tension)
        return Eigen::Vector3d(0., c, s);

      // Otherwise the plane with the largest longitudinal shear traction
      // (s12 c + s31 s) in the 2-3 plane.
      const double s12 = stress_ply[3], s31 = stress_ply[5];
      if (std::abs(s12) + std::abs(s31) == 0.)
        return Eigen::Vector3d(0., c, s);
      const double theta_shear = std::atan2(s31, s12);
      return Eigen::Vector3d(0., std::cos(theta_shear), std::sin(theta_shear));
    }



    Eigen::Vector3d
    crack_plane_normal(const FailureMode          mode,
                       const Vector6             &stress_ply,
                       const CrackPlaneStrengths &strengths)
    {
      if (mode == FailureMode::fibre_tension ||
          mode == FailureMode::fibre_compression)
        return Eigen::Vector3d::UnitX();
      const double s22 = stress_ply[1], s33 = stress_ply[2],
                   s12 = stress_ply[3], s23 = stress_ply[4],
                   s31   = stress_ply[5];
      const auto measure = [&](const double t) {
        const double c = std::cos(t), s = std::sin(t);
        const double normal = s22 * c * c + s33 * s * s + 2. * s23 * c * s;
        const double longitudinal = s12 * c + s31 * s;
        const double transverse   = (s33 - s22) * s * c + s23 * (c * c - s * s);
        const double Y            = strengths.Yt * c * c + strengths.Zt * s * s;
        const double SL = strengths.S12 * c * c + strengths.S31 * s * s;
        const double n  = std::max(normal, 0.) / Y;
        return n * n + longitudinal * longitudinal / (SL * SL) +
               transverse * transverse / (strengths.S23 * strengths.S23);
      };
      // Sweep t in [-90, 90) degrees by 1 degree, then golden section
      // around the best; t = 0 (the in-plane normal e2) wins ties.
      const double step   = M_PI / 180.;
      double       best_t = 0., best_f = measure(0.);
      for (int k = -90; k < 90; ++k)
        {
          const double f = measure(k * step);
          if (f > best_f * (1. + 1e-9))
            {
              best_f = f;
              best_t = k * step;
            }
        }
      // The in-plane normal e2 unless a plane tilted through the thickness
      // is clearly more critical (F, a stress squared, 1/0.9 times larger):
      // small through-thickness tractions do not turn a crack that the
      // in-plane stresses open.
      if (measure(0.) >= 0.9 * best_f)
        best_t = 0.;
      if (best_t != 0.)
        {
          double       a = best_t - step, b = best_t + step;
          const double g = 0.5 * (std::sqrt(5.) - 1.);
          for (unsigned int i = 0; i < 60; ++i)
            {
              const double x1 = b - g * (b - a), x2 = a + g * (b - a);
              if (measure(x1) > measure(x2))
                b = x2;
              else
                a = x1;
            }
          best_t = 0.5 * (a + b);
        }
      return Eigen::Vector3d(0., std::cos(best_t), std::sin(best_t));
    }



    Eigen::Vector3d
    crack_plane_normal_in_plane(const FailureMode          mode,
                                const Vector6             &stress_ply,
                                const CrackPlaneStrengths &strengths,
                                const Eigen::Vector3d     &u,
                                const Eigen::Vector3d     &v)
    {
      const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
      const Eigen::Vector3d fibre_in_plane =
        e1.dot(u) * u + e1.dot(v) * v; // the fibres' part in the plane
      const bool fibre_mode = mode == FailureMode::fibre_tension ||
                              mode == FailureMode::fibre_compression;
      if (fibre_in_plane.norm() > 0.5)
        {
          if (fibre_mode)
            return fibre_in_plane.normalized();
          // Across the fibres, in the plane.
          const Eigen::Vector3d w = u.cross(v);
          return w.cross(fibre_in_plane).normalized();
        }
      // Fibres across the plane: every in-plane normal contains them;
      // the one of the largest traction measure.
      Eigen::Matrix3d sigma;
      sigma << stress_ply[0], stress_ply[3], stress_ply[5], stress_ply[3],
        stress_ply[1], stress_ply[4], stress_ply[5], stress_ply[4],
        stress_ply[2];
      const auto measure = [&](const double t) {
        const Eigen::Vector3d n  = std::cos(t) * u + std::sin(t) * v;
        const Eigen::Vector3d tr = sigma * n;
        const double          tn = tr.dot(n);
        const Eigen::Vector3d ts = tr - tn * n;
        const double          tL = ts.dot(e1);
        const double          tT = (ts - tL * e1).norm();
        const double          c2 = n[1] * n[1], s2 = n[2] * n[2], w = c2 + s2;
        const double          Y = (strengths.Yt * c2 + strengths.Zt * s2) / w;
        const double SL         = (strengths.S12 * c2 + strengths.S31 * s2) / w;
        const double a          = std::max(tn, 0.) / Y;
        return a * a + tL * tL / (SL * SL) +
               tT * tT / (strengths.S23 * strengths.S23);
      };
      const double step   = M_PI / 180.;
      double       best_t = 0., best_f = -1.;
      for (int k = 0; k < 180; ++k)
        {
          const double f = measure(k * step);
          if (f > best_f * (1. + 1e-9))
            {
              best_f = f;
              best_t = k * step;
            }
        }
      double       a = best_t - step, b = best_t + step;
      const double g = 0.5 * (std::sqrt(5.) - 1.);
      for (unsigned int i = 0; i < 60; ++i)
        {
          const double x1 = b - g * (b - a), x2 = a + g * (b - a);
          if (measure(x1) > measure(x2))
            b = x2;
          else
            a = x1;
        }
      const double t = 0.5 * (a + b);
      return std::cos(t) * u + std::sin(t) * v;
    }



    Eigen::Matrix3d
    acoustic_tensor(const Matrix6         &D,
                    const Eigen::Vector3d &n,
                    const Eigen::Vector3d &m)
    {
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          for (unsigned int k = 0; k < 3; ++k)
            for (unsigned int l = 0; l < 3; ++l)
              A(j, k) += n[i] * D(voigt_index[i][j], voigt_index[k][l]) * m[l];
      return A;
    }



    AcousticNormal
    acoustic_normal_2d(const Matrix6         &D,
                       const Eigen::Vector3d &u,
                       const Eigen::Vector3d &v)
    {
      Eigen::Matrix<double, 3, 2> B;
      B.col(0) = u;
      B.col(1) = v;
      // A(u + t v) = A0 + t A1 + t^2 A2, projected on the plane.
      const Eigen::Matrix2d A0 = B.transpose() * acoustic_tensor(D, u, u) * B;
      const Eigen::Matrix2d A1 =
        B.transpose() * (acoustic_tensor(D, u, v) + acoustic_tensor(D, v, u)) *
        B;
      const Eigen::Matrix2d A2 = B.transpose() * acoustic_tensor(D, v, v) * B;

      // P4(t) = det(A0 + t A1 + t^2 A2) = x00 x11 - x01 x10.
      auto poly_mult = [](const double *p, const double *q, double *r) {
        for (unsigned int i = 0; i < 5; ++i)
          r[i] = 0.;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            r[i + j] += p[i] * q[j];
      };
      double p00[3] = {A0(0, 0), A1(0, 0), A2(0, 0)};
      double p11[3] = {A0(1, 1), A1(1, 1), A2(1, 1)};
      double p01[3] = {A0(0, 1), A1(0, 1), A2(0, 1)};
      double p10[3] = {A0(1, 0), A1(1, 0), A2(1, 0)};
      double r1[5], r2[5], c[5];
      poly_mult(p00, p11, r1);
      poly_mult(p01, p10, r2);
      for (unsigned int i = 0; i < 5; ++i)
        c[i] = r1[i] - r2[i];

      auto det_at = [&](const double theta) {
        const Eigen::Vector3d n = std::cos(theta) * u + std::sin(theta) * v;
        const Eigen::Matrix2d A = B.transpose() * acoustic_tensor(D, n, n) * B;
        return A.determinant();
      };

      // Stationary points: q(t) = P4'(1 + t^2) - 4 t P4 (degree 4).
      const double        q[5]       = {c[1],
                                        2. * c[2] - 4. * c[0],
                                        3. * c[3] - 3. * c[1],
                                        4. * c[4] - 2. * c[2],
                                        -c[3]};
      std::vector<double> candidates = {0., 0.5 * M_PI};
      double              scale      = 0.;
      for (unsigned int i = 0; i < 5; ++i)
        scale = std::max(scale, std::abs(q[i]));
      int degree = 4;
      while (degree > 0 && std::abs(q[degree]) <= 1e-13 * scale)
        --degree;
      if (degree >= 1 && scale > 0.)
        {
          Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
          for (int i = 0; i < degree; ++i)
            companion(0, i) = -q[degree - 1 - i] / q[degree];
          for (int i = 1; i < degree; ++i)
            companion(i, i - 1) = 1.;
          const Eigen::VectorXcd roots = companion.eigenvalues();
          for (int i = 0; i < degree; ++i)
            if (std::abs(roots[i].imag()) <= 1e-6 * (1. + std::abs(roots[i])))
              {
                // One Newton polish on q.
                double t = roots[i].real();
                for (unsigned int k = 0; k < 3; ++k)
                  {
                    double f = 0., df = 0.;
                    for (int j = degree; j >= 0; --j)
                      {
                        df = df * t + f;
                        f  = f * t + q[j];
                      }
                    if (df != 0.)
                      t -= f / df;
                  }
                candidates.push_back(std::atan(t));
              }
        }

      AcousticNormal result;
      result.determinant = std::numeric_limits<double>::max();
      for (const double theta : candidates)
        {
          const double d = det_at(theta);
          if (d < result.determinant)
            {
              result.determinant = d;
              result.normal      = std::cos(theta) * u + std::sin(theta) * v;
            }
        }
      return result;
    }



    AcousticNormal
    acoustic_normal_3d(const Matrix6 &D, const double sweep_step_degrees)
    {
      auto det_of = [&](const Eigen::Vector3d &n) {
        return acoustic_tensor(D, n, n).determinant();
      };
      const double step = sweep_step_degrees * M_PI / 180.;

      AcousticNormal best;
      best.determinant = std::numeric_limits<double>::max();
      const unsigned int n_polar =
        static_cast<unsigned int>(std::ceil(0.5 * M_PI / step));
      for (unsigned int i = 0; i <= n_polar; ++i)
        {
          const double       theta = i * 0.5 * M_PI / n_polar;
          const unsigned int n_azimuth =
            std::max(1u,
                     static_cast<unsigned int>(
                       std::ceil(2. * M_PI * std::sin(theta) / step)));
          for (unsigned int j = 0; j < n_azimuth; ++j)
            {
              const double          phi = j * 2. * M_PI / n_azimuth;
              const Eigen::Vector3d n(std::sin(theta) * std::cos(phi),
                                      std::sin(theta) * std::sin(phi),
                                      std::cos(theta));
              const double          d = det_of(n);
              if (d < best.determinant)
                {
                  best.determinant = d;
                  best.normal      = n;
                }
            }
        }

      // Newton on the sphere in the tangent plane of the current point.
      Eigen::Vector3d n = best.normal;
      double          f = best.determinant;
      for (unsigned int it = 0; it < 30; ++it)
        {
          Eigen::Vector3d t1 = n.unitOrthogonal();
          Eigen::Vector3d t2 = n.cross(t1);
          auto            g  = [&](const double a, const double b) {
            return det_of((n + a * t1 + b * t2).normalized());
          };
          const double h   = 1e-4;
          const double fpp = g(h, 0.), fmm = g(-h, 0.), f0p = g(0., h),
                       f0m = g(0., -h);
          const double fpq = g(h, h), fpm = g(h, -h), fmp = g(-h, h),
                       fmq = g(-h, -h);
          const Eigen::Vector2d grad((fpp - fmm) / (2. * h),
                                     (f0p - f0m) / (2. * h));
          Eigen::Matrix2d       H;
          H(0, 0) = (fpp - 2. * f + fmm) / (h * h);
          H(1, 1) = (f0p - 2. * f + f0m) / (h * h);
          H(0, 1) = H(1, 0) = (fpq - fpm - fmp + fmq) / (4. * h * h);
          Eigen::Vector2d             dx;
          Eigen::LLT<Eigen::Matrix2d> llt(H);
          if (llt.info() == Eigen::Success)
            dx = -llt.solve(grad);
          else
            dx = -grad * (step / (grad.norm() + 1e-300));
          if (dx.norm() > step)
            dx *= step / dx.norm();
          bool accepted = false;
          for (unsigned int k = 0; k < 20; ++k)
            {
              const double fn = g(dx[0], dx[1]);
              if (fn <= f)
                {
                  n        = (n + dx[0] * t1 + dx[1] * t2).normalized();
                  f        = fn;
                  accepted = true;
                  break;
                }
              dx *= 0.5;
            }
          if (!accepted || dx.norm() < 1e-10)
            break;
        }
      best.normal      = n;
      best.determinant = f;
      return best;
    }
  } // namespace material
} // namespace plyfrac
