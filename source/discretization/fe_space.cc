#include <plyfrac/discretization/fe_space.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

    template <int dim>
    FESpace<dim>::FESpace(const parallel::distributed::Triangulation<dim> &tria,
                          const unsigned int degree,
                          const bool         curved)
        : degree(degree)
        , dof_handler(tria)
    {
      fe.push_back(FESystem<dim>(FE_Q<dim>(degree), dim));
      fe.push_back(FESystem<dim>(FE_DGQ<dim>(degree), dim));
      for (unsigned int i = 0; i < 2; ++i)
        {
          quadrature.push_back(QGauss<dim>(degree + 1));
          face_quadrature.push_back(QGauss<dim - 1>(degree + 1));
          lumping_quadrature.push_back(QGaussLobatto<dim>(degree + 1));
          mapping.push_back(MappingQ<dim>(curved ? degree : 1));
        }
    }



    template <int dim>
    void
    FESpace<dim>::distribute_dofs()
    {
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          cell->set_active_fe_index(is_discrete && is_discrete(cell)
                                      ? discontinuous_index
                                      : continuous_index);
      dof_handler.distribute_dofs(fe);
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dof_handler,
                                              locally_relevant_dofs);
      ghost_dofs = locally_relevant_dofs;
      ghost_dofs.subtract_set(locally_owned_dofs);
    }



    template class FESpace<2>;
    template class FESpace<3>;
  } // namespace discretization
} // namespace plyfrac
