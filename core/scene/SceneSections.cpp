#include "scene/SceneSections.h"

#include <algorithm>
#include <sstream>

#include "params/ParameterTable.h"
#include "scene/MeshLoader.h"
#include "scene/ShapeReader.h"
#include "scene/UrdfLoader.h"

namespace mex {

namespace {

/// How many numbers a configuration of \p s is written with in the scene file
/// (an SE3 rotation as roll, pitch, yaw: three, not the quaternion's four).
size_t writtenLength(const SpaceSpec& s) {
    switch (s.kind) {
        case SpaceKind::SE3:
        case SpaceKind::SE3Rn:
            return 6 + std::max(0, s.joints);
        default:
            return static_cast<size_t>(s.reals());
    }
}

/// Converts a configuration as written (SE3 as roll, pitch, yaw) to the flat layout.
std::vector<double> toFlat(const SpaceSpec& s, const std::vector<double>& w) {
    if (s.kind != SpaceKind::SE3 && s.kind != SpaceKind::SE3Rn)
        return w;
    const Eigen::Quaterniond q(fromXyzRpy({0, 0, 0}, {w[3], w[4], w[5]}).linear());
    std::vector<double> f{w[0], w[1], w[2], q.x(), q.y(), q.z(), q.w()};
    f.insert(f.end(), w.begin() + 6, w.end());
    return f;
}

}  // namespace

void SceneSections::workspace(const YAML::Node& n) {
    if (!r_.checkMap(n, "workspace", {"min", "max"}))
        return;
    std::vector<double> lo, hi;
    if (!n["min"] || !n["max"]) {
        r_.error(n, "workspace needs 'min' and 'max'");
        return;
    }
    // Both are read (not short-circuited) so that both errors are reported.
    const bool minOk = r_.vector(n["min"], "min", lo, {3});
    const bool maxOk = r_.vector(n["max"], "max", hi, {3});
    if (!minOk || !maxOk)
        return;
    for (int i = 0; i < 3; ++i)
        if (!(lo[i] < hi[i])) {
            r_.error(n["max"], "workspace 'max' must exceed 'min' in every coordinate");
            return;
        }
    s_.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(lo[0], lo[1], lo[2]),
                                       Eigen::Vector3d(hi[0], hi[1], hi[2]));
}

void SceneSections::explorer(const YAML::Node& n) {
    std::set<std::string> keys;
    for (const ParameterSpec& spec : parameterTable())
        keys.insert(spec.key);
    if (!r_.checkMap(n, "explorer", keys))
        return;
    for (const ParameterSpec& spec : parameterTable()) {
        const YAML::Node v = n[spec.key];
        if (!v)
            continue;
        double value = 0;
        if (spec.type == ParameterSpec::Type::Flag) {
            bool on = false;
            if (!v.IsScalar() || !YAML::convert<bool>::decode(v, on)) {
                r_.error(v, std::string("'") + spec.key + "' must be true or false");
                continue;
            }
            value = on ? 1.0 : 0.0;
        } else if (!r_.number(v, spec.key, value)) {
            continue;
        }
        const std::string why = spec.check(value, spec.key);
        if (!why.empty())
            r_.error(v, why);
        else
            spec.set(s_.params, value);
    }
}

bool SceneSections::uniqueName(const YAML::Node& n, const std::string& name) {
    if (!names_.insert(name).second) {
        r_.error(n, "duplicate name '" + name + "'");
        return false;
    }
    return true;
}

