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

/// Unit directions of a Fibonacci lattice on the sphere (256 of them): a
/// sphere of radius r about the origin is tested for containment at r times
/// each of them and at the centre. Computed once: the binary search below
/// scales them some thirty times per robot.
const std::vector<Eigen::Vector3d>& sphereLattice() {
    static const std::vector<Eigen::Vector3d> directions = [] {
        std::vector<Eigen::Vector3d> d;
        const int n = 256;
        const double golden = M_PI * (3.0 - std::sqrt(5.0));
        for (int i = 0; i < n; ++i) {
            const double z = 1.0 - 2.0 * (i + 0.5) / n;
            const double rho = std::sqrt(1.0 - z * z);
            d.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
        }
        return d;
    }();
    return directions;
}

/// Whether link \p l moves rigidly with the root (only fixed joints between).
bool weldedToRoot(const RobotModel& m, int l) {
    for (int j = m.links()[l].parentJoint; j >= 0;
         j = m.links()[m.joints()[j].parentLink].parentJoint)
        if (m.joints()[j].type != JointType::Fixed)
            return false;
    return true;
}

/// The collision shapes of a robot's root body (its links welded to the
/// root) at the zero configuration, each with the map from the root's frame
/// into its link's, set up once for many containment tests.
class RootBody {
  public:
    explicit RootBody(const RobotModel& model) {
        std::vector<Eigen::Isometry3d> poses;
        std::vector<double> zero(model.dof(), 0.0);
        model.linkPoses(Eigen::Isometry3d::Identity(), zero.data(), poses);
        for (size_t l = 0; l < model.links().size(); ++l)
            if (weldedToRoot(model, static_cast<int>(l)))
                links_.push_back({poses[l].inverse(), &model.links()[l].collisions});
    }

    /// Whether \p p (root frame) lies inside some shape of the body.
    bool contains(const Eigen::Vector3d& p) const {
        for (const auto& [toLink, shapes] : links_) {
            const Eigen::Vector3d local = toLink * p;
            for (const auto& s : *shapes)
                if (s.contains(local))
                    return true;
        }
        return false;
    }

    /// Whether the sphere of radius \p r about the origin lies inside the
    /// body at its lattice points and centre. The lattice point that failed
    /// last is tried first: a binary search's failing radii mostly fail at
    /// the same point.
    bool containsSphere(double r) const {
        const std::vector<Eigen::Vector3d>& d = sphereLattice();
        if (witness_ >= 0 && !contains(r * d[witness_]))
            return false;
        for (size_t i = 0; i < d.size(); ++i)
            if (static_cast<int>(i) != witness_ && !contains(r * d[i])) {
                witness_ = static_cast<int>(i);
                return false;
            }
        return contains(Eigen::Vector3d::Zero());
    }

  private:
    std::vector<std::pair<Eigen::Isometry3d, const std::vector<Shape>*>> links_;
    mutable int witness_ = -1;
};

}  // namespace

double inscribedSphereRadius(const RobotModel& model) {
    const RootBody body(model);
    if (!body.contains(Eigen::Vector3d::Zero()))
        return 0.0;
    double lo = 0.0, hi = 0.0;
    for (const auto& s : model.links()[0].collisions)
        hi = std::max(hi, s.boundingRadius());
    for (const auto& l : model.links())
        for (const auto& s : l.collisions)
            hi = std::max(hi, s.boundingRadius());
    for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (body.containsSphere(mid))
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
            if (g.radius > 0.0 && !RootBody(*robot.model).containsSphere(r)) {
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
