#ifndef plyfrac_interface_extrinsic_bilinear_law_h
#define plyfrac_interface_extrinsic_bilinear_law_h

#include <plyfrac/interface/interface_law.h>

namespace plyfrac
{
  namespace interface
  {
    /**
     * Extrinsic bilinear mixed-mode softening. Before onset the continuum
     * coupling carries the point and the law is inactive. At onset
     * (initiate()) the law takes over from the coupling's traction t0: its
     * origin is placed at onset_jump - K^-1 t0, so that the traction is
     * continuous (= t0) at the switch; it is then the penalty-bond law's
     * bilinear triangle from that origin, with softening starting at
     * lambda0 = sqrt(onset_index(t0)) and the critical energy G_c(B) of
     * Benzeggagh-Kenane, B fixed at onset. The intact coupling stored no
     * spring energy, so the triangle is sized for the work from onset to
     * be G_c(B): it holds G_c + onset_energy, where onset_energy = 1/2 t0 .
     * K^-1 t0 is the energy of the fictitious spring up to the origin (3.5 %
     * of G_c with the default penalties). Hence: the peak traction is t0
     * (N in pure mode I, S in pure mode II when onset is met exactly), the
     * opening at zero traction from onset is 2 G_c / sigma_c (sigma_c = the
     * effective onset traction), and dissipated_energy - onset_energy =
     * G_c(B), the energy the structure supplies (exactly for proportional
     * openings). K only sets the origin's offset, the unloading secant and
     * the contact/stick stiffness.
     *
     * BrittleReleaseLaw is this law with a release at onset instead of the
     * softening branch.
     */
    class ExtrinsicBilinearLaw : public InterfaceLaw
    {
    public:
      explicit ExtrinsicBilinearLaw(const InterfaceParameters &parameters);

      InterfaceResponse
      update(const Eigen::Vector3d &jump,
             const InterfaceState  &old_state,
             InterfaceState        &new_state) const override;

      bool
      extrinsic() const override;

      void
      initiate(const Eigen::Vector3d &jump,
               const Eigen::Vector3d &traction,
               InterfaceState        &state) const override;

      std::string
      name() const override;

    protected:
      /**
       * With @p release_at_onset, initiate() fails the point at once,
       * dissipating the elastic energy released (InterfaceLaw::
       * start_softening() with brittle = true): BrittleReleaseLaw.
       */
      ExtrinsicBilinearLaw(const InterfaceParameters &parameters,
                           const bool                 release_at_onset);

    private:
      /// Fail at onset instead of softening.
      const bool release_at_onset;
    };
  } // namespace interface
} // namespace plyfrac

#endif
