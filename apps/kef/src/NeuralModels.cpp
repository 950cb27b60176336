/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "NeuralModels.h"

#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>

namespace kef
{
    std::string neuralModelPath(const std::string &spec)
    {
        return ompl_kef::catalogue::findNeuralModel(spec);
    }

    LoadedNeuralModel loadNeuralModelForKef(const std::string &spec, const ompl_kef::robots::RobotModelConstPtr &robot)
    {
        LoadedNeuralModel out;
        out.path = neuralModelPath(spec);
        out.model = robot ? ompl_kef::catalogue::loadNeuralModel(out.path, robot->name(), robot)
                          : ompl_kef::catalogue::loadNeuralModel(out.path);
        // A midpoint-metric model already holds its robot (it evaluates the robot's mass matrix).
        if (!robot && !out.model.field->midpointMetric())
        {
            // Without a robot given, the model's robot must be one ompl_kef ships (a model trained on a URDF
            // robot answered "robot 'c': unknown", naming neither the model nor what to do).
            const std::vector<std::string> builtin = ompl_kef::catalogue::builtinRobotNames();
            const std::string &name = out.model.field->robotName();
            if (std::find(builtin.begin(), builtin.end(), name) == builtin.end())
            {
                throw ompl_kef::util::Exception(
                    "model file '" + out.path + "'",
                    "was trained for robot '" + name +
                        "', which is not shipped with ompl_kef; expected a model of a shipped "
                        "robot here, or kef plan --robot FILE.urdf --model with that robot");
            }
        }
        out.robot = robot                               ? robot
                    : out.model.field->midpointMetric() ? out.model.field->metricRobot()
                                                        : ompl_kef::catalogue::loadRobot(out.model.field->robotName());
        if (out.robot->dimension() != out.model.field->dimension())
        {
            throw ompl_kef::util::Exception("model file '" + out.path + "'",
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
