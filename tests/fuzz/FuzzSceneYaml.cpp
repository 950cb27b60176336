/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// libFuzzer target: the scene YAML parser (collision::parseScene) and its check against planar2. Mesh paths
// resolve against a folder that does not exist, so no mesh is read. Bad input must end in ompl_kef::util::Exception.

#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/robots/PlanarArm.h>
#include <ompl_kef/util/Exception.h>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const auto robot = ompl_kef::catalogue::paper2LinkArm();
    try
    {
        const ompl_kef::collision::Scene scene = ompl_kef::collision::parseScene(
            std::string(reinterpret_cast<const char *>(data), size), "fuzz.yaml", "/nonexistent-ompl-kef-fuzz");
        ompl_kef::collision::checkSceneForRobot(scene, *robot);
    }
    catch (const ompl_kef::util::Exception &)
    {
    }
    return 0;
}
