#ifndef plyfrac_interface_brittle_release_law_h
#define plyfrac_interface_brittle_release_law_h

#include <plyfrac/interface/extrinsic_bilinear_law.h>

namespace plyfrac
{
  namespace interface
  {
    /**
     * Extrinsic brittle release: at onset (initiate()) the cohesive traction
     * drops to zero at once and the point is failed; the elastic energy
     * released, 1/2 (<t_n0>^2 / Kn + |t_s0|^2 / Ks), is the dissipated
     * energy. A compressive onset traction stays as contact (origin as in
     * ExtrinsicBilinearLaw, so the normal traction is continuous). It is
     * the extrinsic bilinear law with the release in place of the softening
     * branch (same onset, origin, contact and friction).
     */
    class BrittleReleaseLaw : public ExtrinsicBilinearLaw
    {
    public:
      explicit BrittleReleaseLaw(const InterfaceParameters &parameters);

      std::string
      name() const override;
    };
  } // namespace interface
} // namespace plyfrac

#endif
