/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// libFuzzer target: the neural model file reader (catalogue::loadNeuralModel), then U and its gradient at the middle
// of the model's box. Inputs are taken as they are (a mutated file fails its checksum and is refused early) and
// also with a correct checksum line appended after the input's own text up to its last "checksum" line, so that
// the fuzzer reaches the parser behind the checksum. Bad input must end in ompl_kef::util::Exception.

#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/util/Exception.h>
#include <unistd.h>

#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace
{
    void loadAndQuery(const std::string &file, const std::string &text)
    {
        {
            std::ofstream out(file, std::ios::binary | std::ios::trunc);
            out << text;
        }
        try
        {
            const auto model = ompl_kef::catalogue::loadNeuralModel(file);
            const auto &field = *model.field;
            const Eigen::VectorXd a = field.lowerBounds() + 0.25 * (field.upperBounds() - field.lowerBounds());
            const Eigen::VectorXd b = field.lowerBounds() + 0.75 * (field.upperBounds() - field.lowerBounds());
            Eigen::VectorXd g(field.dimension());
            field.value(a, b);
            field.gradient(a, b, g);
        }
        catch (const ompl_kef::util::Exception &)
        {
        }
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string file = "/tmp/ompl_kef_fuzz_model_" + std::to_string(::getpid()) + ".kefnn";
    const std::string text(reinterpret_cast<const char *>(data), size);
    loadAndQuery(file, text);

    std::string body = text;
    const std::size_t at = body.rfind("checksum ");
    if (at != std::string::npos && (at == 0 || body[at - 1] == '\n'))
    {
        body.resize(at);
    }
    char line[64];
    std::snprintf(line, sizeof line, "checksum %016" PRIx64 "\n", ompl_kef::neural::fnv1a64(body));
    loadAndQuery(file, body + line);
    return 0;
}
