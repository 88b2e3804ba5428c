#ifndef plyfrac_discretization_cell_coupling_data_h
#define plyfrac_discretization_cell_coupling_data_h

#include <deal.II/base/symmetric_tensor.h>

#include <vector>

namespace plyfrac
{
  namespace discretization
  {
    /**
     * Per-cell data that the bulk ply loop hands to the face terms (DE
     * faces, tied surfaces), indexed by active cell index, on the owned and
     * the ghost cells (the model exchanges them).
     */
    template <int dim>
    struct CellCouplingData
    {
      /// Elastic stiffness (MPa, global frame) at the cell centre.
      std::vector<dealii::SymmetricTensor<4, dim>> stiffness;
      /**
       * Cells of inelastic plies: the cell mean of C eps(u) - sigma (MPa,
       * global frame) of the last residual, the stress the plastic strains
       * remove; the DE face fluxes subtract it. Empty or zero elsewhere.
       */
      std::vector<dealii::SymmetricTensor<2, dim>> stress_correction;
      /**
       * Explicit dynamics (Formulation::secant_face_symmetry): the weight of
       * the DE faces' symmetry term, the secant ratio 1 - |mean (C eps -
       * sigma)| / |mean C eps| of the last converged step (1 while elastic),
       * and the same of the trial state.
       */
      std::vector<double> symmetry_weight, trial_symmetry_weight;
      /**
       * The derivative of stress_correction per shape function of the cell
       * (MPa per mm of the DoF): the cell mean of (C - D) eps(phi_j) over
       * the plastic points, D the algorithmic tangent, filled with the
       * tangent; empty for cells without plastic points.
       */
      std::vector<std::vector<dealii::SymmetricTensor<2, dim>>>
        tangent_correction;
      /// Per ply (material id of the cells): whether its material has
      /// history (plasticity, softening).
      std::vector<bool> inelastic_ply;
      /**
       * Inverted cells = erode: 1 for a cell removed after it inverted
       * (its forces and the faces next to it are skipped), 0 otherwise;
       * empty while no cell has been eroded.
       */
      std::vector<double> eroded;

      /// True if the cell with active index @p c has been eroded.
      bool
      is_eroded(const unsigned int c) const
      {
        return c < eroded.size() && eroded[c] != 0.;
      }

      /// True if @p cell belongs to a ply with an inelastic material.
      template <typename Iterator>
      bool
      inelastic(const Iterator &cell) const
      {
        return inelastic_ply[cell->material_id()];
      }
    };
  } // namespace discretization
} // namespace plyfrac

#endif
