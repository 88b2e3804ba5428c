#include <plyfrac/interface/penalty_bond_law.h>

namespace plyfrac
{
  namespace interface
  {
    PenaltyBondLaw::PenaltyBondLaw(const InterfaceParameters &parameters)
        : InterfaceLaw(parameters)
    {}



    InterfaceResponse
    PenaltyBondLaw::update(const Eigen::Vector3d &jump,
                           const InterfaceState  &old_state,
                           InterfaceState        &new_state) const
    {
      return common_update(jump, old_state, new_state);
    }



    bool
    PenaltyBondLaw::extrinsic() const
    {
      return false;
    }



    std::string
    PenaltyBondLaw::name() const
    {
      return "penalty bond";
    }
  } // namespace interface
} // namespace plyfrac
