#ifndef plyfrac_interface_penalty_bond_law_h
#define plyfrac_interface_penalty_bond_law_h

#include <plyfrac/interface/interface_law.h>

namespace plyfrac
{
  namespace interface
  {
    /**
     * The seed's penalty-bond law, intrinsic: linear elastic t = K jump
     * (K = diag(Kn, Ks, Ks)) up to the onset criterion of that traction,
     * then linear softening of the effective traction to zero at the
     * effective opening lambda_f N/Kn, lambda_f = G_c(B) / Y0 with Y0 the
     * elastic energy at onset, so that a proportional opening dissipates
     * G_c(B) exactly; secant unloading to the origin, damage never
     * decreases. In pure mode I the peak is N and the opening at zero
     * traction 2 G_Ic / N (mode II: S, 2 G_IIc / S). The elastic branch
     * makes the interface compliant (it opens N / Kn = 3.1e-4 mm at the
     * peak with the defaults): kept for comparison
     * (doc/theory/interface_laws.md, eq. (I.11)).
     */
    class PenaltyBondLaw : public InterfaceLaw
    {
    public:
      explicit PenaltyBondLaw(const InterfaceParameters &parameters);

      InterfaceResponse
      update(const Eigen::Vector3d &jump,
             const InterfaceState  &old_state,
             InterfaceState        &new_state) const override;

      bool
      extrinsic() const override;

      std::string
      name() const override;
    };
  } // namespace interface
} // namespace plyfrac

#endif
