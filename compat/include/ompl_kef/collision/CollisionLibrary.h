/* ompl_kef: minimal-kinetic-energy motion planning for OMPL. BSD-3-Clause, see LICENSE. */

/* Forwarding header, kept for one release after 0.1: include <ompl_kef/catalogue/CollisionLibrary.h> instead. */

#ifndef OMPL_KEF_COMPAT_COLLISION_COLLISIONLIBRARY_H
#define OMPL_KEF_COMPAT_COLLISION_COLLISIONLIBRARY_H

#include <ompl_kef/catalogue/CollisionLibrary.h>
#include <ompl_kef/collision/CollisionChecker.h>  // as in 0.1

namespace ompl_kef
{
    namespace collision
    {
        using ompl_kef::catalogue::CollisionSetup;
        using ompl_kef::catalogue::loadAllowedCollisions;
        using ompl_kef::catalogue::loadRobotGeometry;
        using ompl_kef::catalogue::makeCollisionChecker;
        using ompl_kef::catalogue::shippedSrdfFile;
    }  // namespace collision
}  // namespace ompl_kef

#endif
