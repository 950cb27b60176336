/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_SUITE_RUNNER_H
#define OMPL_KEF_CATALOGUE_SUITE_RUNNER_H

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/robots/MetricLength.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        struct BenchmarkSuite;

        /** \brief A planner configuration of a suite run: planner, objective, heuristic and, on a suite with pose
            goals, the goal choice. */
        struct BenchmarkConfiguration
        {
            /** \brief Planner name (allocatePlanner()). */
            std::string planner;
            /** \brief "energy" or "length". */
            std::string objective;
            /** \brief "admissible" or "field". */
            std::string heuristic;
            /** \brief How the goal configuration of a pose goal is chosen (planners::goalChoiceNames()); empty on
                a suite with goal configurations. */
            std::string goalChoice{};
            /** \brief The name logged: planner_objective_heuristic, and _goalChoice on a suite with pose goals. */
            std::string name() const
            {
                return planner + "_" + objective + "_" + heuristic + (goalChoice.empty() ? "" : "_" + goalChoice);
            }
        };

        /** \brief Options of runBenchmarkSuite(). */
        struct BenchmarkSuiteOptions
        {
            /** \brief Runs per query and configuration. */
            unsigned int runs{1};
            /** \brief Planning time per run (seconds). */
            double time{1.0};
            /** \brief Planners (default: RRTstar, InformedRRTstar, BITstar, ABITstar, AITstar, KEF). */
            std::vector<std::string> planners{"RRTstar", "InformedRRTstar", "BITstar", "ABITstar", "AITstar", "KEF"};
            /** \brief Objectives ("energy", "length"). */
            std::vector<std::string> objectives{"energy", "length"};
            /** \brief Heuristics of the energy objective ("admissible", "field"); the length objective always uses
                its exact |dq| heuristic (logged "admissible"), KEF always its field. */
            std::vector<std::string> heuristics{"admissible", "field"};
            /** \brief On a suite with pose goals: the goal choices (planners::goalChoiceNames()), each one a
                configuration of every planner configuration; other suites only check the names. */
            std::vector<std::string> goalChoices{"first", "nearest", "energy"};
            /** \brief Distinct collision-free IK solutions the goal choices nearest and energy choose among. */
            unsigned int goalCandidates{8};
            /** \brief Use only the first \p maxQueries queries (0: all). */
            unsigned int maxQueries{0};
            /** \brief Fast-marching nodes per joint of 2-D field heuristics and of the KEF planner's field. */
            unsigned int fieldGrid{201};
            /** \brief Nodes per joint of the 2-D reference geodesic (fast marching, obstacle mask, logged per run as
                "reference metric length REAL"; 0: none). Above 3 joints any value > 0 logs instead the locally
                optimal discrete geodesic from the straight line under the suite's validity checker (NaN when the
                straight line is invalid). */
            unsigned int referenceGrid{801};
            /** \brief Neural model file of the field (the field heuristic and the KEF planner's gradient flow),
                used whatever the dimension when given; empty: fast marching up to 3 joints, above that
                models/<robot>.kefnn (util::findDataFile()). Without a model the 7-D field configurations are
                skipped. */
            std::string neuralModel;
            /** \brief Seconds of MetricPathRefiner refinement of every valid solution after its run (0: none);
                logged as "refined metric length REAL", "refined joint length REAL", "refine time REAL" beside the
                planner's own figures, outside the run's time. */
            double refine{0.0};
            /** \brief K: with refine > 0, the refinement after each run refines up to K distinct candidate paths (the
                run's new best solutions, its solution, the straight line when valid, the neural field's repaired flow
                when the suite loads one; planners::CandidateRefinement)
                in the refine budget and logs the best, with "refine candidates INTEGER" and "refine best not final
                BOOLEAN"; 1: the solution alone, as before. */
            unsigned int refineCandidates{1};
            /** \brief State validity checking resolution: motions are checked every this fraction of the
                joint-space (Euclidean) extent (RiemannianStateSpace::validSegmentCount()). */
            double resolution{0.002};
            /** \brief The suite seed that runSeed() mixes with each (query, run index) pair, logged as the
                experiments' seed (0: ompl::RNG::getSeed()). */
            std::uint32_t seed{0};
            /** \brief The shard of the runs to do, 1..shardCount: of the (query, run index) pairs, numbered query by
                query (query * runs + run), those whose number modulo shardCount is shardIndex - 1. Every
                configuration of a pair runs in the pair's shard, with the pair's seed (runSeed()), so that the
                shards' runs together are those of one unsharded run. */
            unsigned int shardIndex{1};
            /** \brief The number of shards (1: all runs). */
            unsigned int shardCount{1};
            /** \brief Called with one progress line (run i of n, elapsed) before every run, and with notes on
                skipped configurations. */
            std::function<void(const std::string &)> progress;
        };

        /** \brief The result of a suite run: one OMPL experiment per query (OMPL's convention, one problem per
            experiment, which Planner Arena selects by name), and all of them merged into one. */
        struct BenchmarkSuiteResult
        {
            /** \brief Every configuration's runs over every query ("query INTEGER" tells them apart). */
            ompl::tools::Benchmark::CompleteExperiment experiment;
            /** \brief One experiment per query that has runs (in this shard), in query order, named
                queryExperimentName(); the same runs as experiment's. */
            std::vector<ompl::tools::Benchmark::CompleteExperiment> queryExperiments;
            /** \brief The configurations run. */
            std::vector<BenchmarkConfiguration> configurations;
            /** \brief Why configurations were skipped (one line each). */
            std::vector<std::string> skipped;
        };

        /** \brief The name of the experiment of query \p query (0-based, as "query INTEGER" and the suite's
            messages number them) of suite \p suite: "SUITE/query_K". */
        std::string queryExperimentName(const std::string &suite, std::size_t query);

        /** \brief The seed of run \p run of query \p query under the suite seed \p suiteSeed
            (BenchmarkSuiteOptions::seed): a mix of the three, never 0, independent of the shard that runs it. */
        std::uint32_t runSeed(std::uint32_t suiteSeed, std::size_t query, unsigned int run);

        /** \brief Throws ompl_kef::util::Exception "shard I/N" unless 1 <= \p index <= \p count. */
        void requireValidShard(unsigned int index, unsigned int count);

        /** \brief The configurations \p options asks for on \p suite (see BenchmarkSuites.h), and in \p skipped why
            the others are left out (the field heuristic and KEF on a robot of more than 3 joints without a neural
            model; AIT* with the field heuristic, see configureForFieldHeuristic()).
            \throws ompl_kef::util::Exception on an unknown planner, objective or heuristic. */
        std::vector<BenchmarkConfiguration> benchmarkConfigurations(const BenchmarkSuite &suite,
                                                                    const BenchmarkSuiteOptions &options,
                                                                    std::vector<std::string> &skipped);

        /** \brief Whether \p suite has a query with a pose goal (BenchmarkQuery::poseGoal). */
        bool hasPoseGoals(const BenchmarkSuite &suite);

        /** \brief The configurations runBenchmarkSuite() runs: benchmarkConfigurations(), and on a suite with
            pose goals each of them once per goal choice of options.goalChoices (goal choice by goal choice).
            \throws ompl_kef::util::Exception on an unknown planner, objective, heuristic or goal choice (naming
            it and the known ones), or no goal choice on a suite with pose goals. */
        std::vector<BenchmarkConfiguration> suiteRunConfigurations(const BenchmarkSuite &suite,
                                                                   const BenchmarkSuiteOptions &options,
                                                                   std::vector<std::string> &skipped);

        /** \brief Runs \p suite with ompl::tools::Benchmark: for every query of the shard (see
            BenchmarkSuiteOptions::shardIndex) one KefSetup (the suite's collision checker, field built once per
            query, field time excluded from the runs), then for every objective/heuristic pair and run index one
            Benchmark of every planner, freshly allocated after ompl::RNG::setSeed(runSeed()), so that a run's
            figures do not depend on the runs before it; the runs of each query form the experiment
            queryExperimentName(), all of them also one experiment named after the suite. Every
            run logs, besides OMPL's own properties: "run INTEGER" (the run index within its query), "run seed
            INTEGER", "best cost REAL" (the objective's cost of the solution, for a planner that logs none, such
            as KEF), "metric length REAL", "joint length REAL" (Euclidean),
            "first solution time REAL", "first solution metric length REAL", "valid BOOLEAN" (the solution path passes
           the validity checks), "exact solution BOOLEAN", "query INTEGER", "straight metric length REAL", "straight
           joint length REAL", "field time REAL", "reference metric length REAL" (2-D: fast marching with the same mask;
           above 3 joints: the discrete geodesic from the straight line under the same checker); its progress rows
           carry "best metric length REAL" (the metric length of the best path found by then) next to the planner's
           "best cost REAL" (for a planner without progress properties, the cost of its solutions by then). A query
           with a pose goal gets, per goal choice of its configurations (suiteRunConfigurations()), a goal
           configuration chosen once by planners::choosePoseGoal() (the suite's validity checker,
           options.goalCandidates, a seed of the suite seed and the query, the same for every goal choice; the energy
           choice under the neural field where there is one, else the straight segment's metric length), outside the
           runs' time, and every planner of that goal choice plans to it as to a goal configuration (straight line,
           reference, fields and trajectory duration are those of the chosen goal); its runs log also "goal choice
           INTEGER" (the index in planners::goalChoiceNames()), "goal choice time REAL", "goal candidates INTEGER",
           "goal pose position error REAL", "goal pose orientation error REAL" (of the solution path's final state; NaN
           without one) and "pose reached BOOLEAN" (a valid exact solution whose final state is within the pose goal's
           tolerances). \throws ompl_kef::util::Exception on unknown planners, objectives, heuristics or goal choices, a
           non-positive time, no runs, or no configuration left. */
        BenchmarkSuiteResult runBenchmarkSuite(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options);

        /** \brief The joint path of an intermediate solution reported to a ProblemDefinition callback: planners
            differ (RRT* leaves out both end points, others report goal first), so it is oriented start -> goal
            and the missing end points are added. */
        robots::JointPath intermediateJointPath(const std::vector<const ompl::base::State *> &states,
                                                const Eigen::VectorXd &start, const Eigen::VectorXd &goal);
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
