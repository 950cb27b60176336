/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/catalogue/BenchmarkSuites.h> instead. */

#ifndef OMPL_KEF_COMPAT_GEOMETRIC_BENCHMARKSUITES_H
#define OMPL_KEF_COMPAT_GEOMETRIC_BENCHMARKSUITES_H

#include <ompl_kef/catalogue/BenchmarkSuites.h>
#include <ompl_kef/collision/CollisionChecker.h>  // as in 0.1
#include <ompl_kef/robots/MetricLength.h>  // as in 0.1
#include <ompl_kef/robots/RobotModel.h>  // as in 0.1

namespace ompl_kef
{
    namespace geometric
    {
        using ompl_kef::catalogue::BenchmarkConfiguration;
        using ompl_kef::catalogue::benchmarkConfigurations;
        using ompl_kef::catalogue::BenchmarkQuery;
        using ompl_kef::catalogue::BenchmarkSuite;
        using ompl_kef::catalogue::benchmarkSuite;
        using ompl_kef::catalogue::benchmarkSuiteNames;
        using ompl_kef::catalogue::BenchmarkSuiteOptions;
        using ompl_kef::catalogue::BenchmarkSuiteResult;
        using ompl_kef::catalogue::FRANKA_QUERY_COUNT;
        using ompl_kef::catalogue::FRANKA_QUERY_MARGIN;
        using ompl_kef::catalogue::FRANKA_QUERY_SEED;
        using ompl_kef::catalogue::intermediateJointPath;
        using ompl_kef::catalogue::runBenchmarkSuite;
        using ompl_kef::catalogue::writeBenchmarkLog;
    }  // namespace geometric
}  // namespace ompl_kef

#endif
