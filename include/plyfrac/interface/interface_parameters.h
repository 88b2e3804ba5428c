#ifndef plyfrac_interface_interface_parameters_h
#define plyfrac_interface_interface_parameters_h

#include <plyfrac/interface/interface_law.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <string>

namespace plyfrac
{
  namespace interface
  {
    /**
     * Parameters of subsection "Discrete elements/Interlaminar": the law of
     * the interlaminar faces (DE cells of different plies), its strengths,
     * energies, penalties and friction, and the box of pre-existing
     * delamination (doc/theory/interface_laws.md). The DE region itself is
     * discretization::DiscreteRegionParameters (subsection "Discrete
     * elements").
     */
    struct InterlaminarParameters
    {
      /**
       * Law of the interlaminar faces (DE cells of different plies):
       * "intact" (the interior-penalty coupling forever) or the name of a
       * registered law (create_interface_law()): "bilinear"
       * (quadratic-stress onset, then extrinsic Benzeggagh-Kenane
       * softening), "brittle" (onset, then release) or "penalty bond" (the
       * seed's intrinsic law); after failure contact and Coulomb friction.
       */
      std::string law = "intact";
      /**
       * Pre-existing delamination (mm): interlaminar faces whose centre
       * lies in the box [initial_crack_min, initial_crack_max] start as
       * failed (contact and friction only), e.g. the starter crack a0 of a
       * DCB. Empty unless max exceeds min in every coordinate.
       */
      dealii::Point<3> initial_crack_min, initial_crack_max;
      bool             has_initial_crack = false;

      /// Strengths (MPa), energies (N/mm), penalties (N/mm^3), friction.
      InterfaceParameters interface;

      /// True if an interlaminar face with centre @p center (mm) starts
      /// failed.
      template <int dim>
      bool
      in_initial_crack(const dealii::Point<dim> &center) const;

      /// Declare subsection "Discrete elements/Interlaminar".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Read the subsection; throws InputError naming a faulty entry.
      void
      parse_parameters(dealii::ParameterHandler &prm, const unsigned int dim);
    };
  } // namespace interface
} // namespace plyfrac

#endif
