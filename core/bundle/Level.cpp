#include "bundle/Level.h"

#include <cmath>

namespace mex {

Eigen::Isometry3d LevelComponent::rootPose(const Scene& scene, const double* x) const {
    const Robot& r = scene.robots[robot];
    return basePose(space, x + offset, r.base, r.lineFrom, r.lineTo);
}

Eigen::Isometry3d LevelComponent::linkPoses(const Scene& scene, const double* x,
                                            std::vector<Eigen::Isometry3d>& links) const {
    const Eigen::Isometry3d root = rootPose(scene, x);
    model->linkPoses(root, x + offset + space.baseReals(), links);
    return root;
}

int Level::reals() const {
    int n = 0;
    for (const auto& c : components)
        n += c.space.reals();
    return n;
}

int Level::dof() const {
    int n = 0;
    for (const auto& c : components)
        n += c.space.dof();
    return n;
}

const LevelComponent* Level::component(int robot) const {
    for (const auto& c : components)
        if (c.robot == robot)
            return &c;
    return nullptr;
}

std::string Level::describe(const Scene& scene) const {
    std::string s;
    for (const auto& c : components) {
        if (!s.empty())
            s += " + ";
        s += scene.robots[c.robot].name;
        if (c.geometry.kind == GeometrySpec::Kind::Sphere)
            s += "(sphere)";
        if (c.geometry.kind == GeometrySpec::Kind::Links)
            s += "(" + std::to_string(c.geometry.links) + " links)";
        s += ":" + c.space.name();
    }
    return s;
}

namespace {

/// Points of the sphere of radius r about the origin (a Fibonacci lattice on
/// the surface plus the centre), used to test containment.
std::vector<Eigen::Vector3d> spherePoints(double r) {
    std::vector<Eigen::Vector3d> pts{Eigen::Vector3d::Zero()};
    const int n = 256;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n;
        const double rho = std::sqrt(1.0 - z * z);
        pts.emplace_back(r * rho * std::cos(golden * i), r * rho * std::sin(golden * i), r * z);
    }
    return pts;
}

/// Whether link \p l moves rigidly with the root (only fixed joints between).
bool weldedToRoot(const RobotModel& m, int l) {
    for (int j = m.links()[l].parentJoint; j >= 0;
         j = m.links()[m.joints()[j].parentLink].parentJoint)
        if (m.joints()[j].type != JointType::Fixed)
            return false;
    return true;
}

/// Whether every point lies inside some collision shape of the root body.
bool rootBodyContains(const RobotModel& model, const std::vector<Eigen::Vector3d>& pts) {
    std::vector<Eigen::Isometry3d> poses;
    std::vector<double> zero(model.dof(), 0.0);
    model.linkPoses(Eigen::Isometry3d::Identity(), zero.data(), poses);
    for (const auto& p : pts) {
        bool inside = false;
        for (size_t l = 0; l < model.links().size() && !inside; ++l) {
            if (!weldedToRoot(model, static_cast<int>(l)))
                continue;
            const Eigen::Vector3d local = poses[l].inverse() * p;
            for (const auto& s : model.links()[l].collisions)
                if (s.contains(local)) {
                    inside = true;
                    break;
                }
        }
        if (!inside)
            return false;
    }
    return true;
}

}  // namespace

double inscribedSphereRadius(const RobotModel& model) {
    if (!rootBodyContains(model, {Eigen::Vector3d::Zero()}))
        return 0.0;
    double lo = 0.0, hi = 0.0;
    for (const auto& s : model.links()[0].collisions)
        hi = std::max(hi, s.boundingRadius());
    for (const auto& l : model.links())
        for (const auto& s : l.collisions)
            hi = std::max(hi, s.boundingRadius());
    for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (rootBodyContains(model, spherePoints(mid)))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

std::shared_ptr<const RobotModel> componentModel(const Robot& robot, const GeometrySpec& g,
                                                 std::string* error) {
    switch (g.kind) {
        case GeometrySpec::Kind::Full:
            return robot.model;
        case GeometrySpec::Kind::Links:
            if (g.links > robot.model->dof()) {
                if (error)
                    *error = "asks for the first " + std::to_string(g.links) +
                             " links but the robot has " + std::to_string(robot.model->dof()) +
                             " joints";
                return nullptr;
            }
            return std::make_shared<RobotModel>(robot.model->firstJoints(g.links));
        case GeometrySpec::Kind::Sphere: {
            const double fits = inscribedSphereRadius(*robot.model);
            double r = g.radius > 0.0 ? g.radius : fits * 0.999;
            if (r <= 0.0) {
                if (error)
                    *error = "no sphere about the root link's origin fits inside the robot";
                return nullptr;
            }
            if (g.radius > 0.0 && !rootBodyContains(*robot.model, spherePoints(r))) {
                if (error)
                    *error = "sphere of radius " + std::to_string(r) +
                             " is not contained in the robot (the largest that fits has radius " +
                             std::to_string(fits) + "); the bundle would not be admissible";
                return nullptr;
            }
            Shape s;
            s.type = ShapeType::Sphere;
            s.radius = r;
            s.color = robot.color;
            return std::make_shared<RobotModel>(RobotModel::singleBody(robot.name, s));
        }
    }
    return nullptr;
}

}  // namespace mex
