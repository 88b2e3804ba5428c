#include <plyfrac/interface/face_point_kernel.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>

namespace plyfrac
{
  namespace interface
  {
    using namespace dealii;



    namespace
    {
      /**
       * Finite kinematics: the mean deformation gradient of the point
       * @p p into @p F (3 x 3; F_33 = 1 in 2-D). True if the point has
       * one and it is not inverted (a face next to an inverted cell keeps
       * the reference frame; the cell's points stop the run or erode it).
       */
      template <int dim>
      bool
      mean_deformation(const FacePoint<dim> &p, Eigen::Matrix3d &F)
      {
        F.setIdentity();
        if (!p.mean_deformation)
          return false;
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = 0; b < dim; ++b)
            F(a, b) = (*p.mean_deformation)[a][b];
        return std::isfinite(F.determinant()) && F.determinant() > 0.;
      }



      /**
       * Finite kinematics: the tangent of the law's force through its
       * frame. The global traction is T = R^T tau(R [[u]]), so along joint
       * shape function j, with dR_j = dR/dF : 1/2 e_c (x) grad N_j,
       * dT_j = dR_j^T tau + R^T D dR_j [[u]] on top of R^T D R d[[u]]_j;
       * the virtual work is -T . jump_i (see add_face_point()).
       */
      template <int dim>
      void
      add_frame_derivative(const FacePoint<dim>                 &p,
                           const Eigen::Matrix3d                &R,
                           const std::array<Eigen::Matrix3d, 9> &dR_dF,
                           const Eigen::Vector3d                &opening,
                           const InterfaceResponse              &response,
                           FullMatrix<double>                   &local_K)
      {
        const auto &jumps = *p.jumps;
        for (unsigned int j = 0; j < p.n; ++j)
          {
            const unsigned int    c  = p.components[j];
            const Tensor<1, dim> &g  = p.gradients[j];
            Eigen::Matrix3d       dR = Eigen::Matrix3d::Zero();
            for (unsigned int b = 0; b < dim; ++b)
              dR += (0.5 * g[b]) * dR_dF[3 * c + b];
            const Eigen::Vector3d dT =
              dR.transpose() * response.traction +
              R.transpose() * (response.tangent * (dR * opening));
            Tensor<1, dim> dT_j;
            for (unsigned int d = 0; d < dim; ++d)
              dT_j[d] = dT[d];
            for (unsigned int i = 0; i < p.n; ++i)
              local_K(i, j) -= (jumps[i] * dT_j) * p.JxW;
          }
      }

      /**
       * The jump of every shape function of a face point as one vector
       * component and its value (jump_j = value_j e_c; component dim if the
       * jump vanishes): true if no jump has two nonzero components, which
       * holds for the primitive elements of the DE region. A product
       * jump_i . v then equals value_i v[c_i] to the bit (the other terms
       * of the dot product are zeros), so the tangent loops below skip
       * the zeros without changing round-off.
       */
      template <int dim>
      bool
      single_component_jumps(const std::vector<Tensor<1, dim>> &jumps,
                             const unsigned int                 n,
                             std::vector<unsigned char>        &component,
                             std::vector<double>               &value)
      {
        component.resize(n);
        value.resize(n);
        for (unsigned int j = 0; j < n; ++j)
          {
            unsigned int nonzero = 0, c = dim;
            for (unsigned int d = 0; d < dim; ++d)
              if (jumps[j][d] != 0.)
                {
                  ++nonzero;
                  c = d;
                }
            if (nonzero > 1)
              return false;
            component[j] = c;
            value[j]     = (c < dim ? jumps[j][c] : 0.);
          }
        return true;
      }



