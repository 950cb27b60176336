/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_NEURAL_NEURAL_MODEL_FILE_H
#define OMPL_KEF_NEURAL_NEURAL_MODEL_FILE_H

#include <ompl_kef/neural/NeuralEnergyField.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace ompl_kef
{
    namespace neural
    {
        /** \brief Newest version of the model file format that this build reads and writes. A file is written in
            the oldest version that holds its field, readable by older builds: 1 for the Euclidean pair distance,
            2 with a norm_metric matrix, 3 for the midpoint mass-matrix pair distance. */
        constexpr unsigned int NEURAL_MODEL_FORMAT_VERSION = 3;

        /** \brief Writes \p field to \p path in the versioned text format:

                kef-neural-model <version>
                robot <name>
                joints <n>
                activation <tanh|softplus|silu>
                features <joints|joints-sin-cos>
                hidden <w1> <w2> ...
                lower <n numbers>
                upper <n numbers>
                output_scale <c>
                norm_metric <n x n numbers, row by row>   (version 2, only when the pair distance is |q1 - q2|_A)
                pair_distance midpoint-metric             (version 3: |q1 - q2|_{M((q1 + q2) / 2)} of the robot)
                meta <key> <value>        (any number of lines: how the model was trained)
                parameters <count>
                <count numbers, one per line, shortest round-trip text>
                checksum <16 hex digits>  (FNV-1a 64 of every byte before this line)

            \throws ompl_kef::util::Exception naming \p path when it cannot be written. */
        void saveNeuralModel(const NeuralEnergyField &field, const std::string &path,
                             const std::map<std::string, std::string> &meta = {});

        /** \brief A model read back by loadNeuralModel(), with its meta lines. */
        struct NeuralModel
        {
            /** \brief The field. */
            std::shared_ptr<NeuralEnergyField> field;
            /** \brief The meta lines (training command, seed, ...). */
            std::map<std::string, std::string> meta;
        };

        /** \brief The robot of a given name, for the metric of a midpoint-metric model (see loadNeuralModel()). */
        using MetricRobotResolver = std::function<robots::RobotModelConstPtr(const std::string &robotName)>;

        /** \brief Reads a model file.
            \param[in] expectedRobot when not empty, the robot the model must belong to.
            \param[in] metricRobot the robot of a midpoint-metric model (version 3), which must have the file's
                robot name; null: \p resolveMetricRobot of that name (catalogue::loadNeuralModel() resolves the
                robots shipped with ompl_kef).
            \param[in] resolveMetricRobot asked for a midpoint-metric model's robot when \p metricRobot is null;
                empty: such a model needs \p metricRobot.
            \throws ompl_kef::util::Exception naming \p path and what is wrong: not a model file, a version newer
            than NEURAL_MODEL_FORMAT_VERSION, a missing or malformed field (a truncated file), a checksum
            mismatch (a corrupt file), a model of another robot, or a midpoint-metric model whose robot cannot be
            loaded. */
        NeuralModel loadNeuralModel(const std::string &path, const std::string &expectedRobot = "",
                                    robots::RobotModelConstPtr metricRobot = nullptr,
                                    const MetricRobotResolver &resolveMetricRobot = {});

        /** \brief FNV-1a 64-bit hash of \p bytes (the model file checksum). */
        std::uint64_t fnv1a64(const std::string &bytes);
    }  // namespace neural
}  // namespace ompl_kef

#endif
