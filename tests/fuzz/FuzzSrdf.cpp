/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// libFuzzer target: the SRDF reader (collision::AllowedCollisionMatrix::parseSrdf) against planar2's links, strict
// and skipping unknown links. Bad input must end in ompl_kef::Exception; the matrix stays symmetric.

#include <ompl_kef/Exception.h>
#include <ompl_kef/collision/AllowedCollisionMatrix.h>
#include <ompl_kef/robots/PlanarArm.h>

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const auto robot = ompl_kef::robots::PlanarArm::paper2Link();
    const std::string text(reinterpret_cast<const char *>(data), size);
    for (const bool skip : {false, true})
    {
        ompl_kef::collision::AllowedCollisionMatrix acm(*robot);
        try
        {
            acm.parseSrdf(text, "fuzz.srdf", skip);
        }
        catch (const ompl_kef::Exception &)
        {
        }
        for (std::size_t a = 0; a < acm.size(); ++a)
        {
            for (std::size_t b = 0; b < acm.size(); ++b)
            {
                if (acm.reason(static_cast<int>(a), static_cast<int>(b)) !=
                    acm.reason(static_cast<int>(b), static_cast<int>(a)))
                {
                    std::abort();
                }
            }
        }
    }
    return 0;
}