      /**
       * Law tangent K_ij += jump_i . (D jump_j) JxW of one face point, with
       * D jump_j formed once per column and, for single-component jumps,
       * only the entries whose jumps do not vanish (the same values to the
       * bit as the full loop).
       */
      template <int dim>
      void
      add_law_tangent(const FacePoint<dim> &p,
                      const Tensor<2, dim> &D,
                      FullMatrix<double>   &local_K)
      {
        const auto                              &jumps = *p.jumps;
        thread_local std::vector<Tensor<1, dim>> D_jump;
        thread_local std::vector<unsigned char>  component;
        thread_local std::vector<double>         value;
        D_jump.resize(p.n);
        for (unsigned int j = 0; j < p.n; ++j)
          D_jump[j] = D * jumps[j];
        if (!single_component_jumps(jumps, p.n, component, value))
          {
            for (unsigned int i = 0; i < p.n; ++i)
              {
                double *row = &local_K(i, 0);
                for (unsigned int j = 0; j < p.n; ++j)
                  row[j] += (jumps[i] * D_jump[j]) * p.JxW;
              }
            return;
          }
        for (unsigned int i = 0; i < p.n; ++i)
          {
            const unsigned int ci = component[i];
            if (ci == dim)
              continue;
            const double v   = value[i];
            double      *row = &local_K(i, 0);
            for (unsigned int j = 0; j < p.n; ++j)
              if (component[j] < dim)
                row[j] += (v * D_jump[j][ci]) * p.JxW;
          }
      }



      /**
       * Tangent of the intact coupling at one face point (see
       * add_face_point()): K_ij += (-w_c T'_j . jump_i - w_s T_i . jump_j
       * + eta/h (A jump_j) . jump_i) JxW, A jump_j once per column; for
       * single-component jumps the zero products are skipped (the same
       * values to the bit as the full loop).
       */
      template <int dim>
      void
      add_intact_tangent(const FacePoint<dim>              &p,
                         const Tensor<2, dim>              &A,
                         const std::vector<Tensor<1, dim>> &mean_traction,
                         FullMatrix<double>                &local_K)
      {
        const auto &jumps                = *p.jumps;
        const auto &consistency_traction = *p.consistency_traction;
        thread_local std::vector<Tensor<1, dim>> A_jump;
        thread_local std::vector<unsigned char>  component;
        thread_local std::vector<double>         value;
        A_jump.resize(p.n);
        for (unsigned int j = 0; j < p.n; ++j)
          A_jump[j] = A * jumps[j];
        const double cw = p.consistency_weight, sw = p.symmetry_weight,
                     eta = p.penalty, JxW = p.JxW;
        if (!single_component_jumps(jumps, p.n, component, value))
          {
            for (unsigned int i = 0; i < p.n; ++i)
              {
                const Tensor<1, dim> &jump_i = jumps[i];
                const Tensor<1, dim> &mean_i = mean_traction[i];
                double               *row    = &local_K(i, 0);
                for (unsigned int j = 0; j < p.n; ++j)
                  row[j] +=
                    (-cw * (consistency_traction[j] * jump_i) -
                     sw * (mean_i * jumps[j]) + eta * (A_jump[j] * jump_i)) *
                    JxW;
              }
            return;
          }
        for (unsigned int i = 0; i < p.n; ++i)
          {
            const unsigned int    ci     = component[i];
            const Tensor<1, dim> &mean_i = mean_traction[i];
            double               *row    = &local_K(i, 0);
            if (ci == dim)
              {
                // jump_i = 0: the symmetry term alone, on the columns
                // whose jump does not vanish.
                for (unsigned int j = 0; j < p.n; ++j)
                  if (component[j] < dim)
                    row[j] -= (sw * (mean_i[component[j]] * value[j])) * JxW;
                continue;
              }
            const double vi = value[i];
            for (unsigned int j = 0; j < p.n; ++j)
              {
                const unsigned int cj = component[j];
                if (cj == dim)
                  row[j] += (-cw * (consistency_traction[j][ci] * vi)) * JxW;
                else
                  row[j] += (-cw * (consistency_traction[j][ci] * vi) -
                             sw * (mean_i[cj] * value[j]) +
                             eta * (A_jump[j][ci] * vi)) *
                            JxW;
              }
          }
      }
    } // namespace



