#pragma once
/// \file Scene.h
/// A multi-robot planning problem as read from a scene file: robots with their
/// spaces, start and goal, obstacles, fiber-bundle sequences and parameters.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "geometry/Shape.h"
#include "kinematics/RobotModel.h"
#include "params/ExplorerParams.h"
#include "scene/Diagnostics.h"
#include "scene/SpaceSpec.h"

namespace mex {

/// One robot of the problem.
struct Robot {
    std::string name;
    std::shared_ptr<const RobotModel> model;                 ///< Kinematics and geometry.
    SpaceSpec space;                                         ///< Space of the full problem.
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< Mounting pose / height.
    Eigen::Vector3d lineFrom = Eigen::Vector3d::Zero();      ///< R1-line: start position.
    Eigen::Vector3d lineTo = Eigen::Vector3d::Zero();        ///< R1-line: goal position.
    std::vector<double> start;  ///< Start configuration, flat layout of \ref space.
    std::vector<double> goal;   ///< Goal configuration, flat layout of \ref space.
    Color color;                ///< Colour for links without one of their own.
    std::string urdfPath;       ///< URDF it came from, empty for primitives.
    SourceLocation where;       ///< Where the robot is declared.
};

/// A static obstacle.
struct Obstacle {
    std::string name;
    Shape shape;  ///< Shape::origin is its world pose.
    SourceLocation where;
};

/// Geometry a robot has on one level of a fiber bundle.
struct GeometrySpec {
    enum class Kind {
        Full,    ///< The robot itself.
        Sphere,  ///< A sphere (disk for planar robots) about the root link origin.
        Links,   ///< The root and the links of the first \ref links joints.
    };
    Kind kind = Kind::Full;
    double radius = 0.0;  ///< Sphere: radius; 0 means the largest that fits inside the robot.
    int links = 0;        ///< Links: number of joints kept.
};

/// One robot's component on one level.
struct ComponentSpec {
    int robot = -1;  ///< Index into Scene::robots.
    GeometrySpec geometry;
    SpaceSpec space;
    SourceLocation where;
};

/// One level of a fiber-bundle sequence: the robots present there.
struct LevelSpec {
    std::vector<ComponentSpec> components;
    SourceLocation where;
};

/// A named fiber-bundle sequence, base level first, the full problem last.
struct BundleSpec {
    std::string name;
    std::vector<LevelSpec> levels;
    /// Minima the paper reports per level (for benchmarks), empty if not given.
    std::vector<int> expected;
    /// Sample budget of an expansion on each level, empty if not given: the
    /// levels differ in dimension by a factor of ten, so one budget for all
    /// either starves the base or wastes time on the full problem. Used when
    /// the explorer runs by samples and ExplorerParams::levelSamples is set.
    std::vector<int> samples;
    SourceLocation where;
};

/// The whole problem.
struct Scene {
    std::string name;
    std::string path;         ///< The file it came from.
    std::string contentHash;  ///< contentHash() of the text it was read from.
    Eigen::AlignedBox3d workspace{Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1)};
    std::vector<Robot> robots;
    std::vector<Obstacle> obstacles;
    std::vector<BundleSpec> bundles;  ///< Never empty: "full" is added if none are named.
    ExplorerParams params;

    /// Index of the robot called \p name, or -1.
    int robotIndex(const std::string& name) const;
    /// The bundle called \p name; the first one if \p name is empty; nullptr if absent.
    const BundleSpec* bundle(const std::string& name) const;
    /// The one-level bundle holding the full problem.
    BundleSpec fullBundle() const;
};

/// FNV-1a 64 of \p bytes as 16 hex digits: tells whether a scene file
/// changed since a session was saved (not a cryptographic hash).
std::string contentHash(const std::string& bytes);

}  // namespace mex
