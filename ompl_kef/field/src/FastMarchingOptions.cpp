/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/field/FastMarchingOptions.h>
#include <ompl_kef/util/Exception.h>

namespace ompl_kef
{
    namespace field
    {
        std::string toString(Factorisation f)
        {
            switch (f)
            {
                case Factorisation::NONE:
                    return "none";
                case Factorisation::NEAR_SEED:
                    return "near";
                case Factorisation::FULL:
                    return "full";
            }
            return "unknown";
        }

        Factorisation parseFactorisation(const std::string &text)
        {
            if (text == "none")
            {
                return Factorisation::NONE;
            }
            if (text == "near")
            {
                return Factorisation::NEAR_SEED;
            }
            if (text == "full")
            {
                return Factorisation::FULL;
            }
            throw util::Exception("factorisation '" + text + "'", "unknown; expected none, near or full");
        }
    }  // namespace field
}  // namespace ompl_kef
