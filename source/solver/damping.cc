#include <plyfrac/solver/bulk_plies.h>
#include <plyfrac/solver/damping.h>
#include <plyfrac/solver/solid_model.h>

namespace plyfrac
{
  namespace solver
  {
    using namespace dealii;
    using discretization::Evaluation;



    template <int dim>
    BulkViscosity<dim>::BulkViscosity(const BulkPlies<dim> &bulk,
                                      const double          linear,
                                      const double          quadratic)
        : bulk(bulk)
        , linear(linear)
        , quadratic(quadratic)
    {}



    template <int dim>
    void
    BulkViscosity<dim>::add(const Evaluation &evaluation)
    {
      if (evaluation.mode != Evaluation::Mode::damping)
        return;
      bulk.add_bulk_viscosity(*evaluation.v, *evaluation.f, linear, quadratic);
      evaluation.f->compress(VectorOperation::add);
    }



    template <int dim>
    RayleighDamping<dim>::RayleighDamping(
      const SolidModel<dim>            &model,
      const discretization::VectorType &mass,
      const double                      alpha,
      const double                      beta)
        : model(model)
        , mass(mass)
        , alpha(alpha)
        , beta(beta)
    {}



    template <int dim>
    void
    RayleighDamping<dim>::add(const Evaluation &evaluation)
    {
      if (evaluation.mode != Evaluation::Mode::damping)
        return;
      const discretization::VectorType &v = *evaluation.v;
      discretization::VectorType       &f = *evaluation.f;
      for (unsigned int k = 0; k < v.locally_owned_size(); ++k)
        f.local_element(k) +=
          alpha * mass.local_element(k) * v.local_element(k);
      if (beta > 0.)
        {
          if (!stiffness_force.partitioners_are_compatible(
                *v.get_partitioner()))
            model.initialize_vector(stiffness_force);
          model.elastic_force(v, stiffness_force);
          f.add(beta, stiffness_force);
        }
    }



    template <int dim>
    ExplicitDamping<dim>::ExplicitDamping(
      const SolidModel<dim>            &model,
      const SolverParameters           &parameters,
      const discretization::VectorType &mass)
    {
      if (parameters.bulk_viscosity_linear > 0. ||
          parameters.bulk_viscosity_quadratic > 0.)
        terms.push_back(std::make_unique<BulkViscosity<dim>>(
          model.bulk_plies(),
          parameters.bulk_viscosity_linear,
          parameters.bulk_viscosity_quadratic));
      if (parameters.rayleigh_alpha > 0. || parameters.rayleigh_beta > 0.)
        terms.push_back(std::make_unique<RayleighDamping<dim>>(
          model, mass, parameters.rayleigh_alpha, parameters.rayleigh_beta));
    }



    template <int dim>
    void
    ExplicitDamping<dim>::force(discretization::VectorType &v,
                                discretization::VectorType &f)
    {
      f = 0.;
      if (terms.empty())
        return;
      v.update_ghost_values();
      for (const auto &term : terms)
        term->add(Evaluation::damping(v, f));
      v.zero_out_ghost_values();
    }



    template class BulkViscosity<2>;
    template class BulkViscosity<3>;
    template class RayleighDamping<2>;
    template class RayleighDamping<3>;
    template class ExplicitDamping<2>;
    template class ExplicitDamping<3>;
  } // namespace solver
} // namespace plyfrac
