/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include <ompl_kef/robots/KinematicTree.h>

#include <algorithm>
#include <cmath>

#include "FclGeometry.h"

namespace ompl_kef
{
    namespace collision
    {
        namespace checker_detail
        {
            namespace
            {
                /** \brief A joint that moves links: the coordinate that drives it, its child link, |multiplier|. */
                struct Driver
                {
                    unsigned int coordinate;
                    int link;
                    double gain;
                    bool prismatic;
                };

                /** \brief Per link, the radius of its geometry about its frame's origin, grown by \p grown. */
                std::vector<double> linkRadii(std::size_t links, const std::vector<PlacedGeometry> &shapes,
                                              double grown)
                {
                    std::vector<double> radius(links, 0.0);
                    for (const PlacedGeometry &g : shapes)
                    {
                        const auto l = static_cast<std::size_t>(g.link);
                        radius[l] = std::max(radius[l], g.boundingRadius + grown);
                    }
                    return radius;
                }

                /** \brief Per link, |o_link - o_parent|, the larger at the two bound vectors (the distance between
                    a link's origin and its parent's does not depend on revolute joints; prismatic ones are at
                    their extremes there). */
                std::vector<double> linkHops(const robots::RobotModel &model)
                {
                    const std::size_t links = model.linkNames().size();
                    std::vector<double> hop(links, 0.0);
                    if (links == 0)
                    {
                        return hop;
                    }
                    auto data = model.createData();
                    for (const Eigen::VectorXd &q : {model.lowerBounds(), model.upperBounds()})
                    {
                        const auto &frames = robots::computeLinkFrames(model, *data, q);
                        for (std::size_t l = 0; l < links; ++l)
                        {
                            const int p = model.linkParents()[l];
                            if (p >= 0)
                            {
                                const double d =
                                    (frames[l].translation() - frames[static_cast<std::size_t>(p)].translation())
                                        .norm();
                                hop[l] = std::max(hop[l], d);
                            }
                        }
                    }
                    return hop;
                }

                /** \brief The joints that move links: a KinematicTree lists its moving bodies (planned and mimic
                    joints, with their type and multiplier); any other model is taken as one revolute joint per
                    coordinate, moving jointLinks()[k]. */
                std::vector<Driver> jointDrivers(const robots::RobotModel &model)
                {
                    std::vector<Driver> drivers;
                    const int links = static_cast<int>(model.linkNames().size());
                    const auto *tree = dynamic_cast<const robots::KinematicTree *>(&model);
                    if (tree == nullptr)
                    {
                        for (unsigned int k = 0; k < model.dimension() && !model.jointLinks().empty(); ++k)
                        {
                            drivers.push_back(Driver{k, model.jointLinks()[k], 1.0, false});
                        }
                        return drivers;
                    }
                    const std::vector<robots::TreeLink> &treeLinks = tree->links();
                    for (std::size_t b = 0; b < tree->bodies().size(); ++b)
                    {
                        const robots::TreeBody &body = tree->bodies()[b];
                        // The body's child link: the one of its links whose parent link is on another body.
                        for (int l = 0; body.coordinate >= 0 && l < links; ++l)
                        {
                            const int p = model.linkParents()[static_cast<std::size_t>(l)];
                            if (treeLinks[static_cast<std::size_t>(l)].body == static_cast<int>(b) &&
                                (p < 0 || treeLinks[static_cast<std::size_t>(p)].body != static_cast<int>(b)))
                            {
                                drivers.push_back(Driver{static_cast<unsigned int>(body.coordinate), l,
                                                         std::abs(body.multiplier), body.prismatic});
                                break;
                            }
                        }
                    }
                    return drivers;
                }
            }  // namespace

            Eigen::VectorXd jointReach(const robots::RobotModel &model, const std::vector<PlacedGeometry> &shapes,
                                       double grown)
            {
                const std::size_t links = model.linkNames().size();
                const std::vector<double> radius = linkRadii(links, shapes, grown);
                const std::vector<double> hop = linkHops(model);
                const std::vector<Driver> drivers = jointDrivers(model);
                Eigen::VectorXd reach = Eigen::VectorXd::Zero(model.dimension());
                Eigen::VectorXd along(model.dimension());  // per coordinate, the bound for one link
                for (std::size_t l = 0; l < links; ++l)
                {
                    along.setZero();
                    for (const Driver &j : drivers)
                    {
                        // The chain from link l up to the joint's child link, if the joint moves l at all.
                        double path = 0.0;
                        int at = static_cast<int>(l);
                        while (at >= 0 && at != j.link)
                        {
                            path += hop[static_cast<std::size_t>(at)];
                            at = model.linkParents()[static_cast<std::size_t>(at)];
                        }
                        if (at == j.link)
                        {
                            along[j.coordinate] += j.gain * (j.prismatic ? 1.0 : path + radius[l]);
                        }
                    }
                    reach = reach.cwiseMax(along);
                }
                return reach;
            }
        }  // namespace checker_detail
    }      // namespace collision
}  // namespace ompl_kef
