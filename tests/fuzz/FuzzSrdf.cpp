/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// libFuzzer target: the SRDF reader (collision::AllowedCollisionMatrix::parseSrdf) against a 4-link planar arm,
// strict and skipping unknown links. Bad input must end in ompl_kef::util::Exception and leave the matrix as it was; a
// matrix that was read must survive writeSrdf() and a second read unchanged on every pair of non-adjacent links.

#include <ompl_kef/collision/AllowedCollisionMatrix.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

namespace
{
    using ompl_kef::collision::AllowedCollisionMatrix;

    const ompl_kef::robots::PlanarArm &arm()
    {
        static const auto robot = std::make_shared<ompl_kef::robots::PlanarArm>(
            "arm4", std::vector<ompl_kef::robots::PlanarLink>(4, ompl_kef::robots::PlanarLink{1.0, 1.0, 1.0, 0.0}),
            Eigen::VectorXd::Constant(4, -1.0), Eigen::VectorXd::Constant(4, 1.0));
        return *robot;
    }

    bool sameOffAdjacent(const AllowedCollisionMatrix &a, const AllowedCollisionMatrix &b)
    {
        for (int i = 0; i < static_cast<int>(a.size()); ++i)
        {
            for (int j = i + 2; j < static_cast<int>(a.size()); ++j)  // the arm's adjacent links are i, i + 1
            {
                if (a.reason(i, j) != b.reason(i, j))
                {
                    return false;
                }
            }
        }
        return true;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    const AllowedCollisionMatrix fresh(arm());
    for (const bool skip : {false, true})
    {
        AllowedCollisionMatrix acm(arm());
        try
        {
            acm.parseSrdf(text, "fuzz.srdf", skip);
        }
        catch (const ompl_kef::util::Exception &)
        {
            if (!sameOffAdjacent(acm, fresh))
            {
                std::abort();  // a refused file changed the matrix
            }
            continue;
        }
        std::ostringstream written;
        acm.writeSrdf(written, "arm4");
        AllowedCollisionMatrix back(arm());
        back.parseSrdf(written.str(), "written.srdf");
        if (!sameOffAdjacent(acm, back))
        {
            std::abort();  // what was written does not read back
        }
    }
    return 0;
}
