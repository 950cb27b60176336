/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/catalogue/PlannerFactory.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/collision/SceneFile.h>
#include <ompl_kef/util/DataFiles.h>
#include <ompl_kef/util/Exception.h>
#include <ompl_kef/util/Random.h>

#include <Eigen/Geometry>
#include <random>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace
        {
            /** The suite's robot, scene and collision checker. */
            BenchmarkSuite loadSuiteProblem(const std::string &name, const std::string &robot, const std::string &scene,
                                            const std::string &description)
            {
                BenchmarkSuite s;
                s.name = name;
                s.description = description;
                s.robotName = robot;
                s.robot = catalogue::loadRobot(robot);
                collision::Scene sc;
                if (!scene.empty())
                {
                    s.sceneFile = util::findDataFile("benchmarks/scenes/" + scene);
                    sc = collision::loadScene(s.sceneFile);
                    collision::checkSceneForRobot(sc, *s.robot);
                }
                s.collision = catalogue::makeCollisionChecker(robot, s.robot, sc);
                return s;
            }

            void requireCollisionFree(const BenchmarkSuite &s)
            {
                auto data = s.collision->createData();
                for (std::size_t i = 0; i < s.queries.size(); ++i)
                {
                    for (const Eigen::VectorXd *q : {&s.queries[i].start, &s.queries[i].goal})
                    {
                        if (q->size() == 0)
                        {
                            continue;  // a pose goal's query: no goal configuration
                        }
                        collision::CollisionReport report;
                        if (s.collision->isColliding(*data, *q, &report))
                        {
                            throw util::Exception("benchmark suite '" + s.name + "'",
                                                  "query " + std::to_string(i) +
                                                      (q == &s.queries[i].start ? " start" : " goal") +
                                                      " is in collision; expected collision-free queries");
                        }
                    }
                }
            }

            /** FRANKA_QUERY_COUNT collision-free pairs, uniform FRANKA_QUERY_MARGIN inside the joint limits.
                mt19937_64's output is fixed by the C++ standard; the uniform map is ours (53 bits), so the pairs
                are the same with every standard library. */
            void addRandomQueries(BenchmarkSuite &s)
            {
                std::mt19937_64 rng(FRANKA_QUERY_SEED);
                auto data = s.collision->createData();
                const Eigen::VectorXd lower = s.robot->lowerBounds().array() + FRANKA_QUERY_MARGIN;
                const Eigen::VectorXd upper = s.robot->upperBounds().array() - FRANKA_QUERY_MARGIN;
                auto sample = [&]()
                {
                    for (int attempt = 0; attempt < 100000; ++attempt)
                    {
                        const Eigen::VectorXd q = util::uniformInBox(rng, lower, upper);
                        if (!s.collision->isColliding(*data, q))
                        {
                            return q;
                        }
                    }
                    throw util::Exception("benchmark suite '" + s.name + "'",
                                          "no collision-free configuration in 100000 samples");
                };
                for (unsigned int i = 0; i < FRANKA_QUERY_COUNT; ++i)
                {
                    BenchmarkQuery query;
                    query.start = sample();
                    query.goal = sample();
                    s.queries.push_back(query);
                }
            }

            /** The franka_tabletop queries between four poses a user would use (hand TCP positions in the base
                frame): ready (0.31, 0, 0.49), hand down; over the table on the left (0.45, 0.35, 0.15), hand down;
                over the box on the right (0.40, -0.45, 0.32), hand down; into the shelf's lower compartment
                (0.73, 0, 0.47), hand pointing forward 16 degrees down. */
            std::vector<BenchmarkQuery> tabletopQueries()
            {
                using V = Eigen::Matrix<double, 7, 1>;
                const V ready = (V() << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
                const V table = (V() << 0.661, 0.317, 0, -2.146, 0, 2.463, 0.785).finished();
                const V box = (V() << -0.844, 0.168, 0, -1.872, 0, 2.041, 0.785).finished();
                const V shelf = (V() << 0, 0.238, 0, -2.016, 0, 3.552, 0.785).finished();
                return {{ready, shelf}, {ready, table}, {ready, box}, {table, shelf}, {box, shelf}, {table, box}};
            }

            /** A pose goal of the Franka's tool frame: position (m) and orientation (w, x, y, z), kef plan's
                tolerances, no free axis. */
            BenchmarkPoseGoal tcpPose(double x, double y, double z, double qw, double qx, double qy, double qz)
            {
                BenchmarkPoseGoal g;
                g.link = "panda_hand_tcp";
                g.pose = robots::makeLinkPose(Eigen::Vector3d(x, y, z), Eigen::Quaterniond(qw, qx, qy, qz),
                                              "franka_pick pose goal");
                return g;
            }

            /** The franka_pick queries: from the franka_tabletop configurations ready, table and box to hand
                poses into the shelf's lower compartment (z 0.31-0.67; the hand pointing forward 16 degrees down,
                as at franka_tabletop's shelf configuration: centre (0.73, 0, 0.47), left and right of it at
                y = +-0.15, lower on the left (0.70, 0.12, 0.40)) and over the table (hand down: in front
                (0.45, 0, 0.12), on the left at franka_tabletop's table pose (0.45, 0.35, 0.15), far left
                (0.30, 0.50, 0.12), between the robot and the box (0.35, -0.20, 0.10)). */
            std::vector<BenchmarkQuery> pickQueries()
            {
                const std::vector<BenchmarkQuery> configurations = tabletopQueries();
                const Eigen::VectorXd &ready = configurations[0].start;
                const Eigen::VectorXd &table = configurations[1].goal;
                const Eigen::VectorXd &box = configurations[2].goal;
                const double fw = 0.0, fx = 0.7967, fy = 0.0, fz = 0.6044;  // forward, 16 degrees down
                const BenchmarkPoseGoal shelf = tcpPose(0.73, 0.0, 0.47, fw, fx, fy, fz);
                const BenchmarkPoseGoal shelfLeft = tcpPose(0.72, 0.15, 0.47, fw, fx, fy, fz);
                const BenchmarkPoseGoal shelfRight = tcpPose(0.72, -0.15, 0.47, fw, fx, fy, fz);
                const BenchmarkPoseGoal shelfLow = tcpPose(0.70, 0.12, 0.40, fw, fx, fy, fz);
                const BenchmarkPoseGoal front = tcpPose(0.45, 0.0, 0.12, 0.0, 1.0, 0.0, 0.0);
                const BenchmarkPoseGoal left = tcpPose(0.45, 0.35, 0.15, 0.0, 0.9458, 0.3247, 0.0);
                const BenchmarkPoseGoal farLeft = tcpPose(0.30, 0.50, 0.12, 0.0, 1.0, 0.0, 0.0);
                const BenchmarkPoseGoal nearBox = tcpPose(0.35, -0.20, 0.10, 0.0, 1.0, 0.0, 0.0);
                const Eigen::VectorXd none;
                return {{ready, none, shelf},  {ready, none, shelfLeft},  {ready, none, front},   {ready, none, left},
                        {table, none, shelf},  {table, none, shelfRight}, {table, none, nearBox}, {box, none, shelf},
                        {box, none, shelfLow}, {box, none, farLeft}};
            }
        }  // namespace

        std::vector<std::string> benchmarkSuiteNames()
        {
            return {"planar2_free", "planar2_obstacles", "planar2_narrow",  "franka_free",
                    "franka_table", "franka_shelf",      "franka_tabletop", "franka_pick"};
        }

        BenchmarkSuite benchmarkSuite(const std::string &name)
        {
            BenchmarkSuite s;
            const BenchmarkQuery paperQuery{Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0)};
            if (name == "planar2_free")
            {
                s = loadSuiteProblem(name, "planar2", "", "planar2, self-collision only, the KEF paper's query");
                s.queries = {paperQuery};
            }
            else if (name == "planar2_obstacles")
            {
                s = loadSuiteProblem(name, "planar2", "planar2_obstacles.yaml",
                                     "planar2 among workspace obstacles across the free geodesic");
                s.queries = {paperQuery};
            }
            else if (name == "planar2_narrow")
            {
                s = loadSuiteProblem(name, "planar2", "planar2_narrow.yaml",
                                     "planar2 through a narrow C-space passage");
                s.queries = {paperQuery};
            }
            else if (name == "franka_free" || name == "franka_table" || name == "franka_shelf")
            {
                const std::string scene = name == "franka_free" ? "" : name + ".yaml";
                s = loadSuiteProblem(name, "franka", scene,
                                     name == "franka_free"    ? "Franka Panda, self-collision only, random queries"
                                     : name == "franka_table" ? "Franka Panda over a table with a box to reach over"
                                                              : "Franka Panda at a shelf with two levels");
                addRandomQueries(s);
            }
            else if (name == "franka_tabletop")
            {
                s = loadSuiteProblem(name, "franka", "franka_tabletop.yaml",
                                     "Franka Panda standing on a table, with a shelf and a box: ready, over the "
                                     "table, over the box, into the shelf");
                s.queries = tabletopQueries();
            }
            else if (name == "franka_pick")
            {
                s = loadSuiteProblem(name, "franka", "franka_tabletop.yaml",
                                     "Franka Panda on the franka_tabletop scene, to hand poses over the table and "
                                     "into the shelf (pose goals of panda_hand_tcp)");
                s.queries = pickQueries();
            }
            else
            {
                throw util::Exception("benchmark suite '" + name + "'",
                                      "is unknown; expected one of: " + joinedNames(benchmarkSuiteNames()));
            }
            requireCollisionFree(s);
            return s;
        }
    }  // namespace catalogue
}  // namespace ompl_kef
