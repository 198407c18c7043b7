#pragma once
/// \file Winding.h
/// Winding angles of planar robots (R1-line, R2, SE2, SE2xRn): how far each
/// pair of them turns about each other along a path, and each of them about
/// each obstacle's centre. Where the two points can never meet on a valid
/// path (a robot's root lies inside its own body, an obstacle's centre
/// inside the obstacle at the robot's height), the angle is a homotopy
/// invariant: two paths whose angles differ are of different classes.

#include "scene/Scene.h"
#include "spaces/LevelContext.h"

namespace mex {

/// The winding angles of one path.
struct Windings {
    /// Turn of robot b's root about robot a's, pair by pair (a < b).
    std::vector<double> pairs;
    /// Turn of each robot's root about each obstacle's centre, robot-major.
    std::vector<double> obstacles;
    /// Per entry of pairs and obstacles: whether it is an invariant.
    std::vector<bool> pairInvariant, obstacleInvariant;
};

/// Whether every robot on \p level is a rigid body moving in the plane
/// (R1-line, R2, SE2; not a mobile manipulator, whose arm leaves it), so
/// that windings() sees all that tells its paths apart but for gaps.
bool allRigidPlanar(const Level& level);

/// The winding angles of \p path on \p context's level (empty when no robot
/// there moves in the plane).
Windings windings(const Scene& scene, const LevelContext& context, const Path& path);

/// Whether the invariant angles of two paths with the same start and goal
/// differ (by 2 pi or more; any difference beyond pi is one): a
/// certificate that the paths do not deform into each other. False says
/// nothing.
bool windingsDiffer(const Windings& a, const Windings& b);

}  // namespace mex
