/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#include "RobotOptions.h"

#include <ompl_kef/catalogue/ShippedRobots.h>
#include <ompl_kef/robots/LinkPose.h>
#include <ompl_kef/robots/RobotModel.h>
#include <ompl_kef/util/Exception.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace kef
{
    std::vector<OptionSpec> robotOptionSpecs()
    {
        return {
            {"robot", "NAME|FILE",
             "robot: planar2, franka (Panda arm + Franka Hand, fingers locked at 0 m), franka_nohand (arm only), "
             "or the path of a .urdf file",
             true},
            {"joints", "A,B,...", "planned joints of a URDF robot, in this order (default: the robot's own)"},
            {"tip", "LINK", "plan the joints on the chain from the root to LINK (when --joints is not given)"},
            {"armature", "A[,A2,...]",
             "armature (reflected rotor inertia) added to the diagonal of M: one value for every planned joint "
             "or one per joint (default 0)"},
            {"lock", "J=V[,K=W]", "values of locked (non-planned) joints (default 0, or the limit nearest 0)"},
        };
    }

    ompl_kef::catalogue::RobotLoadOptions robotLoadOptions(const ParsedArgs &args)
    {
        ompl_kef::catalogue::RobotLoadOptions options;
        if (args.has("joints"))
        {
            options.joints = splitCommaList(args.value("joints"), "--joints", "comma-separated names", true);
        }
        if (args.has("tip"))
        {
            if (args.has("joints"))
            {
                throw UsageError("--tip: chooses the planned joints as --joints does; expected one of the two");
            }
            options.tip = args.value("tip");
            if (options.tip.empty())
            {
                throw UsageError("--tip: expected a link name");
            }
        }
        if (args.has("armature"))
        {
            const Eigen::VectorXd a = args.vector("armature");
            options.armature.assign(a.data(), a.data() + a.size());
        }
        if (args.has("lock"))
        {
            for (const std::string &item : splitCommaList(args.value("lock"), "--lock", "comma-separated names"))
            {
                const std::size_t eq = item.find('=');
                if (eq == std::string::npos || eq == 0)
                {
                    throw UsageError("--lock: '" + item + "' is not JOINT=VALUE");
                }
                const std::string joint = item.substr(0, eq);
                if (options.locked.count(joint) != 0)
                {
                    throw UsageError("--lock: joint '" + joint + "' is given twice");
                }
                options.locked[joint] = parseNumber(item.substr(eq + 1), "--lock " + joint);
            }
        }
        return options;
    }

    ompl_kef::robots::RobotModelConstPtr loadRobotFromArgs(const ParsedArgs &args)
    {
        auto robot = ompl_kef::catalogue::loadRobot(args.value("robot"), robotLoadOptions(args));
        // Every command needs a metric: a robot whose planned joints move no mass (a URDF without <inertial>
        // elements) has a singular M, and kef energy printed a metric length of 0, kef refine ratios of NaN.
        // Checked at the joint box's centre (the planners' metric bounds check the whole box).
        const Eigen::VectorXd centre = 0.5 * (robot->lowerBounds() + robot->upperBounds());
        auto data = robot->createData();
        const Eigen::MatrixXd M = ompl_kef::robots::computeMassMatrix(*robot, *data, centre);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(M, Eigen::EigenvaluesOnly);
        const double lo = M.allFinite() ? eigen.eigenvalues().minCoeff() : std::nan("");
        const double hi = M.allFinite() ? eigen.eigenvalues().maxCoeff() : std::nan("");
        if (!(lo > 1e-12 * hi) || !std::isfinite(hi))
        {
            std::ostringstream what;
            what << "its mass matrix at the centre of the joint box has eigenvalues " << lo << " to " << hi
                 << "; expected a positive definite metric (every planned joint moving some mass or inertia)";
            throw ompl_kef::util::Exception("robot '" + robot->name() + "'", what.str());
        }
        return robot;
    }

    int placedLinkFromArgs(const ParsedArgs &args, const ompl_kef::robots::RobotModel &robot,
                           const std::string &linkOption)
    {
        std::string option = "--" + linkOption, name = args.value(linkOption);
        if (!args.has(linkOption))
        {
            option = "--tip";
            name = args.value("tip");
            if (!args.has("tip"))
            {
                const auto shipped = ompl_kef::catalogue::findShippedRobot(args.value("robot"));
                const bool hasTool = shipped && !shipped->toolLink.empty();
                if (!hasTool && robot.linkNames().empty())
                {
                    throw UsageError(option + ": robot '" + robot.name() + "' has no links to place");
                }
                name = hasTool ? shipped->toolLink : robot.linkNames().back();
            }
        }
        try
        {
            return ompl_kef::robots::linkIndexOrThrow(robot, name);
        }
        catch (const ompl_kef::util::Exception &e)
        {
            throw UsageError(option + " '" + name + "': " + e.what());
        }
    }
}  // namespace kef
