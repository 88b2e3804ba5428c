#include <plyfrac/discretization/interface_values.h>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

    template <int dim>
    InterfaceValues<dim>::InterfaceValues(const FESpace<dim> &space,
                                          const UpdateFlags   flags)
        : face_values(space.mapping, space.fe, space.face_quadrature, flags)
        , neighbor_face_values(space.mapping,
                               space.fe,
                               space.face_quadrature,
                               flags)
        , subface_values(space.mapping, space.fe, space.face_quadrature, flags)
    {}



    template <int dim>
    void
    InterfaceValues<dim>::reinit(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const unsigned int                                    face)
    {
      neighbor_cell = cell->neighbor(face);
      face_values.reinit(cell, face);
      sides[0] = &face_values.get_present_fe_values();
      if (cell->neighbor_is_coarser(face))
        {
          const auto on_coarse = cell->neighbor_of_coarser_neighbor(face);
          subface_values.reinit(neighbor_cell,
                                on_coarse.first,
                                on_coarse.second);
          sides[1] = &subface_values.get_present_fe_values();
        }
      else
        {
          neighbor_face_values.reinit(neighbor_cell,
                                      cell->neighbor_of_neighbor(face));
          sides[1] = &neighbor_face_values.get_present_fe_values();
        }
      n0                                      = sides[0]->dofs_per_cell;
      const unsigned int                   n1 = sides[1]->dofs_per_cell;
      std::vector<types::global_dof_index> d0(n0), d1(n1);
      cell->get_dof_indices(d0);
      neighbor_cell->get_dof_indices(d1);
      joint_dofs = d0;
      joint_dofs.insert(joint_dofs.end(), d1.begin(), d1.end());
    }



    template <int dim>
    Tensor<1, dim>
    InterfaceValues<dim>::jump(const unsigned int i, const unsigned int q) const
    {
      const FEValuesExtractors::Vector displacement(0);
      if (i < n0)
        return (*sides[0])[displacement].value(i, q);
      return -(*sides[1])[displacement].value(i - n0, q);
    }



    template <int dim>
    SymmetricTensor<2, dim>
    InterfaceValues<dim>::strain(const unsigned int i,
                                 const unsigned int q) const
    {
      const FEValuesExtractors::Vector displacement(0);
      if (i < n0)
        return (*sides[0])[displacement].symmetric_gradient(i, q);
      return (*sides[1])[displacement].symmetric_gradient(i - n0, q);
    }



    template <int dim>
    Tensor<1, dim>
    InterfaceValues<dim>::scalar_gradient(const unsigned int i,
                                          const unsigned int q) const
    {
      const auto        &side  = (i < n0 ? *sides[0] : *sides[1]);
      const unsigned int local = (i < n0 ? i : i - n0);
      return side.shape_grad_component(
        local, q, side.get_fe().system_to_component_index(local).first);
    }



    template class InterfaceValues<2>;
    template class InterfaceValues<3>;
  } // namespace discretization
} // namespace plyfrac
