/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <fstream>

namespace ompl_kef
{
    namespace catalogue
    {
        std::string shippedNeuralModelFile(const std::string &robotName)
        {
            const std::optional<ShippedRobot> robot = findShippedRobot(robotName);
            return robot && !robot->neuralModel.empty() ? robot->neuralModel : "models/" + robotName + ".kefnn";
        }

        std::vector<std::string> neuralModelSearchPath()
        {
            std::vector<std::string> dirs;
            for (const std::string &d : util::dataSearchPath())
            {
                dirs.push_back(d + "/models");
            }
            return dirs;
        }

        std::string resolveNeuralModelPath(const std::string &spec, const std::vector<std::string> &searchDirs)
        {
            if (std::ifstream(spec).good())
            {
                return spec;
            }
            std::string tried = "'" + spec + "'";
            // A path (a '/' or the .kefnn extension) names one file; only a bare name is looked up in searchDirs.
            const bool isPath = spec.find('/') != std::string::npos ||
                                (spec.size() > 6 && spec.compare(spec.size() - 6, 6, ".kefnn") == 0);
            if (isPath)
            {
                throw util::Exception("model '" + spec + "'", "not found: no readable file at that path");
            }
            for (const std::string &dir : searchDirs)
            {
                const std::string candidate = dir + "/" + spec + ".kefnn";
                if (std::ifstream(candidate).good())
                {
                    return candidate;
                }
                tried += ", '" + candidate + "'";
            }
            throw util::Exception("model '" + spec + "'", "not found; looked for " + tried);
        }

        std::string findNeuralModel(const std::string &spec)
        {
            // A robot of the catalogue names its model; a shipped model sits under its name in models/ too.
            const std::optional<ShippedRobot> robot = findShippedRobot(spec);
            if (robot && !robot->neuralModel.empty())
            {
                try
                {
                    return catalogueDataFile(robot->neuralModel);
                }
                catch (const util::Exception &)
                {
                    // not installed: looked up by name below, whose message lists every place searched
                }
            }
            return resolveNeuralModelPath(spec, neuralModelSearchPath());
        }

        neural::NeuralModel loadNeuralModel(const std::string &path, const std::string &expectedRobot,
                                            robots::RobotModelConstPtr metricRobot)
        {
            const auto shippedRobot = [&path](const std::string &name)
            {
                const std::vector<std::string> shipped = builtinRobotNames();
                if (std::find(shipped.begin(), shipped.end(), name) == shipped.end())
                {
                    throw util::Exception("model file '" + path + "'",
                                          "uses the mass matrix of robot '" + name +
                                              "' (pair_distance midpoint-metric), which is not a robot shipped with "
                                              "ompl_kef; expected that robot to be passed in");
                }
                return loadRobot(name);
            };
            return neural::loadNeuralModel(path, expectedRobot, std::move(metricRobot), shippedRobot);
        }
    }  // namespace catalogue
}  // namespace ompl_kef
