/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// The merge of the experiments of the shards of one suite run into those of one unsharded run.

#include <ompl_kef/catalogue/BenchmarkLog.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace
        {
            using Experiment = ompl::tools::Benchmark::CompleteExperiment;
            using Planner = ompl::tools::Benchmark::PlannerExperiment;

            /** The query number of "SUITE/query_K", or the largest number for another name (sorted last). */
            unsigned long queryNumber(const std::string &name)
            {
                const std::size_t at = name.rfind("/query_");
                if (at == std::string::npos)
                {
                    return ~0ul;
                }
                return std::strtoul(name.c_str() + at + 7, nullptr, 10);
            }

            /** The property \p name of \p properties as a count (a whole number >= 0), or -1 when it is absent or
                not one. */
            long countProperty(const std::map<std::string, std::string> &properties, const std::string &name)
            {
                const auto it = properties.find(name);
                if (it == properties.end())
                {
                    return -1;
                }
                char *end = nullptr;
                const long value = std::strtol(it->second.c_str(), &end, 10);
                return end == it->second.c_str() || *end != '\0' || value < 0 ? -1 : value;
            }

            /** "run INTEGER" of \p run. \throws util::Exception naming \p where without one. */
            long runIndex(const ompl::tools::Benchmark::RunProperties &run, const std::string &where)
            {
                const long index = countProperty(run, "run INTEGER");
                if (index < 0)
                {
                    throw util::Exception(where,
                                          "has a run without a 'run INTEGER' index; expected the log of a "
                                          "`kef bench` suite run");
                }
                return index;
            }

            /** Throws unless \p e is of the same suite, seed, time limit and planners as \p first. */
            void requireSameRun(const Experiment &first, const std::string &firstSource, const Experiment &e,
                                const std::string &source)
            {
                const auto differ = [&](const std::string &what)
                {
                    throw util::Exception("benchmark logs " + firstSource + " and " + source,
                                          "are of different " + what + "; expected the shards of one suite run");
                };
                if (experimentSuite(first.name) != experimentSuite(e.name))
                {
                    differ("suites ('" + experimentSuite(first.name) + "' and '" + experimentSuite(e.name) + "')");
                }
                if (first.seed != e.seed)
                {
                    differ("seeds (" + std::to_string(first.seed) + " and " + std::to_string(e.seed) + ")");
                }
                if (first.maxTime != e.maxTime)
                {
                    differ("time limits");
                }
                auto a = first.parameters, b = e.parameters;  // runs per query, field grid, ...; not the query
                a.erase("query INTEGER");
                b.erase("query INTEGER");
                if (a != b)
                {
                    differ("suite options (experiment properties)");
                }
                std::vector<std::string> firstPlanners, planners;
                for (const Planner &p : first.planners)
                {
                    firstPlanners.push_back(p.name);
                }
                for (const Planner &p : e.planners)
                {
                    planners.push_back(p.name);
                }
                if (firstPlanners != planners)
                {
                    differ("planner configurations");
                }
            }

            /** Appends the runs of \p from to \p into, refusing a run index that \p into has already. */
            void appendRuns(Planner &into, const Planner &from, std::map<long, std::string> &seen,
                            const std::string &source, const std::string &experiment)
            {
                for (std::size_t r = 0; r < from.runs.size(); ++r)
                {
                    const long index = runIndex(from.runs[r], source);
                    const auto it = seen.find(index);
                    if (it != seen.end())
                    {
                        throw util::Exception(
                            "run " + std::to_string(index) + " of " + from.name + " in " + experiment,
                            "is in both " + it->second + " and " + source + "; expected each shard's log once");
                    }
                    seen[index] = source;
                    into.runs.push_back(from.runs[r]);
                    if (r < from.runsProgressData.size())
                    {
                        into.runsProgressData.push_back(from.runsProgressData[r]);
                    }
                }
                if (into.progressPropertyNames.empty())
                {
                    into.progressPropertyNames = from.progressPropertyNames;
                }
            }

            /** Sorts the runs of \p p (and their progress, when every run has some) by their run index. */
            void sortRuns(Planner &p)
            {
                std::vector<std::size_t> order(p.runs.size());
                std::iota(order.begin(), order.end(), 0);
                std::sort(order.begin(), order.end(),
                          [&p](std::size_t a, std::size_t b)
                          { return runIndex(p.runs[a], p.name) < runIndex(p.runs[b], p.name); });
                const bool progress = p.runsProgressData.size() == p.runs.size();
                Planner sorted = p;
                for (std::size_t i = 0; i < order.size(); ++i)
                {
                    sorted.runs[i] = p.runs[order[i]];
                    if (progress)
                    {
                        sorted.runsProgressData[i] = p.runsProgressData[order[i]];
                    }
                }
                p = sorted;
            }

            /** Adds the experiment \p e (of \p source) to \p merged, an experiment of the same name. */
            void mergeInto(Experiment &merged, std::vector<std::map<long, std::string>> &seen, const Experiment &e,
                           const std::string &source)
            {
                merged.runCount += e.runCount;
                merged.totalDuration += e.totalDuration;
                merged.startTime = std::min(merged.startTime, e.startTime);
                for (std::size_t i = 0; i < e.planners.size(); ++i)
                {
                    appendRuns(merged.planners[i], e.planners[i], seen[i], source, merged.name);
                }
            }
        }  // namespace

        std::string experimentSuite(const std::string &experimentName)
        {
            return experimentName.substr(0, experimentName.find('/'));
        }

        std::vector<ompl::tools::Benchmark::CompleteExperiment> mergeShardExperiments(
            const std::vector<ompl::tools::Benchmark::CompleteExperiment> &experiments,
            const std::vector<std::string> &sources)
        {
            if (experiments.empty() || experiments.size() != sources.size())
            {
                throw util::Exception("benchmark log merge", "expected at least one log, and a name for each");
            }
            std::map<std::string, Experiment> merged;
            std::map<std::string, std::vector<std::map<long, std::string>>> seen;
            for (std::size_t i = 0; i < experiments.size(); ++i)
            {
                const Experiment &e = experiments[i];
                requireSameRun(experiments.front(), sources.front(), e, sources[i]);
                auto it = merged.find(e.name);
                if (it == merged.end())
                {
                    Experiment empty = e;
                    empty.runCount = 0;
                    empty.totalDuration = 0.0;
                    for (Planner &p : empty.planners)
                    {
                        p.runs.clear();
                        p.runsProgressData.clear();
                        p.progressPropertyNames.clear();
                    }
                    it = merged.emplace(e.name, empty).first;
                    seen[e.name].resize(e.planners.size());
                }
                mergeInto(it->second, seen[e.name], e, sources[i]);
            }
            std::vector<Experiment> result;
            for (auto &kv : merged)
            {
                for (Planner &p : kv.second.planners)
                {
                    sortRuns(p);
                }
                result.push_back(kv.second);
            }
            std::stable_sort(result.begin(), result.end(),
                             [](const Experiment &a, const Experiment &b)
                             { return queryNumber(a.name) < queryNumber(b.name); });
            return result;
        }

        namespace
        {
            /** The first run index of 0 .. \p runs - 1 that \p p lacks, or -1. */
            long firstMissingRun(const Planner &p, long runs)
            {
                std::set<long> have;
                for (const auto &run : p.runs)
                {
                    have.insert(runIndex(run, p.name));
                }
                long k = 0;
                while (k < runs && have.count(k) > 0)
                {
                    ++k;
                }
                return k < runs ? k : -1;
            }
        }  // namespace

        std::string missingShardRuns(const std::vector<Experiment> &merged)
        {
            if (merged.empty())
            {
                return "no experiment";
            }
            const std::string suite = experimentSuite(merged.front().name);
            const long queries = countProperty(merged.front().parameters, "queries INTEGER");
            std::set<unsigned long> present;
            for (const Experiment &e : merged)
            {
                present.insert(queryNumber(e.name));
            }
            unsigned long q = 0;
            while (static_cast<long>(q) < queries && present.count(q) > 0)
            {
                ++q;
            }
            if (static_cast<long>(q) < queries)
            {
                return suite + "/query_" + std::to_string(q) + " of the " + std::to_string(queries) +
                       " queries has no experiment";
            }
            const long runs = countProperty(merged.front().parameters, "runs per query INTEGER");
            for (const Experiment &e : merged)
            {
                for (const Planner &p : e.planners)
                {
                    const long missing = runs > 0 ? firstMissingRun(p, runs) : -1;
                    if (missing >= 0)
                    {
                        return e.name + " has " + std::to_string(p.runs.size()) + " of the " + std::to_string(runs) +
                               " runs per query of " + p.name + " (run " + std::to_string(missing) + " missing)";
                    }
                }
            }
            return "";
        }
    }  // namespace catalogue
}  // namespace ompl_kef
