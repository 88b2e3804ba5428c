#include <plyfrac/discretization/crack_faces.h>

#include <cmath>

namespace plyfrac
{
  namespace discretization
  {
    using namespace dealii;

    template <int dim>
    Tensor<1, dim>
    canonical_crack_normal(const Tensor<1, dim> &n)
    {
      unsigned int largest = 0;
      for (unsigned int d = 1; d < dim; ++d)
        if (std::abs(n[d]) > std::abs(n[largest]) + 1e-9)
          largest = d;
      return n[largest] < 0. ? Tensor<1, dim>(-n) : n;
    }



    template <int dim>
    Tensor<1, dim>
    face_normal(const typename Triangulation<dim>::cell_iterator &cell,
                const unsigned int                                f)
    {
      const auto     face = cell->face(f);
      Tensor<1, dim> n;
      if constexpr (dim == 2)
        {
          const Tensor<1, dim> t = face->vertex(1) - face->vertex(0);
          n[0]                   = t[1];
          n[1]                   = -t[0];
        }
      else
        n = cross_product_3d(face->vertex(3) - face->vertex(0),
                             face->vertex(2) - face->vertex(1));
      if ((face->center() - cell->center()) * n < 0.)
        n = -n;
      return n / n.norm();
    }



    template <int dim>
    unsigned int
    crack_face_mask(const typename Triangulation<dim>::cell_iterator &cell,
                    const Tensor<1, dim> &crack_normal)
    {
      const Tensor<1, dim> n         = canonical_crack_normal(crack_normal);
      const double         threshold = std::sqrt(0.5) - 1e-6;
      unsigned int         mask      = 0;
      for (const unsigned int f : cell->face_indices())
        if (face_normal<dim>(cell, f) * n >= threshold)
          mask |= (1u << f);
      return mask;
    }



    template <int dim>
    bool
    plane_crosses_cell(const typename Triangulation<dim>::cell_iterator &cell,
                       const CrackPlane<dim>                            &plane)
    {
      const double tolerance = 1e-6 * cell->diameter();
      bool         below = false, above = false;
      for (const unsigned int v : cell->vertex_indices())
        {
          const double s = plane.normal * (cell->vertex(v) - plane.point);
          below          = below || s < -tolerance;
          above          = above || s > tolerance;
        }
      return below && above;
    }



    template <int dim>
    unsigned int
    plane_face_mask(const typename Triangulation<dim>::cell_iterator &cell,
                    const CrackPlane<dim>                            &plane)
    {
      const double tolerance = 1e-6 * cell->diameter();
      const auto   positive  = [&](const Point<dim> &x) {
        return plane.normal * (x - plane.point) > -tolerance;
      };
      const bool   own_side = positive(cell->center());
      unsigned int mask     = 0;
      for (const unsigned int f : cell->face_indices())
        if (!cell->at_boundary(f) &&
            positive(cell->neighbor(f)->center()) != own_side)
          mask |= (1u << f);
      return mask;
    }



    template bool
    plane_crosses_cell<2>(const Triangulation<2>::cell_iterator &,
                          const CrackPlane<2> &);
    template bool
    plane_crosses_cell<3>(const Triangulation<3>::cell_iterator &,
                          const CrackPlane<3> &);
    template unsigned int
    plane_face_mask<2>(const Triangulation<2>::cell_iterator &,
                       const CrackPlane<2> &);
    template unsigned int
    plane_face_mask<3>(const Triangulation<3>::cell_iterator &,
                       const CrackPlane<3> &);
    template Tensor<1, 2>
    canonical_crack_normal(const Tensor<1, 2> &);
    template Tensor<1, 3>
    canonical_crack_normal(const Tensor<1, 3> &);
    template Tensor<1, 2>
    face_normal<2>(const Triangulation<2>::cell_iterator &, const unsigned int);
    template Tensor<1, 3>
    face_normal<3>(const Triangulation<3>::cell_iterator &, const unsigned int);
    template unsigned int
    crack_face_mask<2>(const Triangulation<2>::cell_iterator &,
                       const Tensor<1, 2> &);
    template unsigned int
    crack_face_mask<3>(const Triangulation<3>::cell_iterator &,
                       const Tensor<1, 3> &);
  } // namespace discretization
} // namespace plyfrac
