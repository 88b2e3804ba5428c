#ifndef plyfrac_discretization_fe_space_h
#define plyfrac_discretization_fe_space_h

#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/hp/fe_collection.h>
#include <deal.II/hp/mapping_collection.h>
#include <deal.II/hp/q_collection.h>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * The finite element space of a model: an hp::FECollection whose member
     * 0 is the continuous FE_Q^dim of the FE region (the discontinuous
     * FE_DGQ^dim member of the DE region is appended by the DE layer), the
     * matching quadratures (Gauss for stiffness and forces, Gauss-Lobatto
     * for the lumped mass), the mapping and the DoFHandler.
     */
    template <int dim>
    class FESpace
    {
    public:
      /// Index of the continuous (FE region) element in the collection.
      static constexpr unsigned int continuous_index = 0;

      /**
       * @param degree Polynomial degree (1 or 2).
       * @param curved Use a mapping of the element's degree (curved
       *   geometry); otherwise a bilinear/trilinear one.
       */
      FESpace(const dealii::parallel::distributed::Triangulation<dim> &tria,
              const unsigned int                                       degree,
              const bool                                               curved);

      /// Distribute DoFs and set the owned and relevant index sets.
      void
      distribute_dofs();

      unsigned int                       degree;
      dealii::hp::FECollection<dim>      fe;
      dealii::hp::QCollection<dim>       quadrature;
      dealii::hp::QCollection<dim - 1>   face_quadrature;
      dealii::hp::QCollection<dim>       lumping_quadrature;
      dealii::hp::MappingCollection<dim> mapping;
      dealii::DoFHandler<dim>            dof_handler;
      dealii::IndexSet                   locally_owned_dofs;
      dealii::IndexSet                   locally_relevant_dofs;
    };
  } // namespace discretization
} // namespace plyfrac

#endif
