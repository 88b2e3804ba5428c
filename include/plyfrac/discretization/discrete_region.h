#ifndef plyfrac_discretization_discrete_region_h
#define plyfrac_discretization_discrete_region_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace plyfrac
{
  namespace discretization
  {
    /// Which cells form the discrete-element (DE) region.
    enum class RegionType
    {
      /// Everything is FE (continuous).
      none,
      /// The whole structure is DE.
      all,
      /// The cells whose centre lies in an axis-aligned box.
      box,
      /// The cells of a list of plies.
      plies
    };

    /**
     * Parameters of subsection "Discrete elements": the DE region (cells
     * with FE_DGQ, every face a potential discontinuity) and the interior
     * penalty of the intact coupling (doc/theory/de_faces.md, eqs.
     * (D.3)-(D.5)). The interlaminar law of its subsection "Interlaminar" is
     * interface::InterlaminarParameters.
     */
    struct DiscreteRegionParameters
    {
      RegionType region = RegionType::none;
      /// Corners of the box (mm), used for RegionType::box.
      dealii::Point<3> box_min, box_max;
      /// Ply indices (0 = first ply of the stacking sequence).
      std::vector<unsigned int> plies;
      /**
       * Interior-penalty factor eta (dimensionless) of the intact coupling
       * eta (n.C.n) / h; 0 = automatic, 2 p (p + 1) for degree p.
       */
      double penalty = 0.;
      /**
       * Open the faces of cracked DE cells (doc/theory/crack_insertion.md, seed
       * section 4): once a point of a DE cell of an inelastic ply passes its
       * material's crack limit, the cell's faces to other DE cells of the
       * same ply whose outward normal lies within 45 degrees of the crack
       * normal (in its canonical orientation, see crack_faces.h) open for
       * good: they carry penalty
       * contact and Coulomb friction only (the Interlaminar stiffnesses and
       * friction coefficient), no tension.
       */
      bool open_cracked_faces = false;
      /**
       * With open_cracked_faces: cracks grow as planes from the cell that
       * starts them through the cells they cross (crack tracking,
       * discretization::CrackPlane), instead of each cracked cell opening
       * the faces its own crack normal selects.
       */
      bool track_cracks = true;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Read the subsection; throws InputError naming a faulty entry.
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const unsigned int        dim,
                       const unsigned int        n_plies);

      /// True if a cell with centre @p center (mm) in ply @p ply is DE.
      template <int dim>
      bool
      contains(const dealii::Point<dim> &center, const unsigned int ply) const;

      /// The penalty factor for degree @p degree.
      double
      penalty_factor(const unsigned int degree) const
      {
        return penalty > 0. ? penalty : 2. * degree * (degree + 1.);
      }
    };
  } // namespace discretization
} // namespace plyfrac

#endif
