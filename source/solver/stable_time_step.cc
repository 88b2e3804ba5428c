#include <plyfrac/base/input_error.h>
#include <plyfrac/solver/stable_time_step.h>

#include <deal.II/dofs/dof_tools.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;

    namespace
    {
      /**
       * The power iteration on M^{-1} K_elastic restricted to the free DoFs,
       * with the faces next to inelastic plies coupled by the penalty alone
       * if @p penalty_only_inelastic_faces; returns the last Rayleigh
       * quotient (1/s^2).
       */
      template <int dim>
      double
      power_iteration(const SolidModel<dim> &model,
                      const unsigned int     n,
                      const bool             penalty_only_inelastic_faces)
      {
        // Power iteration on M^{-1} K restricted to the free DoFs, started
        // from a deterministic pseudo-random vector; returns the last
        // Rayleigh quotient x^T K x / x^T M x.
        const std::vector<double> &weight = model.energy_weights();
        const VectorType          &mass   = model.lumped_mass();
        VectorType                 x, y;
        model.initialize_vector(x);
        model.initialize_vector(y);
        // The start vector is a function of the DoFs' positions and
        // components, not of their numbers, so that any partition gives the
        // same estimate (to round-off) and hence the same time step.
        std::map<types::global_dof_index, Point<dim>> support;
        DoFTools::map_dofs_to_support_points(model.space->mapping,
                                             model.space->dof_handler,
                                             support);
        std::vector<unsigned int>            component(x.locally_owned_size());
        std::vector<types::global_dof_index> cell_dofs;
        for (const auto &cell :
             model.space->dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell_dofs.resize(cell->get_fe().n_dofs_per_cell());
              cell->get_dof_indices(cell_dofs);
              for (unsigned int i = 0; i < cell_dofs.size(); ++i)
                if (model.space->locally_owned_dofs.is_element(cell_dofs[i]))
                  component[model.space->locally_owned_dofs.index_within_set(
                    cell_dofs[i])] =
                    cell->get_fe().system_to_component_index(i).first;
            }
        unsigned int k = 0;
        for (const auto i : model.space->locally_owned_dofs)
          {
            const Point<dim> &p     = support[i];
            double            phase = 0.7 * component[k++];
            for (unsigned int d = 0; d < dim; ++d)
              phase += (1.618 + 0.57 * d) * p[d];
            x(i) = 0.5 + 0.5 * std::sin(7.3 * phase);
          }
        model.zero_dirichlet(x);
        model.hanging_constraints.distribute(x);
        double lambda = 0.;
        for (unsigned int iteration = 0; iteration < n; ++iteration)
          {
            x.update_ghost_values();
            model.elastic_operator(x, y, penalty_only_inelastic_faces);
            model.zero_dirichlet(y);
            // Local x^T K x and x^T M x, reduced together.
            double local[2] = {0., 0.}, global[2];
            for (unsigned int k = 0; k < x.locally_owned_size(); ++k)
              {
                const double xk = x.local_element(k) * weight[k];
                local[0] += xk * y.local_element(k);
                local[1] += xk * x.local_element(k) * mass.local_element(k);
              }
            Utilities::MPI::sum(local, model.comm, global);
            lambda = global[0] / global[1];
            x.zero_out_ghost_values();
            for (unsigned int k = 0; k < x.locally_owned_size(); ++k)
              x.local_element(k) = y.local_element(k) / mass.local_element(k);
            model.hanging_constraints.distribute(x);
            const double norm = x.l2_norm();
            if (!(norm > 0.))
              throw RunError("power iteration found no free degree of "
                             "freedom");
            x /= norm;
          }
        return lambda;
      }



    } // namespace



    template <int dim>
    double
    max_eigenvalue_estimate(const SolidModel<dim> &model, const unsigned int n)
    {
      // Explicit runs couple the faces next to softening cells by the
      // penalty alone: the larger of the two operators' eigenvalues.
      const double lambda = power_iteration(model, n, false);
      bool         inelastic_faces =
        model.formulation().secant_face_symmetry && model.has_discrete_region();
      if (inelastic_faces)
        inelastic_faces = model.has_inelastic_material();
      if (!inelastic_faces)
        return lambda;
      const double penalty_lambda = power_iteration(model, n, true);
      return std::max(lambda, penalty_lambda);
    }



    template <int dim>
    double
    estimate_critical_time_step(const SolidModel<dim> &model,
                                const unsigned int     power_iterations)
    {
      // The Rayleigh quotient of the power iteration approaches lambda_max
      // from below; 1.1 lambda covers its under-estimate after a few dozen
      // iterations (checked against a converged iteration in the tests).
      const auto timing =
        model.profiler.scope(Profiler::Phase::stable_time_step);
      const double lambda = 1.1 *
                            model.max_eigenvalue_estimate(power_iterations) /
                            model.parameters.solver.mass_scaling;
      const double omega = std::sqrt(lambda);
      // Stiffness-proportional damping and linear bulk viscosity (a
      // damping ratio c_1 at the highest frequency).
      const double xi = 0.5 * model.parameters.solver.rayleigh_beta * omega +
                        model.parameters.solver.bulk_viscosity_linear;
      return 2. / omega * (std::sqrt(1. + xi * xi) - xi);
    }



    /// The stable step with the contact penalties: the eigenvalue bound of
    /// M^-1 K_contact added to that of M^-1 K (@p mass is the lumped mass,
    /// scaled).
    template <int dim>
    double
    with_contact(const double                        dt,
                 const contact::SurfaceContact<dim> &contact,
                 const VectorType                   &mass)
    {
      if (!contact.active())
        return dt;
      const double lambda_k = 4. / (dt * dt);
      const double lambda_c = contact.max_eigenvalue(mass);
      // Central differences with the normal damping on the rate of the
      // last step: dt = 2 / omega (sqrt(1 + xi^2) - xi), with the contact
      // part's damping c / m = 2 zeta sqrt(lambda_c) as the ratio xi of
      // omega = sqrt(lambda_k + lambda_c).
      const double omega = std::sqrt(lambda_k + lambda_c);
      const double xi = contact.damping_ratio() * std::sqrt(lambda_c) / omega;
      return 2. / omega * (std::sqrt(1. + xi * xi) - xi);
    }



    template <int dim>
    double
    estimate_critical_time_step(const SolidModel<dim>              &model,
                                const contact::SurfaceContact<dim> &contact,
                                const VectorType                   &mass,
                                double &without_contact)
    {
      without_contact =
        estimate_critical_time_step(model,
                                    model.parameters.solver.power_iterations);
      return with_contact(without_contact, contact, mass);
    }



    template double
    max_eigenvalue_estimate<2>(const SolidModel<2> &, const unsigned int);
    template double
    max_eigenvalue_estimate<3>(const SolidModel<3> &, const unsigned int);
    template double
    estimate_critical_time_step<2>(const SolidModel<2> &, const unsigned int);
    template double
    estimate_critical_time_step<3>(const SolidModel<3> &, const unsigned int);
    template double
    with_contact<2>(const double,
                    const contact::SurfaceContact<2> &,
                    const VectorType &);
    template double
    with_contact<3>(const double,
                    const contact::SurfaceContact<3> &,
                    const VectorType &);
    template double
    estimate_critical_time_step<2>(const SolidModel<2> &,
                                   const contact::SurfaceContact<2> &,
                                   const VectorType &,
                                   double &);
    template double
    estimate_critical_time_step<3>(const SolidModel<3> &,
                                   const contact::SurfaceContact<3> &,
                                   const VectorType &,
                                   double &);
  } // namespace solver
} // namespace plyfrac
