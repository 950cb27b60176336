/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/NeuralModels.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <filesystem>

#include "SuiteFieldModel.h"

namespace ompl_kef
{
    namespace catalogue
    {
        namespace suite_detail
        {
            /** Whether \p suite's field is a neural model: one is given, or the robot has more than 3 joints. */
            bool usesNeuralField(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options)
            {
                return !options.neuralModel.empty() || suite.robot->dimension() > 3;
            }

            /** The neural model file of \p suite's field heuristic, empty when there is none. */
            std::string neuralModelPath(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options)
            {
                if (!options.neuralModel.empty())
                {
                    return std::filesystem::exists(options.neuralModel) ? options.neuralModel : std::string();
                }
                try
                {
                    return catalogueDataFile(shippedNeuralModelFile(suite.robotName));
                }
                catch (const util::Exception &)
                {
                    return "";
                }
            }
        }  // namespace suite_detail

        namespace
        {
            using suite_detail::neuralModelPath;
            using suite_detail::usesNeuralField;

            bool contains(const std::vector<std::string> &v, const std::string &x)
            {
                return std::find(v.begin(), v.end(), x) != v.end();
            }

            /** The model file the note on a missing neural model names: the one given, else the shipped one. */
            std::string missingModelName(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options)
            {
                return options.neuralModel.empty() ? shippedNeuralModelFile(suite.robotName) : options.neuralModel;
            }

            /** Throws ompl_kef::util::Exception on the first planner, objective or heuristic of \p options that
                is unknown. */
            void requireKnownNames(const BenchmarkSuiteOptions &options)
            {
                const std::vector<std::string> known = plannerNames();
                for (const std::string &p : options.planners)
                {
                    if (!contains(known, p))
                    {
                        throw util::Exception("planner '" + p + "'",
                                              "is unknown; expected one of: " + joinedNames(known));
                    }
                }
                for (const std::string &o : options.objectives)
                {
                    if (!contains(objectiveNames(), o))
                    {
                        throw util::Exception("objective '" + o + "'",
                                              "is unknown; expected one of: " + joinedNames(objectiveNames()));
                    }
                }
                for (const std::string &h : options.heuristics)
                {
                    if (h != "admissible" && h != "field")
                    {
                        throw util::Exception("heuristic '" + h + "'", "is unknown; expected admissible or field");
                    }
                }
            }

            /** KEF's one configuration (the energy objective, its field) in \p configs, or in \p skipped why it
                has none; \p fieldAvailable: whether the suite has a field (fast marching or a neural model). */
            void addKefConfiguration(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options,
                                     bool fieldAvailable, std::vector<BenchmarkConfiguration> &configs,
                                     std::vector<std::string> &skipped)
            {
                if (!contains(options.objectives, "energy"))
                {
                    skipped.push_back("KEF: runs on the energy objective only, which is not selected");
                }
                else if (!fieldAvailable)
                {
                    skipped.push_back("KEF on " + suite.robotName + ": no neural model (" +
                                      missingModelName(suite, options) + " not found) and no fast marching in " +
                                      std::to_string(suite.robot->dimension()) + "-D");
                }
                else
                {
                    configs.push_back({"KEF", "energy", "field"});
                }
            }

            /** The configurations of the OMPL planner \p planner in \p configs (every objective; the length
                objective with its admissible heuristic only, a stock-OMPL objective with heuristic "none" only: it
                keeps OMPL's own heuristics), and in \p skipped why field heuristics are left out (each note once). */
            void addPlannerConfigurations(const std::string &planner, const BenchmarkSuite &suite,
                                          const BenchmarkSuiteOptions &options, bool fieldAvailable,
                                          std::vector<BenchmarkConfiguration> &configs,
                                          std::vector<std::string> &skipped)
            {
                for (const std::string &o : options.objectives)
                {
                    if (o == "length" || isStockObjective(o))
                    {
                        configs.push_back({planner, o, o == "length" ? "admissible" : "none"});
                        continue;
                    }
                    for (const std::string &h : options.heuristics)
                    {
                        if (h == "field" && !fieldAvailable)
                        {
                            const std::string note = "heuristic field on " + suite.robotName + ": no neural model (" +
                                                     missingModelName(suite, options) + " not found)";
                            if (!contains(skipped, note))
                            {
                                skipped.push_back(note);
                            }
                            continue;
                        }
                        if (h == "field" && !acceptsFieldHeuristic(planner))
                        {
                            skipped.push_back(planner +
                                              " with the field heuristic: not supported (AIT* needs an edge "
                                              "heuristic that never exceeds the edge's cost; OMPL 1.5.2 aborts "
                                              "otherwise)");
                            continue;
                        }
                        configs.push_back({planner, o, h});
                    }
                }
            }
        }  // namespace

        std::vector<BenchmarkConfiguration> benchmarkConfigurations(const BenchmarkSuite &suite,
                                                                    const BenchmarkSuiteOptions &options,
                                                                    std::vector<std::string> &skipped)
        {
            requireKnownNames(options);
            // The field: a neural model when one is given or the robot has more than 3 joints, else fast marching.
            const bool useNeural = usesNeuralField(suite, options);
            const bool fieldAvailable = !useNeural || !neuralModelPath(suite, options).empty();
            std::vector<BenchmarkConfiguration> configs;
            for (const std::string &p : options.planners)
            {
                if (p == "KEF")
                {
                    addKefConfiguration(suite, options, fieldAvailable, configs, skipped);
                }
                else
                {
                    addPlannerConfigurations(p, suite, options, fieldAvailable, configs, skipped);
                }
            }
            return configs;
        }
    }  // namespace catalogue
}  // namespace ompl_kef