void SceneSections::robot(const YAML::Node& n) {
    if (!r_.checkMap(n, "robot",
                     {"name", "shape", "urdf", "mesh", "scale", "mesh_axes", "mesh_pose", "space",
                      "base", "start", "goal", "color"}))
        return;
    Robot rb;
    rb.where = r_.at(n);
    if (!n["name"] || !r_.string(n["name"], "name", rb.name)) {
        if (!n["name"])
            r_.error(n, "robot needs a 'name'");
        return;
    }
    const std::string what = "robot '" + rb.name + "'";
    uniqueName(n["name"], rb.name);
    if (n["color"])
        readColor(r_, n["color"], rb.color);
    if (n["base"])
        readPose(r_, n["base"], "base of " + what, rb.base);
    std::vector<std::string> bodies;
    for (const char* key : {"shape", "urdf", "mesh"})
        if (n[key])
            bodies.push_back(key);
    if (bodies.size() > 1) {
        r_.error(n[bodies[1]],
                 what + " has both '" + bodies[0] + "' and '" + bodies[1] + "'; give one");
        return;
    }
    for (const char* key : {"scale", "mesh_axes", "mesh_pose"})
        if (n[key] && !n["mesh"]) {
            r_.error(n[key], what + ": '" + key + "' belongs to a 'mesh'");
            return;
        }
    if (n["mesh"]) {
        // A rigid mesh body, the robot of OMPL.app's problems; `mesh_pose` is
        // the mesh's pose in the robot's frame, which the configuration moves.
        Shape shape;
        if (!mesh(n, what, shape))
            return;
        if (n["mesh_pose"] && !readPose(r_, n["mesh_pose"], "mesh_pose of " + what, shape.origin))
            return;
        shape.color = rb.color;
        rb.model = std::make_shared<RobotModel>(RobotModel::singleBody(rb.name, shape));
    } else if (n["shape"]) {
        Shape shape;
        if (!readShape(r_, n["shape"], "shape of " + what, shape))
            return;
        shape.color = rb.color;
        rb.model = std::make_shared<RobotModel>(RobotModel::singleBody(rb.name, shape));
    } else if (n["urdf"]) {
        std::string file;
        if (!r_.string(n["urdf"], "urdf", file))
            return;
        rb.urdfPath = r_.resolve(file);
        rb.model = loadUrdf(rb.urdfPath, r_.at(n["urdf"]), r_.diagnostics());
        if (!rb.model) {
            r_.error(n["urdf"], what + ": the URDF could not be loaded (see above)");
            return;
        }
    } else {
        r_.error(n, what + " needs a 'shape', a 'urdf' or a 'mesh'");
        return;
    }
    if (!n["space"]) {
        r_.error(n,
                 what + " needs a 'space' (R1-line, R2, R3, SE2, SE3, Rn, SO2^n, SE2xRn, SE3xRn)");
        return;
    }
    auto space = SpaceSpec::parse(n["space"].Scalar());
    if (!space) {
        r_.error(n["space"],
                 "unknown space '" + n["space"].Scalar() + "' for " + what +
                     " (expected R1-line, R2, R3, SE2, SE3, Rn, SO2^n, SE2xRn, SE3xRn)");
        return;
    }
    const int dof = rb.model->dof();
    if (space->joints < 0)
        space->joints = dof;
    // "R2"/"R3" name positions, except for a chain with that many joints.
    if ((space->kind == SpaceKind::R2 || space->kind == SpaceKind::R3) && dof == space->reals())
        space = SpaceSpec{SpaceKind::Rn, dof};
    if (space->hasJoints() || space->kind == SpaceKind::Rn || space->kind == SpaceKind::SO2n) {
        if (space->joints != dof) {
            r_.error(n["space"], what + ": space " + space->name() + " has " +
                                     std::to_string(space->joints) + " joints but the robot has " +
                                     std::to_string(dof));
            return;
        }
    } else if (dof != 0) {
        r_.error(n["space"], what + " has " + std::to_string(dof) + " joints; space " +
                                 space->name() + " has none (use " + space->name() + "xR" +
                                 std::to_string(dof) + ")");
        return;
    }
    if (space->kind == SpaceKind::SO2n && !rb.model->allContinuous()) {
        r_.error(n["space"], what + ": SO2^n needs continuous joints; use R" + std::to_string(dof));
        return;
    }
    rb.space = *space;
    if (!n["start"] || !n["goal"]) {
        r_.error(n, what + " needs 'start' and 'goal'");
        return;
    }
    const bool startOk = configuration(n["start"], "start", rb, rb.start);
    const bool goalOk = configuration(n["goal"], "goal", rb, rb.goal);
    if (!startOk || !goalOk)
        return;
    s_.robots.push_back(std::move(rb));
}

