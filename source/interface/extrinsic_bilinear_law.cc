#include <plyfrac/interface/extrinsic_bilinear_law.h>

namespace plyfrac
{
  namespace interface
  {
    namespace
    {
      /// Onset data common to the extrinsic laws; returns delta0 = K^-1 t0.
      Eigen::Vector3d
      record_onset(const Eigen::Vector3d &jump,
                   const Eigen::Vector3d &traction,
                   const double           Kn,
                   const double           Ks,
                   InterfaceState        &state)
      {
        state.onset_jump     = jump;
        state.onset_traction = traction;
        const Eigen::Vector3d delta0(traction[0] / Kn,
                                     traction[1] / Ks,
                                     traction[2] / Ks);
        state.onset_energy = 0.5 * traction.dot(delta0);
        return delta0;
      }
    } // namespace



    ExtrinsicBilinearLaw::ExtrinsicBilinearLaw(
      const InterfaceParameters &parameters)
        : ExtrinsicBilinearLaw(parameters, false)
    {}



    ExtrinsicBilinearLaw::ExtrinsicBilinearLaw(
      const InterfaceParameters &parameters,
      const bool                 release_at_onset)
        : InterfaceLaw(parameters)
        , release_at_onset(release_at_onset)
    {}



    InterfaceResponse
    ExtrinsicBilinearLaw::update(const Eigen::Vector3d &jump,
                                 const InterfaceState  &old_state,
                                 InterfaceState        &new_state) const
    {
      return common_update(jump, old_state, new_state);
    }



    bool
    ExtrinsicBilinearLaw::extrinsic() const
    {
      return true;
    }



    void
    ExtrinsicBilinearLaw::initiate(const Eigen::Vector3d &jump,
                                   const Eigen::Vector3d &traction,
                                   InterfaceState        &state) const
    {
      if (state.status != InterfaceStatus::bonded)
        return;
      const Eigen::Vector3d delta0 =
        record_onset(jump, traction, Kn, Ks, state);
      start_softening(delta0, lambda(delta0), release_at_onset, state);
    }



    std::string
    ExtrinsicBilinearLaw::name() const
    {
      return "bilinear";
    }
  } // namespace interface
} // namespace plyfrac
