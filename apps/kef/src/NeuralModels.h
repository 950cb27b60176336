/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_KEF_NEURAL_MODELS_H
#define OMPL_KEF_KEF_NEURAL_MODELS_H

#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/robots/RobotModel.h>

#include <string>

#include "ArgParser.h"

namespace kef
{
    /** \brief A neural model loaded for `kef`: \p spec is a file, or the name of a shipped model (`planar2`
        finds models/planar2.kefnn under the data folders of util::dataSearchPath(): $OMPL_KEF_DATA_DIR, the
        installed share/ompl_kef, the source tree), with the robot it belongs to. \throws ompl_kef::util::Exception
        naming the model and the robot. */
    struct LoadedNeuralModel
    {
        std::string path;
        ompl_kef::neural::NeuralModel model;
        ompl_kef::robots::RobotModelConstPtr robot;
    };

    /** \brief The file of \p spec: \p spec itself when it names a file, else models/SPEC.kefnn in the first data
        folder holding it. \throws ompl_kef::util::Exception listing the places looked at. */
    std::string neuralModelPath(const std::string &spec);

    /** \brief Loads a model by file or name, and its robot: \p robot when not null (the model must be of that
        robot: ompl_kef::catalogue::loadNeuralModel() with it), else loadRobot() of the name stored in the file. */
    LoadedNeuralModel loadNeuralModelForKef(const std::string &spec,
                                            const ompl_kef::robots::RobotModelConstPtr &robot = nullptr);

    /** \brief `--flow one-way|two-way` of the commands that follow a neural field's gradient flow: two-way (the
        default) also follows it from the goal and keeps the shorter path (GradientFlowOptions::fromBothEnds). */
    OptionSpec flowDirectionOption();

    /** \brief Whether `--flow` asks for two-way flows. \throws UsageError for any other value than one-way and
        two-way. */
    bool twoWayFlow(const ParsedArgs &args);
}  // namespace kef

#endif