bool SceneSections::configuration(const YAML::Node& n, const std::string& field, Robot& rb,
                                  std::vector<double>& out) {
    const SpaceSpec& s = rb.space;
    std::vector<double> w;
    if (s.kind == SpaceKind::Line) {
        if (!r_.vector(n, field, w, {2, 3}))
            return false;
        const Eigen::Vector3d p(w[0], w[1], w.size() == 3 ? w[2] : rb.base.translation().z());
        if (!s_.workspace.contains(p)) {
            r_.error(n, "'" + field + "' of robot '" + rb.name + "' lies outside the workspace");
            return false;
        }
        (field == "start" ? rb.lineFrom : rb.lineTo) = p;
        out = {field == "start" ? 0.0 : 1.0};
        return true;
    }
    if (!r_.vector(n, field, w, {writtenLength(s)}))
        return false;
    const int posDims =
        s.kind == SpaceKind::R2 || s.kind == SpaceKind::SE2 || s.kind == SpaceKind::SE2Rn ? 2
        : s.hasMovingBase()                                                               ? 3
                                                                                          : 0;
    for (int i = 0; i < posDims; ++i)
        if (w[i] < s_.workspace.min()[i] || w[i] > s_.workspace.max()[i]) {
            r_.error(n, "'" + field + "' of robot '" + rb.name +
                            "' lies outside the workspace (coordinate " + std::to_string(i + 1) +
                            ")");
            return false;
        }
    const size_t first = writtenLength(s) - static_cast<size_t>(std::max(0, s.joints));
    const auto& model = *rb.model;
    for (int k = 0; k < std::max(0, s.joints); ++k) {
        const Joint& J = model.joints()[model.activeJoints()[k]];
        const double v = w[first + k];
        if (J.type != JointType::Continuous && (v < J.lower - 1e-9 || v > J.upper + 1e-9)) {
            std::ostringstream m;
            m << "'" << field << "' of robot '" << rb.name << "': joint '" << J.name << "' value "
              << v << " is outside its limits [" << J.lower << ", " << J.upper << "]";
            r_.error(n, m.str());
            return false;
        }
    }
    out = toFlat(s, w);
    return true;
}

bool SceneSections::mesh(const YAML::Node& n, const std::string& what, Shape& out) {
    std::string file;
    if (!r_.string(n["mesh"], "mesh", file))
        return false;
    std::vector<double> scale{1, 1, 1};
    if (n["scale"] && !r_.vector(n["scale"], "scale", scale, {3}))
        return false;
    MeshAxes axes = MeshAxes::File;
    if (n["mesh_axes"] &&
        (!n["mesh_axes"].IsScalar() || !parseMeshAxes(n["mesh_axes"].Scalar(), axes))) {
        r_.error(n["mesh_axes"],
                 "'mesh_axes' must be 'file' (as written, z up) or 'assimp' "
                 "(the file's up axis turned to +y, as OMPL.app reads it)");
        return false;
    }
    std::string err;
    out.type = ShapeType::Mesh;
    out.mesh =
        loadMesh(r_.resolve(file), Eigen::Vector3d(scale[0], scale[1], scale[2]), &err, axes);
    if (!out.mesh) {
        r_.error(n["mesh"], what + ": " + err);
        return false;
    }
    return true;
}

void SceneSections::obstacle(const YAML::Node& n) {
    if (!r_.checkMap(n, "obstacle",
                     {"name", "shape", "mesh", "scale", "mesh_axes", "pose", "color"}))
        return;
    Obstacle o;
    o.where = r_.at(n);
    if (!n["name"]) {
        r_.error(n, "obstacle needs a 'name'");
        return;
    }
    if (!r_.string(n["name"], "name", o.name))
        return;
    uniqueName(n["name"], o.name);
    const std::string what = "obstacle '" + o.name + "'";
    if (n["shape"] && n["mesh"]) {
        r_.error(n["mesh"], what + " has both 'shape' and 'mesh'; give one");
        return;
    }
    if (n["shape"]) {
        if (!readShape(r_, n["shape"], "shape of " + what, o.shape))
            return;
    } else if (n["mesh"]) {
        if (!mesh(n, what, o.shape))
            return;
    } else {
        r_.error(n, what + " needs a 'shape' or a 'mesh'");
        return;
    }
    if (n["pose"] && !readPose(r_, n["pose"], "pose of " + what, o.shape.origin))
        return;
    o.shape.color = {0.55f, 0.55f, 0.6f, 1.0f};
    if (n["color"])
        readColor(r_, n["color"], o.shape.color);
    o.shape.hasColor = true;
    s_.obstacles.push_back(std::move(o));
}

}  // namespace mex
