/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// libFuzzer target: URDF loading through ompl_kef's own code, as `kef --robot FILE.urdf` does it
// (catalogue::loadRobot -> parseUrdfFile -> KinematicTree), then M(q), dM/dq and the link frames at the middle of the
// joint box of what it accepts. Bad input must end in ompl_kef::util::Exception.

#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/util/Exception.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string file = "/tmp/ompl_kef_fuzz_urdf_" + std::to_string(::getpid()) + ".urdf";
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    }
    try
    {
        const auto robot = ompl_kef::catalogue::loadRobot(file);
        const auto robotData = robot->createData();
        Eigen::VectorXd q = 0.5 * (robot->lowerBounds() + robot->upperBounds());
        ompl_kef::robots::computeMassMatrix(*robot, *robotData, q);
        ompl_kef::robots::computeMassMatrixDerivatives(*robot, *robotData, q);
        if (!robot->linkNames().empty())
        {
            ompl_kef::robots::computeLinkFrames(*robot, *robotData, q);
        }
    }
    catch (const ompl_kef::util::Exception &)
    {
    }
    return 0;
}
