#include <plyfrac/discretization/embedded_crack.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <cmath>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

    namespace
    {
      /// Signed distances (mm) of the cell's vertices from the plane.
      template <int dim>
      std::vector<double>
      vertex_distances(const typename Triangulation<dim>::cell_iterator &cell,
                       const CrackPlane<dim>                            &plane)
      {
        std::vector<double> s;
        for (const unsigned int v : cell->vertex_indices())
          s.push_back((cell->vertex(v) - plane.point) * plane.normal);
        return s;
      }
    } // namespace



    template <int dim>
    double
    cell_extent(const typename Triangulation<dim>::cell_iterator &cell,
                const Tensor<1, dim>                             &direction)
    {
      double lo = 1e300, hi = -1e300;
      for (const unsigned int v : cell->vertex_indices())
        {
          const double x = cell->vertex(v) * direction;
          lo             = std::min(lo, x);
          hi             = std::max(hi, x);
        }
      return hi - lo;
    }



    template <int dim>
    CrackPlane<dim>
    own_crack_plane(const typename Triangulation<dim>::cell_iterator &cell,
                    const Tensor<1, dim>                             &normal)
    {
      CrackPlane<dim> plane;
      plane.normal = normal;
      plane.point =
        cell->center() + 0.1 * cell_extent<dim>(cell, normal) * normal;
      plane.valid = true;
      return plane;
    }



    template <int dim>
    EmbeddedCrackKinematics<dim>
    embedded_crack_kinematics(
      const Mapping<dim>                               &mapping,
      const Quadrature<dim>                            &quadrature,
      const typename Triangulation<dim>::cell_iterator &cell,
      const CrackPlane<dim>                            &plane)
    {
      // FE_Q(1)'s shape function v is the one of vertex v.
      static const FE_Q<dim> q1(1);
      FEValues<dim>          values(mapping,
                           q1,
                           quadrature,
                           update_gradients | update_JxW_values);
      values.reinit(cell);
      const std::vector<double> s = vertex_distances<dim>(cell, plane);

      EmbeddedCrackKinematics<dim> result;
      result.strain_direction.assign(quadrature.size(), Tensor<1, dim>());
      double         volume = 0.;
      Tensor<1, dim> integral;
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          for (const unsigned int v : cell->vertex_indices())
            if (s[v] > 0.)
              result.strain_direction[q] += values.shape_grad(v, q);
          volume += values.JxW(q);
          integral += result.strain_direction[q] * values.JxW(q);
        }
      // A plane that only grazes the cell carries (almost) no crack area:
      // no kinematics (band_width 0), never an infinite band.
      const double area = integral * plane.normal;
      if (!(area > 1e-9 * volume / cell->diameter()))
        return EmbeddedCrackKinematics<dim>();
      result.band_width = volume / area;
      for (auto &b : result.strain_direction)
        b *= result.band_width;
      return result;
    }



    template double
    cell_extent<2>(const Triangulation<2>::cell_iterator &,
                   const Tensor<1, 2> &);
    template double
    cell_extent<3>(const Triangulation<3>::cell_iterator &,
                   const Tensor<1, 3> &);
    template CrackPlane<2>
    own_crack_plane<2>(const Triangulation<2>::cell_iterator &,
                       const Tensor<1, 2> &);
    template CrackPlane<3>
    own_crack_plane<3>(const Triangulation<3>::cell_iterator &,
                       const Tensor<1, 3> &);
    template EmbeddedCrackKinematics<2>
    embedded_crack_kinematics<2>(const Mapping<2> &,
                                 const Quadrature<2> &,
                                 const Triangulation<2>::cell_iterator &,
                                 const CrackPlane<2> &);
    template EmbeddedCrackKinematics<3>
    embedded_crack_kinematics<3>(const Mapping<3> &,
                                 const Quadrature<3> &,
                                 const Triangulation<3>::cell_iterator &,
                                 const CrackPlane<3> &);
  } // namespace discretization
} // namespace plyfrac
