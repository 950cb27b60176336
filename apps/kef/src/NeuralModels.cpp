/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "NeuralModels.h"

#include <ompl_kef/Exception.h>
#include <ompl_kef/robots/RobotLibrary.h>

namespace kef
{
    LoadedNeuralModel loadNeuralModelForKef(const std::string &spec, const ompl_kef::robots::RobotModelConstPtr &robot)
    {
        const std::vector<std::string> dirs = {KEF_SOURCE_MODEL_DIR, KEF_INSTALLED_MODEL_DIR};
        LoadedNeuralModel out;
        out.path = ompl_kef::field::resolveNeuralModelPath(spec, dirs);
        out.model = robot ? ompl_kef::field::loadNeuralModel(out.path, robot->name(), robot)
                          : ompl_kef::field::loadNeuralModel(out.path);
        // A midpoint-metric model already holds its robot (it evaluates the robot's mass matrix).
        out.robot = robot                               ? robot
                    : out.model.field->midpointMetric() ? out.model.field->metricRobot()
                                                        : ompl_kef::robots::loadRobot(out.model.field->robotName());
        if (out.robot->dimension() != out.model.field->dimension())
        {
            throw ompl_kef::Exception("model file '" + out.path + "'",
                                      "has " + std::to_string(out.model.field->dimension()) + " joints; robot '" +
                                          out.robot->name() + "' has " + std::to_string(out.robot->dimension()));
        }
        return out;
    }

    OptionSpec flowDirectionOption()
    {
        return {"flow", "one-way|two-way",
                "gradient flow from the start only, or from both ends keeping the shorter path", false, "two-way"};
    }

    bool twoWayFlow(const ParsedArgs &args)
    {
        const std::string flow = args.value("flow");
        if (flow != "one-way" && flow != "two-way")
        {
            throw UsageError("--flow: '" + flow + "'; expected one-way or two-way");
        }
        return flow == "two-way";
    }
}  // namespace kef