    // (Declared and described in face_point_kernel.h.)
    template <int dim>
    void
    finite_consistency_flux(
      const Vector<double>                             &u,
      const unsigned int                                n0,
      const unsigned char                              *component,
      const Tensor<1, dim>                             *gradient,
      const SymmetricTensor<4, dim> *const              C[2],
      const std::array<SymmetricTensor<2, dim>, 2>     &correction,
      const std::vector<SymmetricTensor<2, dim>> *const tangent_correction[2],
      const Tensor<1, dim>                             &normal,
      Tensor<1, dim>                                   &traction,
      std::vector<Tensor<1, dim>>                      &derivative,
      Tensor<2, dim>                                   &mean_deformation)
    {
      const unsigned int n    = u.size();
      Tensor<2, dim>     F[2] = {unit_symmetric_tensor<dim>(),
                                 unit_symmetric_tensor<dim>()};
      for (unsigned int i = 0; i < n; ++i)
        F[i < n0 ? 0 : 1][component[i]] += u(i) * gradient[i];
      mean_deformation = 0.5 * (F[0] + F[1]);
      SymmetricTensor<2, dim> S[2];
      Tensor<1, dim>          SN[2];
      traction = Tensor<1, dim>();
      for (unsigned int s = 0; s < 2; ++s)
        {
          const Tensor<2, dim>          H = F[s] - unit_symmetric_tensor<dim>();
          const SymmetricTensor<2, dim> E =
            symmetrize(H) + 0.5 * symmetrize(transpose(H) * H);
          S[s]  = (*C[s]) * E - correction[s];
          SN[s] = S[s] * normal;
          traction += 0.5 * (F[s] * SN[s]);
        }
      for (unsigned int j = 0; j < n; ++j)
        {
          const unsigned int      s = (j < n0 ? 0 : 1);
          const unsigned int      c = component[j];
          SymmetricTensor<2, dim> dS =
            (*C[s]) * symmetrize(outer_product(F[s][c], gradient[j]));
          if (tangent_correction[s])
            dS -= (*tangent_correction[s])[s == 0 ? j : j - n0];
          Tensor<1, dim> d = F[s] * (dS * normal);
          d[c] += gradient[j] * SN[s];
          derivative[j] = 0.5 * d;
        }
    }



