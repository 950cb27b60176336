/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_BENCHMARK_SUITES_H
#define OMPL_KEF_CATALOGUE_BENCHMARK_SUITES_H

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_kef/collision/CollisionChecker.h>
#include <ompl_kef/robots/MetricLength.h>
#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief One fixed start-goal query of a benchmark suite. */
        struct BenchmarkQuery
        {
            /** \brief Start configuration. */
            Eigen::VectorXd start;
            /** \brief Goal configuration. */
            Eigen::VectorXd goal;
        };

        /** \brief A benchmark problem (the KinematicChain.h pattern of OMPL's demos, shared by `kef bench` and
            the benchmark mains): a robot, its scene, and fixed start-goal queries, every one collision-free. */
        struct BenchmarkSuite
        {
            /** \brief Suite name, e.g. "franka_table". */
            std::string name;
            /** \brief One line saying what the suite is. */
            std::string description;
            /** \brief The robot (catalogue::loadRobot()). */
            robots::RobotModelConstPtr robot;
            /** \brief The robot's loadRobot() name ("planar2", "franka"). */
            std::string robotName;
            /** \brief The scene file (an absolute path), empty for self-collision only. */
            std::string sceneFile;
            /** \brief Robot geometry, allowed collisions and scene. */
            std::shared_ptr<const collision::CollisionChecker> collision;
            /** \brief The fixed queries. */
            std::vector<BenchmarkQuery> queries;
        };

        /** \brief The suites benchmarkSuite() knows: planar2_free, planar2_obstacles, planar2_narrow, franka_free,
            franka_table, franka_shelf. */
        std::vector<std::string> benchmarkSuiteNames();

        /** \brief The seed of the random Franka queries (fixed, so that every run benchmarks the same pairs). */
        constexpr std::uint64_t FRANKA_QUERY_SEED = 20240801;

        /** \brief The number of random Franka queries per suite. */
        constexpr unsigned int FRANKA_QUERY_COUNT = 20;

        /** \brief The margin (rad) inside every joint limit of the random Franka queries. */
        constexpr double FRANKA_QUERY_MARGIN = 0.2;

        /** \brief Loads suite \p name: its robot, scene (benchmarks/scenes/, found by util::findDataFile()) and
            queries. planar2 suites use the KEF paper's query (-0.5, -0.8) -> (2.5, 2.0); Franka suites use
            FRANKA_QUERY_COUNT pairs drawn uniformly FRANKA_QUERY_MARGIN inside the joint limits from a fixed
            seed (a portable generator, the same pairs on every machine), rejecting configurations in collision.
            \throws ompl_kef::util::Exception naming \p name and the known suites when it is unknown, or from the
            robot and scene loaders. */
        BenchmarkSuite benchmarkSuite(const std::string &name);

        /** \brief A planner configuration of a suite run: planner, objective and heuristic. */
        struct BenchmarkConfiguration
        {
            /** \brief Planner name (allocatePlanner()). */
            std::string planner;
            /** \brief "energy" or "length". */
            std::string objective;
            /** \brief "admissible" or "field". */
            std::string heuristic;
            /** \brief The name logged: planner_objective_heuristic. */
            std::string name() const { return planner + "_" + objective + "_" + heuristic; }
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
            /** \brief State validity checking resolution: motions are checked every this fraction of the
                joint-space (Euclidean) extent (RiemannianStateSpace::validSegmentCount()). */
            double resolution{0.002};
            /** \brief Called with one progress line (run i of n, elapsed) before every run, and with notes on
                skipped configurations. */
            std::function<void(const std::string &)> progress;
        };

        /** \brief The merged result of a suite run, as one OMPL experiment. */
        struct BenchmarkSuiteResult
        {
            /** \brief Every configuration's runs over every query ("query INTEGER" tells them apart). */
            ompl::tools::Benchmark::CompleteExperiment experiment;
            /** \brief The configurations run. */
            std::vector<BenchmarkConfiguration> configurations;
            /** \brief Why configurations were skipped (one line each). */
            std::vector<std::string> skipped;
        };

        /** \brief The configurations \p options asks for on \p suite, and in \p skipped why the others are left
            out (the field heuristic and KEF on a robot of more than 3 joints without a neural model; AIT* with the
            field heuristic, see configureForFieldHeuristic()).
            \throws ompl_kef::util::Exception on an unknown planner, objective or heuristic. */
        std::vector<BenchmarkConfiguration> benchmarkConfigurations(const BenchmarkSuite &suite,
                                                                    const BenchmarkSuiteOptions &options,
                                                                    std::vector<std::string> &skipped);

        /** \brief Runs \p suite with ompl::tools::Benchmark: for every query and objective/heuristic pair one
            KefSetup (the suite's collision checker, field built once per query, field time excluded from the
            runs), \p options.runs runs of each planner, merged into one experiment named after the suite. Every
            run logs, besides OMPL's own properties: "metric length REAL", "joint length REAL" (Euclidean),
            "first solution time REAL", "first solution metric length REAL", "valid BOOLEAN" (the solution path passes
           the validity checks), "exact solution BOOLEAN", "query INTEGER", "straight metric length REAL", "straight
           joint length REAL", "field time REAL", "reference metric length REAL" (2-D: fast marching with the same mask;
           above 3 joints: the discrete geodesic from the straight line under the same checker); its progress rows
           carry "best metric length REAL" (the metric length of the best path found by then) next to the planner's
           "best cost REAL". \throws ompl_kef::util::Exception on unknown planners, objectives or heuristics, a
           non-positive time, no runs, or no configuration left. */
        BenchmarkSuiteResult runBenchmarkSuite(const BenchmarkSuite &suite, const BenchmarkSuiteOptions &options);

        /** \brief Writes \p result as an OMPL benchmark log (the format ompl_benchmark_statistics reads).
            \throws ompl_kef::util::Exception when \p filename cannot be written. */
        void writeBenchmarkLog(const BenchmarkSuiteResult &result, const std::string &filename);

        /** \brief The joint path of an intermediate solution reported to a ProblemDefinition callback: planners
            differ (RRT* leaves out both end points, others report goal first), so it is oriented start -> goal
            and the missing end points are added. */
        robots::JointPath intermediateJointPath(const std::vector<const ompl::base::State *> &states,
                                                const Eigen::VectorXd &start, const Eigen::VectorXd &goal);
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
