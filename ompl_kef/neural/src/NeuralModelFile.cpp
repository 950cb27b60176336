/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/neural/NeuralModelFile.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace ompl_kef
{
    namespace neural
    {
        namespace
        {
            constexpr const char *MODEL_FILE_MAGIC = "kef-neural-model";

            std::string number(double v)
            {
                char buffer[64];
                const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
                return std::string(buffer, result.ptr);
            }

            std::string hex64(std::uint64_t v)
            {
                char buffer[17];
                std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
                return buffer;
            }

            /** Reads the lines of a model file with their line numbers, for messages. */
            class Reader
            {
            public:
                Reader(std::string path, const std::string &body) : path_(std::move(path))
                {
                    std::istringstream in(body);
                    std::string line;
                    while (std::getline(in, line))
                    {
                        lines_.push_back(line);
                    }
                }

                [[noreturn]] void fail(const std::string &what) const
                {
                    throw util::Exception("model file '" + path_ + "' line " + std::to_string(next_ + 1), what);
                }

                /** The words of the next line, whose first word must be \p key. */
                std::vector<std::string> expect(const std::string &key)
                {
                    if (next_ >= lines_.size())
                    {
                        fail("missing '" + key + "' (the file is truncated)");
                    }
                    std::istringstream words(lines_[next_]);
                    std::vector<std::string> out;
                    std::string w;
                    while (words >> w)
                    {
                        out.push_back(w);
                    }
                    if (out.empty() || out[0] != key)
                    {
                        fail("expected '" + key + "'");
                    }
                    ++next_;
                    return out;
                }

                bool peek(const std::string &key) const
                {
                    return next_ < lines_.size() && lines_[next_].rfind(key + " ", 0) == 0;
                }

                std::string rawLine()
                {
                    if (next_ >= lines_.size())
                    {
                        fail("missing a parameter value (the file is truncated)");
                    }
                    return lines_[next_++];
                }

                double toNumber(const std::string &text, const std::string &what) const
                {
                    double v = 0.0;
                    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
                    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
                    {
                        fail(what + ": '" + text + "' is not a finite number");
                    }
                    return v;
                }

                unsigned long toCount(const std::string &text, const std::string &what) const
                {
                    unsigned long v = 0;
                    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
                    if (r.ec != std::errc() || r.ptr != text.data() + text.size())
                    {
                        fail(what + ": '" + text + "' is not a non-negative integer");
                    }
                    return v;
                }

                /** \p text as a count in 0..\p max (a larger one would be cut down when narrowed). */
                unsigned int toCount(const std::string &text, const std::string &what, unsigned int max) const
                {
                    const unsigned long v = toCount(text, what);
                    if (v > max)
                    {
                        fail(what + ": " + text + " is out of range; expected at most " + std::to_string(max));
                    }
                    return static_cast<unsigned int>(v);
                }

                /** Whether every line has been read. */
                bool atEnd() const { return next_ >= lines_.size(); }

            private:
                std::string path_;
                std::vector<std::string> lines_;
                std::size_t next_{0};
            };
        }  // namespace

        std::uint64_t fnv1a64(const std::string &bytes)
        {
            std::uint64_t h = 0xcbf29ce484222325ULL;
            for (unsigned char c : bytes)
            {
                h ^= c;
                h *= 0x100000001b3ULL;
            }
            return h;
        }

        void saveNeuralModel(const NeuralEnergyField &field, const std::string &path,
                             const std::map<std::string, std::string> &meta)
        {
            const NetworkArchitecture &arch = field.network().architecture();
            const std::string &robotName = field.robotName();
            if (robotName.empty() || robotName.find_first_of(" \t\r\n") != std::string::npos)
            {
                // The loader reads 'robot <name>' as two words: such a file could not be read back.
                throw util::Exception("model file '" + path + "'",
                                      "robot name '" + robotName + "' is empty or holds blanks; expected one word");
            }
            // Version 1 files have no norm_metric line: a Euclidean model is written as version 1, readable by older
            // builds.
            const unsigned int version = field.midpointMetric() ? 3u : field.euclideanNorm() ? 1u : 2u;
            std::string body = std::string(MODEL_FILE_MAGIC) + " " + std::to_string(version) + "\n";
            body += "robot " + field.robotName() + "\n";
            body += "joints " + std::to_string(arch.joints) + "\n";
            body += "activation " + toString(arch.activation) + "\n";
            body += "features " + toString(arch.features) + "\n";
            body += "hidden";
            for (unsigned int w : arch.hidden)
            {
                body += " " + std::to_string(w);
            }
            body += "\nlower";
            for (Eigen::Index i = 0; i < field.lowerBounds().size(); ++i)
            {
                body += " " + number(field.lowerBounds()[i]);
            }
            body += "\nupper";
            for (Eigen::Index i = 0; i < field.upperBounds().size(); ++i)
            {
                body += " " + number(field.upperBounds()[i]);
            }
            body += "\noutput_scale " + number(field.outputScale()) + "\n";
            if (field.midpointMetric())
            {
                // Version 3: the pair distance |q1 - q2|_{M((q1 + q2) / 2)} of the robot named above.
                body += "pair_distance midpoint-metric\n";
            }
            else if (!field.euclideanNorm())
            {
                // Version 2: the matrix A of the pair distance |q1 - q2|_A, row by row (absent: the identity).
                body += "norm_metric";
                const Eigen::MatrixXd &A = field.normMetric();
                for (Eigen::Index i = 0; i < A.rows(); ++i)
                {
                    for (Eigen::Index j = 0; j < A.cols(); ++j)
                    {
                        body += " " + number(A(i, j));
                    }
                }
                body += "\n";
            }
            for (const auto &[key, value] : meta)
            {
                if (key.find_first_of(" \t\n") != std::string::npos || value.find('\n') != std::string::npos)
                {
                    throw util::Exception("model meta '" + key + "'", "keys may not hold blanks, values no newline");
                }
                body += "meta " + key + " " + value + "\n";
            }
            const Eigen::VectorXd &theta = field.network().parameters();
            body += "parameters " + std::to_string(theta.size()) + "\n";
            for (Eigen::Index i = 0; i < theta.size(); ++i)
            {
                body += number(theta[i]) + "\n";
            }
            body += "checksum " + hex64(fnv1a64(body)) + "\n";
            std::ofstream out(path, std::ios::binary);
            out << body;
            out.close();
            if (!out)
            {
                throw util::Exception("model file '" + path + "'", "cannot be written");
            }
        }

        namespace
        {
            /** The whole content of the model file at \p path. */
            std::string readModelText(const std::string &path)
            {
                util::refuseDirectory(path, "model file '" + path + "'", "a kef neural model file");
                std::ifstream in(path, std::ios::binary);
                if (!in)
                {
                    throw util::Exception("model file '" + path + "'", "cannot be opened");
                }
                std::ostringstream all;
                all << in.rdbuf();
                return all.str();
            }

            /** The format version of the first line, checked to be one this build reads. */
            unsigned long readVersion(Reader &reader, const std::string &text, const std::string &where)
            {
                if (text.rfind(MODEL_FILE_MAGIC, 0) != 0)
                {
                    throw util::Exception(where, "not a kef neural model (expected first line '" +
                                                     std::string(MODEL_FILE_MAGIC) + " <version>')");
                }
                const auto head = reader.expect(MODEL_FILE_MAGIC);
                const unsigned long version = head.size() == 2 ? reader.toCount(head[1], "version") : 0;
                if (version == 0)
                {
                    throw util::Exception(where, "malformed version line");
                }
                if (version > NEURAL_MODEL_FORMAT_VERSION)
                {
                    throw util::Exception(
                        where, "format version " + std::to_string(version) + " is newer than this build reads (" +
                                   std::to_string(NEURAL_MODEL_FORMAT_VERSION) + "); update ompl_kef");
                }
                return version;
            }

            /** The offset of the newline before the checksum line, checked to be the last line and to match the
                bytes before it (checked first, so that a corrupt file is reported as such, not as whatever field
                the corruption happened to hit). */
            std::size_t verifyChecksum(const std::string &text, const std::string &where)
            {
                const std::size_t at = text.rfind("\nchecksum ");
                if (at == std::string::npos)
                {
                    throw util::Exception(where, "no checksum line (the file is truncated)");
                }
                const std::size_t checksumEnd = text.find('\n', at + 1);
                if (checksumEnd != std::string::npos && checksumEnd + 1 != text.size())
                {
                    throw util::Exception(where, "content after the checksum line; expected the checksum line last");
                }
                const std::string stored = text.substr(at + 10, checksumEnd - (at + 10));
                const std::string computed = hex64(fnv1a64(text.substr(0, at + 1)));
                if (stored != computed)
                {
                    throw util::Exception(where, "checksum mismatch (stored " + stored + ", computed " + computed +
                                                     "): the file is corrupt or was edited");
                }
                return at;
            }

            /** What the lines before the parameters say. */
            struct ModelHeader
            {
                std::string robot;
                NetworkArchitecture arch;
                Eigen::VectorXd lower, upper;
                double outputScale{0.0};
                Eigen::MatrixXd normMetric;
                bool midpoint{false};
            };

            /** The robot line (checked against \p expectedRobot unless empty) and the architecture's lines. */
            void readArchitecture(Reader &body, const std::string &expectedRobot, const std::string &where,
                                  ModelHeader &header)
            {
                NetworkArchitecture &arch = header.arch;
                const auto robot = body.expect("robot");
                if (robot.size() != 2)
                {
                    body.fail("expected 'robot <name>'");
                }
                if (!expectedRobot.empty() && robot[1] != expectedRobot)
                {
                    throw util::Exception(
                        where, "is a model of robot '" + robot[1] + "', expected robot '" + expectedRobot + "'");
                }
                const auto joints = body.expect("joints");
                arch.joints = joints.size() == 2 ? body.toCount(joints[1], "joints", MAX_NETWORK_WIDTH) : 0;
                const auto activation = body.expect("activation");
                const auto features = body.expect("features");
                if (activation.size() != 2 || features.size() != 2)
                {
                    body.fail("expected 'activation <name>' and 'features <name>'");
                }
                arch.activation = parseActivation(activation[1]);
                arch.features = parseInputFeatures(features[1]);
                const auto hidden = body.expect("hidden");
                arch.hidden.clear();
                for (std::size_t i = 1; i < hidden.size(); ++i)
                {
                    arch.hidden.push_back(body.toCount(hidden[i], "hidden width", MAX_NETWORK_WIDTH));
                }
                header.robot = robot[1];
            }

            /** The line \p key with one finite number per joint. */
            Eigen::VectorXd readJointVector(Reader &body, const std::string &key, unsigned int joints)
            {
                const auto words = body.expect(key);
                if (words.size() != joints + 1)
                {
                    body.fail("'" + key + "' has " + std::to_string(words.size() - 1) + " values; expected " +
                              std::to_string(joints));
                }
                Eigen::VectorXd v(joints);
                for (unsigned int i = 0; i < joints; ++i)
                {
                    v[i] = body.toNumber(words[i + 1], key);
                }
                return v;
            }

            /** The optional norm_metric line (version 2 on) into header.normMetric. */
            void readNormMetric(Reader &body, unsigned long version, ModelHeader &header)
            {
                const NetworkArchitecture &arch = header.arch;
                Eigen::MatrixXd &normMetric = header.normMetric;
                if (body.peek("norm_metric"))
                {
                    if (version < 2)
                    {
                        body.fail("a norm_metric line in a version " + std::to_string(version) +
                                  " file; expected version 2 or later");
                    }
                    const auto words = body.expect("norm_metric");
                    const std::size_t n = arch.joints;
                    if (words.size() != n * n + 1)
                    {
                        body.fail("'norm_metric' has " + std::to_string(words.size() - 1) + " values; expected " +
                                  std::to_string(n * n));
                    }
                    normMetric.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
                    for (std::size_t k = 0; k < n * n; ++k)
                    {
                        normMetric(static_cast<Eigen::Index>(k / n), static_cast<Eigen::Index>(k % n)) =
                            body.toNumber(words[k + 1], "norm_metric");
                    }
                }
            }

            /** The optional pair_distance line (version 3 on) into header.midpoint. */
            void readPairDistance(Reader &body, unsigned long version, ModelHeader &header)
            {
                if (body.peek("pair_distance"))
                {
                    if (version < 3)
                    {
                        body.fail("a pair_distance line in a version " + std::to_string(version) +
                                  " file; expected version 3 or later");
                    }
                    const auto words = body.expect("pair_distance");
                    if (words.size() != 2 || words[1] != "midpoint-metric" || header.normMetric.size() != 0)
                    {
                        body.fail("expected 'pair_distance midpoint-metric' (and no norm_metric line)");
                    }
                    header.midpoint = true;
                }
            }

            /** The lines of the header, from the robot to the pair distance. */
            ModelHeader readHeader(Reader &body, unsigned long version, const std::string &expectedRobot,
                                   const std::string &where)
            {
                ModelHeader header;
                readArchitecture(body, expectedRobot, where, header);
                header.lower = readJointVector(body, "lower", header.arch.joints);
                header.upper = readJointVector(body, "upper", header.arch.joints);
                const auto scale = body.expect("output_scale");
                if (scale.size() != 2)
                {
                    body.fail("expected 'output_scale <number>'");
                }
                header.outputScale = body.toNumber(scale[1], "output_scale");
                readNormMetric(body, version, header);
                readPairDistance(body, version, header);
                return header;
            }

            /** The meta lines into \p meta. */
            void readMeta(Reader &body, std::map<std::string, std::string> &meta)
            {
                while (body.peek("meta"))
                {
                    const std::string line = body.rawLine();
                    const std::size_t keyEnd = line.find(' ', 5);
                    meta[line.substr(5, keyEnd == std::string::npos ? std::string::npos : keyEnd - 5)] =
                        keyEnd == std::string::npos ? "" : line.substr(keyEnd + 1);
                }
            }

            /** The parameter count and values, set on \p network; they must be the last lines of the body. */
            void readParameters(Reader &body, EikonalNetwork &network)
            {
                const auto count = body.expect("parameters");
                const unsigned long expected = network.parameters().size();
                if (count.size() != 2 || body.toCount(count[1], "parameters") != expected)
                {
                    body.fail("parameter count does not match the architecture (expected " + std::to_string(expected) +
                              ")");
                }
                Eigen::VectorXd theta(static_cast<Eigen::Index>(expected));
                for (unsigned long i = 0; i < expected; ++i)
                {
                    theta[static_cast<Eigen::Index>(i)] = body.toNumber(body.rawLine(), "parameter");
                }
                if (!body.atEnd())
                {
                    body.fail("unexpected line after the " + std::to_string(expected) +
                              " parameters; expected the checksum line");
                }
                network.setParameters(theta);
            }

            /** The robot whose mass matrix a midpoint-metric model of robot \p robot evaluates. */
            robots::RobotModelConstPtr metricRobotFor(const std::string &robot, robots::RobotModelConstPtr metricRobot,
                                                      const MetricRobotResolver &resolveMetricRobot,
                                                      const std::string &where)
            {
                if (metricRobot == nullptr)
                {
                    if (!resolveMetricRobot)
                    {
                        throw util::Exception(where, "uses the mass matrix of robot '" + robot +
                                                         "' (pair_distance midpoint-metric); expected that robot to "
                                                         "be passed in");
                    }
                    metricRobot = resolveMetricRobot(robot);
                }
                if (metricRobot->name() != robot)
                {
                    throw util::Exception(where, "is a model of robot '" + robot +
                                                     "'; the robot passed for its metric is '" + metricRobot->name() +
                                                     "'");
                }
                return metricRobot;
            }

            /** The model of the checksummed \p body text. */
            NeuralModel parseModel(const std::string &path, const std::string &body, unsigned long version,
                                   const std::string &expectedRobot, robots::RobotModelConstPtr metricRobot,
                                   const MetricRobotResolver &resolveMetricRobot, const std::string &where)
            {
                Reader reader(path, body);
                reader.expect(MODEL_FILE_MAGIC);
                ModelHeader header = readHeader(reader, version, expectedRobot, where);
                NeuralModel model;
                readMeta(reader, model.meta);
                EikonalNetwork network(header.arch);
                readParameters(reader, network);
                if (!header.midpoint)
                {
                    model.field = std::make_shared<NeuralEnergyField>(header.robot, header.lower, header.upper,
                                                                      std::move(network), header.outputScale,
                                                                      std::move(header.normMetric));
                    return model;
                }
                metricRobot = metricRobotFor(header.robot, std::move(metricRobot), resolveMetricRobot, where);
                model.field =
                    std::make_shared<NeuralEnergyField>(header.robot, header.lower, header.upper, std::move(network),
                                                        header.outputScale, std::move(metricRobot));
                return model;
            }
        }  // namespace

        NeuralModel loadNeuralModel(const std::string &path, const std::string &expectedRobot,
                                    robots::RobotModelConstPtr metricRobot,
                                    const MetricRobotResolver &resolveMetricRobot)
        {
            const std::string text = readModelText(path);
            Reader reader(path, text);
            const std::string where = "model file '" + path + "'";
            const unsigned long version = readVersion(reader, text, where);
            const std::size_t at = verifyChecksum(text, where);
            // Every error below names the file: those of the parser carry its line; those of the architecture,
            // field and parameter checks (which know nothing of files) get the file's name put in front.
            try
            {
                return parseModel(path, text.substr(0, at + 1), version, expectedRobot, std::move(metricRobot),
                                  resolveMetricRobot, where);
            }
            catch (const util::Exception &e)
            {
                const std::string what = e.what();
                if (what.rfind(where, 0) == 0)
                {
                    throw;
                }
                throw util::Exception(where, what);
            }
        }

    }  // namespace neural
}  // namespace ompl_kef
