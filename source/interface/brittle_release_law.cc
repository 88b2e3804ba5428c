#include <plyfrac/interface/brittle_release_law.h>

namespace plyfrac
{
  namespace interface
  {
    BrittleReleaseLaw::BrittleReleaseLaw(const InterfaceParameters &parameters)
        : ExtrinsicBilinearLaw(parameters, true)
    {}



    std::string
    BrittleReleaseLaw::name() const
    {
      return "brittle";
    }
  } // namespace interface
} // namespace plyfrac
