/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_FIELD_NEURAL_NEURAL_MODEL_FILE_H
#define OMPL_KEF_FIELD_NEURAL_NEURAL_MODEL_FILE_H

#include <ompl_kef/field/neural/NeuralEnergyField.h>

#include <map>
#include <memory>
#include <string>

namespace ompl_kef
{
    namespace field
    {
        /** \brief Newest version of the model file format that this build reads and writes (it writes version 1,
            readable by older builds, for a field with the Euclidean pair distance). */
        constexpr unsigned int NEURAL_MODEL_FORMAT_VERSION = 2;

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
                norm_metric <n x n numbers, row by row>   (version 2, only when the pair distance is not Euclidean)
                meta <key> <value>        (any number of lines: how the model was trained)
                parameters <count>
                <count numbers, one per line, shortest round-trip text>
                checksum <16 hex digits>  (FNV-1a 64 of every byte before this line)

            \throws ompl_kef::Exception naming \p path when it cannot be written. */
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

        /** \brief Reads a model file.
            \param[in] expectedRobot when not empty, the robot the model must belong to.
            \throws ompl_kef::Exception naming \p path and what is wrong: not a model file, a version newer
            than NEURAL_MODEL_FORMAT_VERSION, a missing or malformed field (a truncated file), a checksum
            mismatch (a corrupt file), or a model of another robot. */
        NeuralModel loadNeuralModel(const std::string &path, const std::string &expectedRobot = "");

        /** \brief Where a model named \p spec is: \p spec itself when it names an existing file, else
            `<dir>/<spec>.kefnn` for the first of \p searchDirs holding it.
            \throws ompl_kef::Exception listing the places looked at. */
        std::string resolveNeuralModelPath(const std::string &spec, const std::vector<std::string> &searchDirs);

        /** \brief FNV-1a 64-bit hash of \p bytes (the model file checksum). */
        std::uint64_t fnv1a64(const std::string &bytes);
    }  // namespace field
}  // namespace ompl_kef

#endif
