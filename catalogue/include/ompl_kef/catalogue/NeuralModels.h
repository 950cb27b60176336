/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_NEURAL_MODELS_H
#define OMPL_KEF_CATALOGUE_NEURAL_MODELS_H

#include <ompl_kef/neural/NeuralModelFile.h>

#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief The shipped neural model of robot \p robotName, relative to a data folder
            (util::dataSearchPath()): `models/<robotName>.kefnn`. */
        std::string shippedNeuralModelFile(const std::string &robotName);

        /** \brief The `models/` folder of every data folder, in util::dataSearchPath() order. */
        std::vector<std::string> neuralModelSearchPath();

        /** \brief Where a model named \p spec is: \p spec itself when it names an existing file, else
            `<dir>/<spec>.kefnn` for the first of \p searchDirs holding it.
            \throws ompl_kef::util::Exception listing the places looked at. */
        std::string resolveNeuralModelPath(const std::string &spec, const std::vector<std::string> &searchDirs);

        /** \brief The model file \p spec names: \p spec itself when it is an existing file, else
            `<dir>/<spec>.kefnn` for the first folder of neuralModelSearchPath() holding it ("franka" is the
            shipped Franka model). \throws ompl_kef::util::Exception listing the places looked at. */
        std::string findNeuralModel(const std::string &spec);

        /** \brief neural::loadNeuralModel(), with the robot of a midpoint-metric model loaded by name when
            \p metricRobot is null: a robot shipped with ompl_kef (never a path, so that a model file does not
            make the loader read other files). \throws ompl_kef::util::Exception as neural::loadNeuralModel(),
            and for a midpoint-metric model of a robot that is not shipped. */
        neural::NeuralModel loadNeuralModel(const std::string &path, const std::string &expectedRobot = "",
                                            robots::RobotModelConstPtr metricRobot = nullptr);
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
