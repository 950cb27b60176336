/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

#ifndef OMPL_KEF_BENCHMARKS_PLANAR_PROBLEMS_H
#define OMPL_KEF_BENCHMARKS_PLANAR_PROBLEMS_H

// The planar2 problems of issue 4, shared by the planner benchmarks (the KinematicChain.h pattern).

#include <ompl/util/RandomNumbers.h>
#include <ompl_kef/catalogue/KefSetup.h>
#include <ompl_kef/catalogue/RobotLibrary.h>
#include <ompl_kef/planners/FastMarchingHeuristic.h>
#include <ompl_kef/util/Exception.h>

#include <cmath>
#include <ctime>
#include <limits>
#include <string>

namespace kef_bench
{
    /** The converged geodesic length of the paper's query (the fast-marching issue's reference). */
    constexpr double GEODESIC_LENGTH = 12.8803;

    /** The C-space discs: centres (1.0, 0.5), (-1.5, 1.5), radii 0.6, 0.5. */
    inline bool outsideDiscs(const double *q)
    {
        return std::hypot(q[0] - 1.0, q[1] - 0.5) > 0.6 && std::hypot(q[0] + 1.5, q[1] - 1.5) > 0.5;
    }

    /** One planning run's figures. */
    struct RunResult
    {
        bool unavailable{false};
        std::string refused;  // the setup's message when it refuses the combination (AIT* with a field)
        bool solved{false};
        bool valid{false};
        double metricLength{std::numeric_limits<double>::infinity()};
        double firstLength{std::numeric_limits<double>::infinity()};
    };

    /** CPU seconds of the calling thread. */
    inline double threadCpuSeconds()
    {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }

    /** planar2's space information, set up, with the two discs as its validity checker when \p discs. */
    inline std::shared_ptr<ompl_kef::catalogue::KefSetup> planar2SpaceSetup(bool discs)
    {
        auto ks = std::make_shared<ompl_kef::catalogue::KefSetup>(ompl_kef::catalogue::loadRobot("planar2"));
        ks->setStateValidityChecker(
            [discs](const ompl::base::State *s)
            { return !discs || outsideDiscs(s->as<ompl::base::RealVectorStateSpace::StateType>()->values); });
        ks->getSpaceInformation()->setup();
        return ks;
    }

    /** The field heuristic of one problem (goal- and start-seeded fast marching, the planner's obstacle mask),
        built once and shared by every run: fields are immutable and thread-safe. A negative \p guideFraction or
        \p guideRadiusCells keeps the default of FastMarchingHeuristicOptions. */
    inline ompl_kef::base::FieldHeuristicPtr planar2Field(bool discs, double scale, bool seedStart,
                                                          unsigned int nodes = 201, double guideFraction = -1.0,
                                                          double guideRadiusCells = -1.0)
    {
        const auto ksPtr = planar2SpaceSetup(discs);
        const ompl_kef::catalogue::KefSetup &ks = *ksPtr;
        ompl_kef::planners::FastMarchingHeuristicOptions o;
        o.nodesPerJoint = nodes;
        if (guideFraction >= 0.0)
        {
            o.guideFraction = guideFraction;
        }
        if (guideRadiusCells >= 0.0)
        {
            o.guideRadiusCells = guideRadiusCells;
        }
        o.scale = scale;
        o.seedStart = seedStart;
        o.obstacleMask = discs;
        return ompl_kef::planners::buildFastMarchingHeuristic(
            ks.getSpaceInformation(), *ks.robot(), Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0), o);
    }

    /** The obstacle-aware geodesic length of the query: U(start) of a goal-seeded field on \p nodes per joint. */
    inline double planar2Reference(bool discs, unsigned int nodes)
    {
        const auto ksPtr = planar2SpaceSetup(discs);
        const ompl_kef::catalogue::KefSetup &ks = *ksPtr;
        ompl_kef::planners::FastMarchingHeuristicOptions o;
        o.nodesPerJoint = nodes;
        o.scale = 1.0;  // the field itself, not the planning heuristic
        o.seedStart = false;
        o.obstacleMask = discs;
        const Eigen::Vector2d start(-0.5, -0.8);
        return buildFastMarchingHeuristic(ks.getSpaceInformation(), *ks.robot(), start, Eigen::Vector2d(2.5, 2.0), o)
            ->estimate(start, Eigen::Vector2d(2.5, 2.0));
    }

    /** Plans planar2 (-0.5, -0.8) -> (2.5, 2.0) for \p seconds with \p planner, the energy objective and
        \p heuristic, seeded with \p seed. With \p cpuTime the budget is the planning thread's CPU time
        (CLOCK_THREAD_CPUTIME_ID), so that a loaded machine gives the figures of a quiet one. */
    inline RunResult runPlanar2(const std::string &planner, const std::string &heuristic, double seconds,
                                unsigned int seed, bool discs, const ompl_kef::base::FieldHeuristicPtr &field,
                                const std::vector<std::pair<std::string, std::string>> &params = {},
                                bool cpuTime = false)
    {
        RunResult r;
        const auto mode = ompl_kef::base::parseHeuristicMode(heuristic);
        ompl::RNG::setSeed(seed);
        ompl_kef::catalogue::KefSetup ks(ompl_kef::catalogue::loadRobot("planar2"));
        if (discs)
        {
            ks.setStateValidityChecker(
                [](const ompl::base::State *s)
                { return outsideDiscs(s->as<ompl::base::RealVectorStateSpace::StateType>()->values); });
            ks.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        }
        else
        {
            ks.setStateValidityChecker([](const ompl::base::State *) { return true; });
        }
        ks.setStartAndGoal(Eigen::Vector2d(-0.5, -0.8), Eigen::Vector2d(2.5, 2.0));
        ks.setObjectiveName("energy");
        ks.setHeuristic(mode, mode == ompl_kef::base::HeuristicMode::FIELD ? field : nullptr);
        ks.setPlannerName(planner);
        try
        {
            ks.setup();
        }
        catch (const ompl_kef::util::Exception &e)
        {
            r.refused = e.what();
            return r;
        }
        for (const auto &p : params)
        {
            if (!ks.getPlanner()->params().setParam(p.first, p.second))
            {
                r.unavailable = true;
                return r;
            }
        }
        ks.getProblemDefinition()->setIntermediateSolutionCallback(
            [&r](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &, const ompl::base::Cost c)
            {
                if (!std::isfinite(r.firstLength))
                {
                    r.firstLength = c.value();
                }
            });
        const auto status =
            cpuTime ? ks.solve(ompl::base::PlannerTerminationCondition(
                          [seconds, begin = threadCpuSeconds()] { return threadCpuSeconds() - begin >= seconds; }))
                    : ks.solve(seconds);
        r.solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        if (r.solved)
        {
            r.metricLength = ks.solutionMetricLength();
            r.valid = ks.getSolutionPath().check();
            if (!std::isfinite(r.firstLength))
            {
                r.firstLength = r.metricLength;
            }
        }
        return r;
    }
}  // namespace kef_bench

#endif
