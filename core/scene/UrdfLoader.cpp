#include "scene/UrdfLoader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "scene/MeshLoader.h"

namespace fs = std::filesystem;

namespace mex {

namespace {

/// Collects what urdfdom reports through console_bridge while one file parses.
class CapturingHandler : public console_bridge::OutputHandler {
  public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
            if (!messages.empty())
                messages += "; ";
            messages += text;
        }
    }
    std::string messages;
};

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .normalized()
                     .toRotationMatrix();
    return T;
}

/// Resolves a URDF mesh file name against the URDF's folder.
std::string resolveMesh(const std::string& name, const fs::path& urdfDir) {
    const std::string pkg = "package://", file = "file://";
    if (name.compare(0, file.size(), file) == 0)
        return name.substr(file.size());
    if (name.compare(0, pkg.size(), pkg) == 0) {
        const std::string rest = name.substr(pkg.size());
        const auto slash = rest.find('/');
        const std::string package = rest.substr(0, slash);
        const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
        for (fs::path dir = urdfDir; !dir.empty(); dir = dir.parent_path()) {
            if (dir.filename() == package)
                return (dir / inside).string();
            if (fs::exists(dir / package / inside))
                return (dir / package / inside).string();
            if (dir == dir.parent_path())
                break;
        }
        return (urdfDir / inside).string();
    }
    fs::path p(name);
    return p.is_absolute() ? p.string() : (urdfDir / p).lexically_normal().string();
}

/// Converts one urdf geometry; returns false (with \p error set) if unusable.
bool convertGeometry(const urdf::Geometry& g, const fs::path& dir, Shape& s, std::string& error) {
    switch (g.type) {
        case urdf::Geometry::SPHERE:
            s.type = ShapeType::Sphere;
            s.radius = static_cast<const urdf::Sphere&>(g).radius;
            return true;
        case urdf::Geometry::BOX: {
            const auto& d = static_cast<const urdf::Box&>(g).dim;
            s.type = ShapeType::Box;
            s.size = Eigen::Vector3d(d.x, d.y, d.z);
            return true;
        }
        case urdf::Geometry::CYLINDER: {
            const auto& c = static_cast<const urdf::Cylinder&>(g);
            s.type = ShapeType::Cylinder;
            s.radius = c.radius;
            s.length = c.length;
            return true;
        }
        case urdf::Geometry::MESH: {
            const auto& m = static_cast<const urdf::Mesh&>(g);
            s.type = ShapeType::Mesh;
            const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
            s.mesh = loadMesh(resolveMesh(m.filename, dir), scale, &error);
            return s.mesh != nullptr;
        }
    }
    error = "unknown geometry type";
    return false;
}

}  // namespace

std::shared_ptr<RobotModel> loadUrdf(const std::string& path, const SourceLocation& where,
                                     Diagnostics& diagnostics) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        diagnostics.error(where, "URDF file not found: " + path);
        return nullptr;
    }
    urdf::ModelInterfaceSharedPtr model;
    CapturingHandler handler;
    {
        // console_bridge's handler is process-wide: parse one file at a time.
        static std::mutex mutex;
        std::lock_guard<std::mutex> lock(mutex);
        console_bridge::useOutputHandler(&handler);
        model = urdf::parseURDFFile(path);
        console_bridge::restorePreviousOutputHandler();
    }
    if (!model || !model->getRoot()) {
        diagnostics.error(where, "cannot parse URDF " + path +
                                     (handler.messages.empty() ? "" : ": " + handler.messages));
        return nullptr;
    }
    const fs::path dir = fs::path(path).parent_path();
    const SourceLocation urdfWhere{path, 0, 0};
    bool failed = false;

    // Root first, then every other link; RobotModel orders the rest.
    std::vector<urdf::LinkConstSharedPtr> ulinks{model->getRoot()};
    for (const auto& [name, l] : model->links_)
        if (l != model->getRoot())
            ulinks.push_back(l);
    std::map<std::string, int> index;
    std::vector<Link> links;
    for (const auto& ul : ulinks) {
        index[ul->name] = static_cast<int>(links.size());
        Link link;
        link.name = ul->name;
        for (const auto& v : ul->visual_array) {
            if (!v || !v->geometry)
                continue;
            Shape s;
            std::string error;
            if (!convertGeometry(*v->geometry, dir, s, error)) {
                diagnostics.warning(urdfWhere, "link '" + ul->name + "': visual skipped: " + error);
                continue;
            }
            s.origin = toIsometry(v->origin);
            urdf::MaterialSharedPtr mat = v->material;
            if (!mat && !v->material_name.empty())
                mat = model->getMaterial(v->material_name);
            if (mat) {
                s.color = {mat->color.r, mat->color.g, mat->color.b, mat->color.a};
                s.hasColor = true;
            }
            link.visuals.push_back(s);
        }
        for (const auto& c : ul->collision_array) {
            if (!c || !c->geometry)
                continue;
            Shape s;
            std::string error;
            if (!convertGeometry(*c->geometry, dir, s, error)) {
                diagnostics.error(urdfWhere,
                                  "link '" + ul->name + "': collision geometry: " + error);
                failed = true;
                continue;
            }
            s.origin = toIsometry(c->origin);
            link.collisions.push_back(s);
        }
        links.push_back(std::move(link));
    }
    std::vector<Joint> joints;
    for (const auto& [name, uj] : model->joints_) {
        Joint j;
        j.name = name;
        switch (uj->type) {
            case urdf::Joint::FIXED:
                j.type = JointType::Fixed;
                break;
            case urdf::Joint::REVOLUTE:
                j.type = JointType::Revolute;
                break;
            case urdf::Joint::CONTINUOUS:
                j.type = JointType::Continuous;
                break;
            case urdf::Joint::PRISMATIC:
                j.type = JointType::Prismatic;
                break;
            default:
                diagnostics.error(urdfWhere, "joint '" + name +
                                                 "': only revolute, continuous, prismatic and "
                                                 "fixed joints are supported");
                failed = true;
                continue;
        }
        j.parentLink = index.at(uj->parent_link_name);
        j.childLink = index.at(uj->child_link_name);
        j.origin = toIsometry(uj->parent_to_joint_origin_transform);
        Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        j.axis = axis.norm() > 1e-12 ? axis.normalized() : Eigen::Vector3d::UnitX();
        if (uj->limits) {
            j.lower = uj->limits->lower;
            j.upper = uj->limits->upper;
        }
        if ((j.type == JointType::Revolute || j.type == JointType::Prismatic) &&
            !(j.lower < j.upper)) {
            diagnostics.error(urdfWhere,
                              "joint '" + name + "': lower limit " + std::to_string(j.lower) +
                                  " is not below upper limit " + std::to_string(j.upper));
            failed = true;
        }
        joints.push_back(j);
    }
    if (failed)
        return nullptr;
    try {
        return std::make_shared<RobotModel>(model->getName(), std::move(links), std::move(joints));
    } catch (const std::exception& e) {
        diagnostics.error(where, std::string("URDF ") + path + ": " + e.what());
        return nullptr;
    }
}

}  // namespace mex
