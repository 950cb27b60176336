/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/util/Exception.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <mutex>

namespace ompl_kef
{
    namespace catalogue
    {
        namespace
        {
            /** The robots shipped with ompl_kef. A new robot is one more entry (and its data files). */
            std::vector<ShippedRobot> shippedTable()
            {
                ShippedRobot planar2;
                planar2.name = "planar2";
                planar2.summary = "the KEF paper's 2-link planar arm (2 m links, 1 kg point masses)";
                planar2.neuralModel = "models/planar2.kefnn";
                planar2.toolLink = "link2";
                planar2.build = [] { return paper2LinkArm(); };
                planar2.geometry = [](const robots::RobotModel &model)
                {
                    const auto *arm = dynamic_cast<const robots::PlanarArm *>(&model);
                    if (arm == nullptr)
                    {
                        throw util::Exception("robot 'planar2'",
                                              "expected its PlanarArm model, got robot '" + model.name() + "'");
                    }
                    return collision::planarArmGeometry(*arm);
                };

                ShippedRobot franka;
                franka.name = "franka";
                franka.summary = "Franka Emika Panda, panda_joint1..7, with the Franka Hand (fingers locked at 0 m)";
                franka.urdf = "robots/franka_panda/franka_panda.urdf";
                franka.defaultTip = "panda_link8";
                franka.toolLink = "panda_hand_tcp";
                franka.srdf = "robots/franka_panda/franka_panda.srdf";
                franka.limits = "robots/franka_panda/franka_panda_limits.yaml";
                franka.neuralModel = "models/franka.kefnn";

                ShippedRobot frankaNoHand = franka;
                frankaNoHand.name = "franka_nohand";
                frankaNoHand.summary = "the Panda arm alone, ending at the flange panda_link8";
                frankaNoHand.removedSubtree = "panda_hand";
                frankaNoHand.toolLink = "panda_link8";
                frankaNoHand.neuralModel = "models/franka_nohand.kefnn";
                return {planar2, franka, frankaNoHand};
            }

            struct Catalogue
            {
                std::mutex mutex;
                std::vector<ShippedRobot> robots{shippedTable()};
            };

            Catalogue &catalogue()
            {
                static Catalogue instance;
                return instance;
            }

            void checkNewRobot(const ShippedRobot &robot, const std::vector<ShippedRobot> &robots)
            {
                const std::string where = "robot '" + robot.name + "'";
                const bool wordChars =
                    std::all_of(robot.name.begin(), robot.name.end(),
                                [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
                if (robot.name.empty() || !wordChars)
                {
                    throw util::Exception(where, "invalid name; expected letters, digits and '_'");
                }
                for (const ShippedRobot &r : robots)
                {
                    if (r.name == robot.name)
                    {
                        throw util::Exception(where, "is already in the catalogue; expected a new name");
                    }
                }
                if (robot.urdf.empty() == !robot.build)
                {
                    throw util::Exception(where, "needs either a URDF file or a build function, not both");
                }
                if (robot.build && !robot.geometry)
                {
                    throw util::Exception(where, "is built in code and needs a geometry function");
                }
            }
        }  // namespace

        std::vector<ShippedRobot> shippedRobots()
        {
            Catalogue &c = catalogue();
            const std::lock_guard<std::mutex> lock(c.mutex);
            return c.robots;
        }

        std::optional<ShippedRobot> findShippedRobot(const std::string &name)
        {
            Catalogue &c = catalogue();
            const std::lock_guard<std::mutex> lock(c.mutex);
            for (const ShippedRobot &r : c.robots)
            {
                if (r.name == name)
                {
                    return r;
                }
            }
            return std::nullopt;
        }

        void addShippedRobot(ShippedRobot robot)
        {
            Catalogue &c = catalogue();
            const std::lock_guard<std::mutex> lock(c.mutex);
            checkNewRobot(robot, c.robots);
            c.robots.push_back(std::move(robot));
        }

        std::shared_ptr<const robots::PlanarArm> paper2LinkArm()
        {
            const double pi = boost::math::constants::pi<double>();
            robots::PlanarLink link;
            link.length = 2.0;
            link.mass = 1.0;
            link.com = 2.0;
            link.inertia = 0.0;
            return std::make_shared<robots::PlanarArm>("planar2", std::vector<robots::PlanarLink>{link, link},
                                                       Eigen::Vector2d(-pi, -pi), Eigen::Vector2d(pi, pi));
        }
    }  // namespace catalogue
}  // namespace ompl_kef
