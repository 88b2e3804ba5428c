#ifndef plyfrac_solver_stable_time_step_h
#define plyfrac_solver_stable_time_step_h

#include <plyfrac/contact/surface_contact.h>
#include <plyfrac/solver/solid_model.h>

namespace plyfrac
{
  namespace solver
  {
    /**
     * Largest eigenvalue (1/s^2) of M^{-1} K_elastic by @p n power
     * iterations on the free DoFs, started from a vector that depends on
     * the DoFs' positions only (the same estimate on any partition); in
     * explicit runs with inelastic plies in a DE region the larger of those
     * of the operator with the full face coupling and with the penalty alone
     * on the faces next to those plies. Collective.
     */
    template <int dim>
    double
    max_eigenvalue_estimate(const SolidModel<dim> &model, const unsigned int n);

    /**
     * Stable time step (s) of central differences: 2 / sqrt(lambda_max) of
     * M^{-1} K, lambda_max from @p power_iterations power iterations and
     * raised by a margin that covers the iteration's under-estimate; with
     * Rayleigh damping beta the step is reduced accordingly.
     */
    template <int dim>
    double
    estimate_critical_time_step(const SolidModel<dim> &model,
                                const unsigned int     power_iterations);

    /// The stable step @p dt of the model with the contact penalties of
    /// @p contact: the eigenvalue bound of M^-1 K_contact added to that of
    /// M^-1 K (@p mass: the lumped mass, scaled; t).
    template <int dim>
    double
    with_contact(const double                        dt,
                 const contact::SurfaceContact<dim> &contact,
                 const VectorType                   &mass);

    /// The stable step with contact; @p without_contact receives the
    /// model's own (s).
    template <int dim>
    double
    estimate_critical_time_step(const SolidModel<dim>              &model,
                                const contact::SurfaceContact<dim> &contact,
                                const VectorType                   &mass,
                                double &without_contact);
  } // namespace solver
} // namespace plyfrac

#endif