    template <int dim>
    void
    add_face_point(const FacePoint<dim>         &p,
                   const InterfaceRegistry<dim> &registry,
                   FaceRecord<dim>              *record,
                   const unsigned int            q,
                   const bool                    update_states,
                   const bool                    hold_branches,
                   Vector<double>               *local_f,
                   FullMatrix<double>           *local_K)
    {
      const auto &jumps = *p.jumps;
      if (record)
        {
          // The law's frame: opening [[u]] = u_1 - u_0 = -jump, traction on
          // side 0 positive in tension; the intact coupling carries
          // {sigma} n + (eta/h) A [[u]].
          Eigen::Vector3d n3 = Eigen::Vector3d::Zero(), j3, t3;
          j3.setZero();
          t3.setZero();
          const Tensor<1, dim> intact =
            p.traction_u - p.penalty * (p.A * p.jump_u);
          for (unsigned int d = 0; d < dim; ++d)
            {
              n3[d] = p.normal[d];
              j3[d] = -p.jump_u[d];
              t3[d] = intact[d];
            }
          // Finite kinematics: the frame co-rotates with the mean
          // deformation of the two sides.
          Eigen::Matrix3d                F;
          const bool                     finite = mean_deformation(p, F);
          std::array<Eigen::Matrix3d, 9> dR_dF;
          const Eigen::Matrix3d          R =
            finite
                       ? current_interface_frame(F, n3, dim, local_K ? &dR_dF : nullptr)
                       : interface_frame(n3, dim);
          InterfaceState scratch;
          // Onset is deferred to the converged state
          // (commit_material_state()).
          InterfaceState &state = update_states ? record->trial[q] : scratch;
          const InterfaceResponse r =
            registry.law(*record).update_with_onset_check(
              R * j3,
              R * t3,
              record->committed[q],
              state,
              true,
              hold_branches ? record->held[q] : SofteningBranch::automatic);
          // Full damage reached by a Newton iterate sticks for the rest of
          // the step (the active-set check undoes it if the converged jump
          // is short of it): Newton otherwise crossed the kink at lambda_f
          // back and forth and crept with the line search.
          if (update_states && hold_branches &&
              record->held[q] == SofteningBranch::loading &&
              r.branch == SofteningBranch::failure)
            record->held[q] = SofteningBranch::failure;
          if (r.active)
            {
              const Eigen::Vector3d t  = R.transpose() * r.traction;
              const Eigen::Matrix3d Dg = R.transpose() * r.tangent * R;
              Tensor<1, dim>        traction;
              Tensor<2, dim>        D;
              for (unsigned int a = 0; a < dim; ++a)
                {
                  traction[a] = t[a];
                  for (unsigned int b = 0; b < dim; ++b)
                    D[a][b] = Dg(a, b);
                }
              // Virtual work t . [[phi]], [[phi]] = -jump.
              if (local_f)
                for (unsigned int i = 0; i < p.n; ++i)
                  (*local_f)(i) -= (traction * jumps[i]) * p.JxW;
              if (local_K)
                add_law_tangent(p, D, *local_K);
              if (local_K && finite)
                add_frame_derivative(p, R, dR_dF, j3, r, *local_K);
              return;
            }
        }

      // Finite kinematics, explicit (Formulation::objective_face_terms):
      // the symmetry term is the derivative of the consistency flux {P} N
      // (the face terms are then the variation of one energy) and the
      // penalty's acoustic tensor turns with the face (Q A Q^T, Q the
      // rotation of the co-rotated frame).
      const bool  finite_face = p.mean_deformation != nullptr && p.objective;
      const auto &mean_traction =
        finite_face ? *p.consistency_traction : *p.mean_traction;
      Tensor<2, dim>  A = p.A;
      Eigen::Matrix3d F;
      if (finite_face && mean_deformation(p, F))
        {
          // In 2-D both frames keep t2 = -e_z: Q acts in the plane.
          Eigen::Vector3d n3 = Eigen::Vector3d::Zero();
          for (unsigned int a = 0; a < dim; ++a)
            n3[a] = p.normal[a];
          const Eigen::Matrix3d Q3 =
            current_interface_frame(F, n3, dim, nullptr).transpose() *
            interface_frame(n3, dim);
          Tensor<2, dim> Q;
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              Q[a][b] = Q3(a, b);
          A = Q * p.A * transpose(Q);
        }
      if (local_f)
        {
          const Tensor<1, dim> penalty = p.penalty * (A * p.jump_u);
          for (unsigned int i = 0; i < p.n; ++i)
            (*local_f)(i) +=
              (-p.consistency_weight * (p.traction_u * jumps[i]) -
               p.symmetry_weight * (mean_traction[i] * p.jump_u) +
               penalty * jumps[i]) *
              p.JxW;
        }
      if (local_K)
        add_intact_tangent(p, A, mean_traction, *local_K);
    }



    template void
    add_face_point<2>(const FacePoint<2> &,
                      const InterfaceRegistry<2> &,
                      FaceRecord<2> *,
                      const unsigned int,
                      const bool,
                      const bool,
                      Vector<double> *,
                      FullMatrix<double> *);
    template void
    add_face_point<3>(const FacePoint<3> &,
                      const InterfaceRegistry<3> &,
                      FaceRecord<3> *,
                      const unsigned int,
                      const bool,
                      const bool,
                      Vector<double> *,
                      FullMatrix<double> *);

    template void
    finite_consistency_flux<2>(
      const Vector<double> &,
      const unsigned int,
      const unsigned char *,
      const Tensor<1, 2> *,
      const SymmetricTensor<4, 2> *const[2],
      const std::array<SymmetricTensor<2, 2>, 2> &,
      const std::vector<SymmetricTensor<2, 2>> *const[2],
      const Tensor<1, 2> &,
      Tensor<1, 2> &,
      std::vector<Tensor<1, 2>> &,
      Tensor<2, 2> &);
    template void
    finite_consistency_flux<3>(
      const Vector<double> &,
      const unsigned int,
      const unsigned char *,
      const Tensor<1, 3> *,
      const SymmetricTensor<4, 3> *const[2],
      const std::array<SymmetricTensor<2, 3>, 2> &,
      const std::vector<SymmetricTensor<2, 3>> *const[2],
      const Tensor<1, 3> &,
      Tensor<1, 3> &,
      std::vector<Tensor<1, 3>> &,
      Tensor<2, 3> &);
  } // namespace interface
} // namespace plyfrac
