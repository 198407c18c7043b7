#pragma once
/// \file Level.h
/// One level of a fiber-bundle sequence: which robots are present, with which
/// geometry, in which spaces, and how a level configuration is laid out.

#include <memory>
#include <string>
#include <vector>

#include "kinematics/RobotModel.h"
#include "scene/Scene.h"

namespace mex {

/// A robot as it appears on one level.
struct LevelComponent {
    int robot = -1;                           ///< Index into Scene::robots.
    GeometrySpec geometry;                    ///< Full robot or its stand-in.
    SpaceSpec space;                          ///< Its space on this level.
    std::shared_ptr<const RobotModel> model;  ///< Geometry and kinematics used here.
    int offset = 0;                           ///< First real in the level's flat vector.

    /// World pose of the robot's root at level configuration \p x (the
    /// whole level's reals).
    Eigen::Isometry3d rootPose(const Scene& scene, const double* x) const;
    /// World pose of every link at level configuration \p x into \p links:
    /// the one forward kinematics that collision checking, the benchmarks
    /// and the 3D view all use. Returns the root pose.
    Eigen::Isometry3d linkPoses(const Scene& scene, const double* x,
                                std::vector<Eigen::Isometry3d>& links) const;
};

/// A level: its components in robot order and the flat layout of its states.
class Level {
  public:
    /// Index in the sequence, 0 for the base.
    int index = 0;
    /// Robots present, in robot order.
    std::vector<LevelComponent> components;
    /// Start and goal configurations (flat layout).
    std::vector<double> start, goal;

    /// Number of reals of a configuration.
    int reals() const;
    /// Degrees of freedom (SE3 counts 6).
    int dof() const;
    /// The component for robot \p robot, or nullptr if it is absent here.
    const LevelComponent* component(int robot) const;
    /// "disk1:R2 + disk2:R2", for listings.
    std::string describe(const Scene& scene) const;
};

/// Builds the model a component uses: the robot itself, its first joints, or
/// a sphere about its root. Empty (with \p error set) if that cannot be made.
std::shared_ptr<const RobotModel> componentModel(const Robot& robot, const GeometrySpec& geometry,
                                                 std::string* error);

/// Radius of the largest sphere about the root link's origin that lies inside
/// the robot's root body (the links welded to it); 0 if the origin is outside.
double inscribedSphereRadius(const RobotModel& model);

}  // namespace mex
