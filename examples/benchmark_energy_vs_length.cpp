/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

// An ompl::tools::Benchmark of OMPL's BIT* on the kinetic-energy objective against BIT* on the joint-space length
// objective, on query 2 of the franka_table suite (the Franka Panda over a table with a box), every run
// logging the path's "metric length REAL" (planners::addMetricLengthProperties()). Writes
// benchmark_energy_vs_length.log (OMPL's format) into the working directory; `ompl_benchmark_statistics
// benchmark_energy_vs_length.log -d benchmark_energy_vs_length.db` turns it into Planner Arena's database
// (benchmark_database.py does, as this example's second test).
//   benchmark_energy_vs_length [RUNS [SECONDS]]   (defaults: 3 runs of 0.5 s per planner)
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/collision/CollisionValidityChecker.h>
#include <ompl_kef/planners/BenchmarkProperties.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace
{
    /** Benchmarks OMPL's BIT* under the energy and under the length objective on the query of \p ks, \p runs runs of
        \p seconds each, as the experiment \p name; writes benchmark_energy_vs_length.log and returns the data. */
    ompl::tools::Benchmark::CompleteExperiment benchmarkObjectives(ompl_kef::catalogue::KefSetup &ks,
                                                                   const std::string &name, unsigned int runs,
                                                                   double seconds)
    {
        // [snippet:benchmark]
        // One experiment (one query), two planner configurations: OMPL's BIT* under each objective.
        const auto si = ks.getSpaceInformation();
        const std::map<std::string, ompl::base::OptimizationObjectivePtr> objectives = {
            {"BITstar_energy", ompl_kef::catalogue::allocateObjective("energy", si)},
            {"BITstar_length", ompl_kef::catalogue::allocateObjective("length", si)}};
        ks.setOptimizationObjective(objectives.at("BITstar_energy"));
        ompl::tools::Benchmark benchmark(ks, name);
        for (const auto &[plannerName, objective] : objectives)
        {
            // OMPL's BIT*, less two progress properties that race with the benchmark's thread in OMPL 1.5.2.
            auto planner = ompl_kef::catalogue::allocatePlanner("BITstar", si);
            planner->setName(plannerName);  // logged as geometric_BITstar_energy, geometric_BITstar_length
            benchmark.addPlanner(planner);
        }
        // The objective belongs to the problem, which the planners share: each planner's own is set before its
        // runs, and the planner set up again (BIT* reads the objective in setup()).
        benchmark.setPlannerSwitchEvent(
            [&](const ompl::base::PlannerPtr &planner)
            {
                ks.setOptimizationObjective(objectives.at(planner->getName()));
                planner->clear();
                planner->setup();
            });
        ompl_kef::planners::addMetricLengthProperties(benchmark, ks.robot());

        ompl::tools::Benchmark::Request request(seconds, 4096.0, runs);
        request.displayProgress = false;
        request.saveConsoleOutput = false;
        // Simplify off: under OMPL's default (on) the post-run event sees only OMPL's simplified path, not the
        // planner's.
        request.simplify = false;
        benchmark.benchmark(request);
        benchmark.saveResultsToFile("benchmark_energy_vs_length.log");
        // [/snippet]
        return benchmark.getRecordedExperimentData();
    }

    /** Prints the runs of each planner; returns whether there are \p planners planners, each with \p runs runs and a
        metric length logged in one of them at least. */
    bool reportRuns(const ompl::tools::Benchmark::CompleteExperiment &experiment, std::size_t planners,
                    unsigned int runs)
    {
        bool complete = experiment.planners.size() == planners;
        for (const auto &planner : experiment.planners)
        {
            unsigned int measured = 0;
            for (const auto &run : planner.runs)
            {
                measured += run.count("metric length REAL") != 0 ? 1 : 0;
            }
            std::printf("%s: %zu runs, %u with a metric length\n", planner.name.c_str(), planner.runs.size(), measured);
            complete = complete && planner.runs.size() == runs && measured > 0;
        }
        return complete;
    }
}  // namespace

int main(int argc, char **argv)
{
    const unsigned int runs = argc > 1 ? static_cast<unsigned int>(std::atoi(argv[1])) : 3;
    const double seconds = argc > 2 ? std::atof(argv[2]) : 0.5;
    if (runs == 0 || !(seconds > 0.0))
    {
        std::fprintf(stderr, "usage: %s [RUNS [SECONDS]]: RUNS >= 1, SECONDS > 0\n", argv[0]);
        return 2;
    }
    const ompl_kef::catalogue::BenchmarkSuite suite = ompl_kef::catalogue::benchmarkSuite("franka_table");
    ompl_kef::catalogue::KefSetup ks(suite.robot);
    ks.setStateValidityChecker(
        std::make_shared<ompl_kef::collision::CollisionValidityChecker>(ks.getSpaceInformation(), suite.collision));
    const unsigned int query = 2;  // one where the two objectives lead to different paths (not to the same line)
    ks.setStartAndGoal(suite.queries[query].start, suite.queries[query].goal);
    const auto experiment = benchmarkObjectives(ks, suite.name + "/query_" + std::to_string(query), runs, seconds);
    std::printf("wrote benchmark_energy_vs_length.log\n");
    return reportRuns(experiment, 2, runs) ? 0 : 1;
}
