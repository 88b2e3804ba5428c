#ifndef plyfrac_discretization_fe_space_h
#define plyfrac_discretization_fe_space_h

#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/hp/fe_collection.h>
#include <deal.II/hp/mapping_collection.h>
#include <deal.II/hp/q_collection.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <functional>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * The finite element space of a model: an hp::FECollection whose member
     * 0 is the continuous FE_Q^dim of the FE region and member 1 the
     * discontinuous FE_DGQ^dim of the DE region (its nodes, equidistant for
     * degree 1 and 2, coincide with the Gauss-Lobatto points), the
     * matching quadratures (Gauss for stiffness and forces, Gauss-Lobatto
     * for the lumped mass), the mapping and the DoFHandler.
     */
    template <int dim>
    class FESpace
    {
    public:
      /// Index of the continuous (FE region) element in the collection.
      static constexpr unsigned int continuous_index = 0;
      /// Index of the discontinuous (DE region) element.
      static constexpr unsigned int discontinuous_index = 1;

      /**
       * @param degree Polynomial degree (1 or 2).
       * @param curved Use a mapping of the element's degree (curved
       *   geometry); otherwise a bilinear/trilinear one.
       */
      FESpace(const dealii::parallel::distributed::Triangulation<dim> &tria,
              const unsigned int                                       degree,
              const bool                                               curved);

      /// Distribute DoFs and set the owned and relevant index sets; cells
      /// for which is_discrete() holds get the FE_DGQ element.
      void
      distribute_dofs();

      /// True if @p cell is a discontinuous (DE) cell.
      bool
      discrete(const typename dealii::DoFHandler<dim>::active_cell_iterator
                 &cell) const
      {
        return cell->active_fe_index() == discontinuous_index;
      }

      /**
       * Index of the (locally relevant) DoF @p g in the local storage of a
       * vector with the model's layout (owned DoFs first, then the ghosts
       * in increasing order): what local_element() takes.
       */
      unsigned int
      local_index(const dealii::types::global_dof_index g) const
      {
        return locally_owned_dofs.is_element(g)
                 ? locally_owned_dofs.index_within_set(g)
                 : locally_owned_dofs.n_elements() +
                     ghost_dofs.index_within_set(g);
      }

      /// True if @p v has the model's layout (owned and ghost DoFs of
      /// distribute_dofs()), so that local_index() applies to it.
      bool
      has_model_layout(
        const dealii::LinearAlgebra::distributed::Vector<double> &v) const
      {
        return v.get_partitioner()->locally_owned_range() ==
                 locally_owned_dofs &&
               v.get_partitioner()->ghost_indices() == ghost_dofs;
      }

      /// Which (locally owned) cells belong to the DE region; none if empty.
      std::function<bool(
        const typename dealii::Triangulation<dim>::active_cell_iterator &)>
        is_discrete;

      unsigned int                       degree;
      dealii::hp::FECollection<dim>      fe;
      dealii::hp::QCollection<dim>       quadrature;
      dealii::hp::QCollection<dim - 1>   face_quadrature;
      dealii::hp::QCollection<dim>       lumping_quadrature;
      dealii::hp::MappingCollection<dim> mapping;
      dealii::DoFHandler<dim>            dof_handler;
      dealii::IndexSet                   locally_owned_dofs;
      dealii::IndexSet                   locally_relevant_dofs;
      /// The relevant DoFs that are not owned.
      dealii::IndexSet ghost_dofs;
    };
  } // namespace discretization
} // namespace plyfrac

#endif
