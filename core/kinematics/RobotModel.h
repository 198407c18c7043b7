#pragma once
/// \file RobotModel.h
/// A robot's kinematic tree: links with geometry, joints with limits, and
/// forward kinematics. Built from a URDF or from one primitive shape.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/Shape.h"

namespace mex {

/// Joint kinds supported from URDF.
enum class JointType { Fixed, Revolute, Continuous, Prismatic };

/// A rigid body of the robot.
struct Link {
    std::string name;
    std::vector<Shape> visuals;     ///< Drawn.
    std::vector<Shape> collisions;  ///< Checked.
    int parentJoint = -1;           ///< Index into RobotModel::joints(); -1 for the root.
};

/// A joint between two links.
struct Joint {
    std::string name;
    JointType type = JointType::Fixed;
    int parentLink = 0;
    int childLink = 0;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< Child frame at q = 0.
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< Unit axis, joint frame.
    double lower = 0.0, upper = 0.0;  ///< Limits (continuous joints: -pi, pi).
    int dofIndex = -1;                ///< Position in the joint vector; -1 for fixed joints.
};

/// Kinematic tree. Joints are stored parents first, so forward kinematics is
/// one pass; the joint vector follows that order (depth first from the root).
class RobotModel {
  public:
    /// Assembles a model from links (root first) and joints in any order;
    /// throws std::invalid_argument on a cycle, a second root or a bad index.
    RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints);
    /// A one-link model carrying \p shape, e.g. a disk robot.
    static RobotModel singleBody(const std::string& name, const Shape& shape);

    /// The robot's name.
    const std::string& name() const { return name_; }
    /// Links, root first (index 0).
    const std::vector<Link>& links() const { return links_; }
    /// Joints, parents before children.
    const std::vector<Joint>& joints() const { return joints_; }
    /// Number of actuated joints.
    int dof() const { return static_cast<int>(active_.size()); }
    /// Joint indices in joint-vector order.
    const std::vector<int>& activeJoints() const { return active_; }
    /// Whether every actuated joint is continuous.
    bool allContinuous() const;
    /// Index of the link called \p name, or -1.
    int linkIndex(const std::string& name) const;
    /// The last link of the first chain (the end effector for an arm).
    int tipLink() const;
    /// The collision shape of a one-link robot with exactly one (a disk, a
    /// sphere); null for any other robot.
    const Shape* singleShape() const;

    /// World pose of every link for root pose \p base and joint values \p q
    /// (dof() of them). \p out is resized to links().size().
    void linkPoses(const Eigen::Isometry3d& base, const double* q,
                   std::vector<Eigen::Isometry3d>& out) const;

    /// The sub-model made of the root and every link reached through at most
    /// \p k actuated joints; its joint vector is the first k of this one's.
    RobotModel firstJoints(int k) const;

    /// Whether links \p a and \p b are joined directly (possibly through fixed
    /// joints only), so that their touching is not a collision.
    bool adjacent(int a, int b) const;

  private:
    void order();

    std::string name_;
    std::vector<Link> links_;
    std::vector<Joint> joints_;
    std::vector<int> active_;
};

}  // namespace mex
