#pragma once
/// \file SpaceSpec.h
/// Which configuration space a robot (or one level's stand-in for it) moves in,
/// and how a configuration is laid out as a flat vector of reals.
///
/// The flat layout puts the coarser part of every space first: SE2 is
/// (x, y, yaw), SE3 is (x, y, z, qx, qy, qz, qw), SE2xRn is SE2 followed by
/// the joints. Every projection of DESIGN.md's table therefore keeps a prefix
/// of the reals, and the fiber is the rest; see spaces/ComponentProjection.h.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mex {

/// The kinds of component configuration space a scene can name.
enum class SpaceKind {
    Line,   ///< "R1-line": 1 dof along the segment from start to goal position.
    R2,     ///< Planar position.
    R3,     ///< Spatial position.
    SE2,    ///< Planar pose.
    SE3,    ///< Spatial pose.
    Rn,     ///< Fixed-base chain, joints within limits.
    SO2n,   ///< Fixed-base chain of continuous joints (angles wrap).
    SE2Rn,  ///< Mobile base in the plane with a chain.
    SE3Rn,  ///< Floating base with a chain.
};

/// A space kind with its number of joints.
struct SpaceSpec {
    SpaceKind kind = SpaceKind::R2;
    int joints = 0;  ///< Chain joints for Rn, SO2n, SE2Rn, SE3Rn; 0 otherwise.

    /// Parses "R2", "SE3xR7", "R7", "SO2^3", "R1-line", ... ; nullopt if unknown.
    /// A bare "Rn" (joint count taken from the robot) gives joints = -1.
    static std::optional<SpaceSpec> parse(const std::string& name);
    /// The canonical name, e.g. "SE2xR6".
    std::string name() const;
    /// Degrees of freedom (SE3 counts 6).
    int dof() const;
    /// Number of reals in the flat layout (SE3 counts 7).
    int reals() const;
    /// Reals of the base part (position or pose) before the joints.
    int baseReals() const;
    /// Offsets [begin, end) of the position, the rotation and the joints in
    /// the flat layout, those that the space has, in that order: the parts
    /// of a robot's motion that can be straightened one alone.
    std::vector<std::pair<int, int>> parts() const;
    /// Whether the space has a moving base (not a fixed chain).
    bool hasMovingBase() const;
    /// Whether the robot's root moves in the plane (R1-line, R2, SE2,
    /// SE2xRn), where its windings are measured (minima/Winding.h).
    bool rootInPlane() const {
        return kind == SpaceKind::Line || kind == SpaceKind::R2 || kind == SpaceKind::SE2 ||
               kind == SpaceKind::SE2Rn;
    }
    /// Whether the robot's joints are part of this space.
    bool hasJoints() const { return joints > 0; }
    bool operator==(const SpaceSpec& o) const { return kind == o.kind && joints == o.joints; }
    bool operator!=(const SpaceSpec& o) const { return !(*this == o); }
};

/// Pose of the robot's root link for configuration \p x (flat layout).
/// \p fixedBase is the robot's mounting pose: used as it is for fixed chains
/// and as the height/orientation offset of planar and positional spaces.
/// For a line space, \p lineFrom and \p lineTo are the segment's end points.
Eigen::Isometry3d basePose(const SpaceSpec& space, const double* x,
                           const Eigen::Isometry3d& fixedBase, const Eigen::Vector3d& lineFrom,
                           const Eigen::Vector3d& lineTo);

}  // namespace mex
