/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_CATALOGUE_BENCHMARK_SUITES_H
#define OMPL_KEF_CATALOGUE_BENCHMARK_SUITES_H

// The named suites; the runner (SuiteRunner.h) and the log writer (BenchmarkLog.h) come with them.
#include <ompl_kef/catalogue/BenchmarkLog.h>
#include <ompl_kef/catalogue/SuiteRunner.h>
#include <ompl_kef/collision/CollisionChecker.h>
#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/robots/PoseError.h>
#include <ompl_kef/robots/RobotModel.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ompl_kef
{
    namespace catalogue
    {
        /** \brief Where a link must be at the end of a query with a pose goal, and when it is there. */
        struct BenchmarkPoseGoal
        {
            /** \brief The link's name (the Franka's "panda_hand_tcp"). */
            std::string link;
            /** \brief Its world pose. */
            robots::LinkPose pose;
            /** \brief Largest position error (m) of a configuration that reaches the pose (kef plan's default). */
            double positionTolerance{1e-4};
            /** \brief Largest orientation error (rad, with the free axis) of one (kef plan's default). */
            double orientationTolerance{1e-3};
            /** \brief Rotation about this axis of the link frame is free (NONE: the full pose counts). */
            robots::FreeAxis freeAxis{robots::FreeAxis::NONE};
        };

        /** \brief One fixed query of a benchmark suite: from a start configuration to a goal configuration, or
            to a pose goal (then goal is empty, and the suite run chooses a goal configuration per goal choice). */
        struct BenchmarkQuery
        {
            /** \brief Start configuration. */
            Eigen::VectorXd start;
            /** \brief Goal configuration (empty with a pose goal). */
            Eigen::VectorXd goal;
            /** \brief The pose goal, when the query has one instead of a goal configuration. */
            std::optional<BenchmarkPoseGoal> poseGoal{};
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
            franka_table, franka_shelf, franka_tabletop, franka_pick. */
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
            seed (a portable generator, the same pairs on every machine), rejecting configurations in collision;
            franka_pick has pose goals of the Franka's panda_hand_tcp (kef plan's tolerances) from the
            franka_tabletop scene's ready, table and box configurations to poses over the table and into the shelf.
            \throws ompl_kef::util::Exception naming \p name and the known suites when it is unknown, or from the
            robot and scene loaders. */
        BenchmarkSuite benchmarkSuite(const std::string &name);
    }  // namespace catalogue
}  // namespace ompl_kef

#endif
