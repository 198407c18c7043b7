#include "io/SceneWriter.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "params/ParameterTable.h"

namespace mex {

namespace {

void seq(YAML::Emitter& e, const std::vector<double>& v) {
    e << YAML::Flow << YAML::BeginSeq;
    for (double x : v)
        e << x;
    e << YAML::EndSeq;
}

std::vector<double> rpyOf(const Eigen::Matrix3d& R) {
    // Inverse of R = Rz(yaw) Ry(pitch) Rx(roll), as the loader composes it.
    const double pitch = std::asin(-std::clamp(R(2, 0), -1.0, 1.0));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    return {roll, pitch, yaw};
}

void pose(YAML::Emitter& e, const char* key, const Eigen::Isometry3d& T) {
    const Eigen::Vector3d t = T.translation();
    e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "xyz";
    seq(e, {t.x(), t.y(), t.z()});
    e << YAML::Key << "rpy";
    seq(e, rpyOf(T.linear()));
    e << YAML::EndMap;
}

void color(YAML::Emitter& e, const Color& c) {
    e << YAML::Key << "color";
    seq(e, {c.r, c.g, c.b, c.a});
}

void shape(YAML::Emitter& e, const Shape& s) {
    e << YAML::Key << "shape" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "type" << YAML::Value << shapeTypeName(s.type);
    switch (s.type) {
        case ShapeType::Sphere:
            e << YAML::Key << "radius" << YAML::Value << s.radius;
            break;
        case ShapeType::Disk:
            e << YAML::Key << "radius" << YAML::Value << s.radius << YAML::Key << "height"
              << YAML::Value << s.length;
            break;
        case ShapeType::Cylinder:
        case ShapeType::Capsule:
            e << YAML::Key << "radius" << YAML::Value << s.radius << YAML::Key << "length"
              << YAML::Value << s.length;
            break;
        case ShapeType::Box:
            e << YAML::Key << "size";
            seq(e, {s.size.x(), s.size.y(), s.size.z()});
            break;
        case ShapeType::Mesh:
            break;
    }
    e << YAML::EndMap;
}

/// \p file as written into a scene file in \p folder: relative to it when
/// \p folder is given, as it is otherwise.
std::string filePath(const std::string& file, const std::string& folder) {
    if (folder.empty())
        return file;
    namespace fs = std::filesystem;
    const fs::path rel = fs::absolute(file).lexically_normal().lexically_relative(
        fs::absolute(folder).lexically_normal());
    return rel.empty() ? file : rel.generic_string();
}

/// `mesh:` and, where they differ from the defaults, `scale:` and `mesh_axes:`.
void meshKeys(YAML::Emitter& e, const TriangleMesh& m, const std::string& folder) {
    e << YAML::Key << "mesh" << YAML::Value << filePath(m.path, folder);
    if (m.scale != Eigen::Vector3d::Ones()) {
        e << YAML::Key << "scale";
        seq(e, {m.scale.x(), m.scale.y(), m.scale.z()});
    }
    if (m.axes != MeshAxes::File)
        e << YAML::Key << "mesh_axes" << YAML::Value << meshAxesName(m.axes);
}

/// A configuration in the written form (SE3 rotations as roll, pitch, yaw).
std::vector<double> written(const Robot& r, const std::vector<double>& flat) {
    if (r.space.kind != SpaceKind::SE3 && r.space.kind != SpaceKind::SE3Rn)
        return flat;
    const Eigen::Quaterniond q(flat[6], flat[3], flat[4], flat[5]);
    std::vector<double> w{flat[0], flat[1], flat[2]};
    for (double a : rpyOf(q.normalized().toRotationMatrix()))
        w.push_back(a);
    w.insert(w.end(), flat.begin() + 7, flat.end());
    return w;
}

bool isReservedWord(const std::string& s) {
    static const std::set<std::string> words = {"true", "false", "yes", "no",   "on",
                                                "off",  "y",     "n",   "null", "~"};
    std::string lower;
    for (char c : s)
        lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return words.count(lower) > 0;
}

/// \p s as a YAML scalar: plain when that reads back as the same string in
/// flow and block context, quoted otherwise.
std::string scalar(const std::string& s) {
    bool plain = !s.empty() && !isReservedWord(s);
    for (std::size_t i = 0; plain && i < s.size(); ++i) {
        const char c = s[i];
        const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
        const bool other = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '/';
        plain = letter || (i > 0 && other);
    }
    if (plain)
        return s;
    bool control = false;
    for (char c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            control = true;
    if (!control) {
        std::string q = "'";
        for (char c : s)
            q += c == '\'' ? std::string("''") : std::string(1, c);
        return q + "'";
    }
    std::string q = "\"";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            q += '\\';
            q += c;
        } else if (u < 0x20 || u == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", u);
            q += buf;
        } else {
            q += c;
        }
    }
    return q + "\"";
}

/// The shortest decimal text that reads back as \p v.
std::string number(double v) {
    char buf[32];
    for (int precision = 1; precision <= 17; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, v);
        if (std::strtod(buf, nullptr) == v)
            break;
    }
    return buf;
}

/// Whether \p level is the full problem of \p scene, as the loader decides it.
bool isFullLevel(const LevelSpec& level, const Scene& scene) {
    if (level.components.size() != scene.robots.size())
        return false;
    for (const ComponentSpec& c : level.components)
        if (c.robot < 0 || c.robot >= static_cast<int>(scene.robots.size()) ||
            c.geometry.kind != GeometrySpec::Kind::Full || c.space != scene.robots[c.robot].space)
            return false;
    return true;
}

std::string geometryText(const GeometrySpec& g) {
    switch (g.kind) {
        case GeometrySpec::Kind::Full:
            return "full";
        case GeometrySpec::Kind::Sphere:
            return g.radius > 0 ? "{sphere: " + number(g.radius) + "}" : "sphere";
        case GeometrySpec::Kind::Links:
            return "{links: " + std::to_string(g.links) + "}";
    }
    return "full";
}

std::string componentText(const ComponentSpec& c, const Robot& robot) {
    const bool full = c.geometry.kind == GeometrySpec::Kind::Full;
    if (full && c.space == robot.space)
        return scalar(robot.name);
    std::string t = "{robot: " + scalar(robot.name);
    if (!full)
        t += ", geometry: " + geometryText(c.geometry);
    t += ", space: " + c.space.name() + "}";
    return t;
}

/// Sets \p error to \p message and returns the empty string that signals failure.
std::string fail(std::string* error, const std::string& message) {
    if (error)
        *error = message;
    return {};
}

}  // namespace

std::string sceneToYaml(const Scene& s, const std::string& folder) {
    YAML::Emitter e;
    e.SetDoublePrecision(17);
    e << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << s.name;
    e << YAML::Key << "workspace" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "min";
    seq(e, {s.workspace.min().x(), s.workspace.min().y(), s.workspace.min().z()});
    e << YAML::Key << "max";
    seq(e, {s.workspace.max().x(), s.workspace.max().y(), s.workspace.max().z()});
    e << YAML::EndMap;
    e << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
    for (const Robot& r : s.robots) {
        e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << r.name;
        const Shape& body = r.model->links()[0].collisions.front();
        if (!r.urdfPath.empty()) {
            e << YAML::Key << "urdf" << YAML::Value << filePath(r.urdfPath, folder);
        } else if (body.type == ShapeType::Mesh && body.mesh) {
            meshKeys(e, *body.mesh, folder);
            if (!body.origin.isApprox(Eigen::Isometry3d::Identity()))
                pose(e, "mesh_pose", body.origin);
        } else {
            shape(e, body);
        }
        color(e, r.color);
        e << YAML::Key << "space" << YAML::Value << r.space.name();
        pose(e, "base", r.base);
        e << YAML::Key << "start";
        if (r.space.kind == SpaceKind::Line)
            seq(e, {r.lineFrom.x(), r.lineFrom.y(), r.lineFrom.z()});
        else
            seq(e, written(r, r.start));
        e << YAML::Key << "goal";
        if (r.space.kind == SpaceKind::Line)
            seq(e, {r.lineTo.x(), r.lineTo.y(), r.lineTo.z()});
        else
            seq(e, written(r, r.goal));
        e << YAML::EndMap;
    }
    e << YAML::EndSeq;
    if (!s.obstacles.empty()) {
        e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
        for (const Obstacle& o : s.obstacles) {
            e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << o.name;
            if (o.shape.type == ShapeType::Mesh && o.shape.mesh)
                meshKeys(e, *o.shape.mesh, folder);
            else
                shape(e, o.shape);
            pose(e, "pose", o.shape.origin);
            color(e, o.shape.color);
            e << YAML::EndMap;
        }
        e << YAML::EndSeq;
    }
    e << YAML::EndMap;
    // The bundles are written as the bundle editor writes them into a file.
    std::string error;
    const std::string bundles = bundlesToYaml(s.bundles, s, &error);
    if (bundles.empty())
        throw std::invalid_argument("sceneToYaml: " + error);
    YAML::Emitter tail;
    tail.SetDoublePrecision(17);
    tail << YAML::BeginMap;
    tail << YAML::Key << "explorer" << YAML::Value << YAML::BeginMap;
    for (const ParameterSpec& spec : parameterTable()) {
        tail << YAML::Key << spec.key << YAML::Value;
        const double v = spec.get(s.params);
        if (spec.type == ParameterSpec::Type::Flag)
            tail << (v != 0.0);
        else
            tail << spec.format(v);  // the shortest text that reads back the same
    }
    tail << YAML::EndMap << YAML::EndMap;
    return std::string(e.c_str()) + "\n" + bundles + tail.c_str() + "\n";
}

std::string bundleToYaml(const BundleSpec& b, const Scene& scene, std::string* error,
                         const std::string& eol, const std::string& indent) {
    const std::string who = "bundle '" + b.name + "'";
    if (b.name.empty())
        return fail(error, "a bundle has no name");
    std::vector<LevelSpec> levels = b.levels;
    const auto full = [&scene](const LevelSpec& l) { return isFullLevel(l, scene); };
    if (!levels.empty() && full(levels.back()) &&
        (levels.size() == 1 || !full(levels[levels.size() - 2])))
        levels.pop_back();  // the loader appends it again
    std::string out = indent + "- name: " + scalar(b.name) + eol;
    out += indent + "  levels:" + (levels.empty() ? " []" : "") + eol;
    const int robots = static_cast<int>(scene.robots.size());
    for (std::size_t k = 0; k < levels.size(); ++k) {
        const std::string where = who + ", level " + std::to_string(k + 1);
        if (levels[k].components.empty())
            return fail(error, where + " has no robots");
        out += indent + "    - [";
        for (std::size_t i = 0; i < levels[k].components.size(); ++i) {
            const ComponentSpec& c = levels[k].components[i];
            if (c.robot < 0 || c.robot >= robots)
                return fail(error, where + " names robot " + std::to_string(c.robot) +
                                       ", which the scene does not have");
            out += (i ? ", " : "") + componentText(c, scene.robots[c.robot]);
        }
        out += "]" + eol;
    }
    // The loader appends the full problem unless the last written level is it.
    const bool appended = levels.empty() || !full(levels.back());
    const std::size_t loaded = levels.size() + (appended ? 1 : 0);
    struct PerLevel {
        const char* key;
        const char* noun;
        const std::vector<int>* values;
    };
    for (const PerLevel& list : {PerLevel{"expected", "counts", &b.expected},
                                 PerLevel{"samples", "budgets", &b.samples}}) {
        const std::vector<int>& values = *list.values;
        if (values.empty())
            continue;
        if (values.size() != loaded)
            return fail(error, who + ": '" + list.key + "' has " + std::to_string(values.size()) +
                                   " " + list.noun + " for " + std::to_string(loaded) + " levels");
        out += indent + "  " + list.key + ": [";
        for (std::size_t i = 0; i < values.size(); ++i)
            out += (i ? ", " : "") + std::to_string(values[i]);
        out += "]" + eol;
    }
    return out;
}

std::string bundlesToYaml(const std::vector<BundleSpec>& bundles, const Scene& scene,
                          std::string* error, const std::string& eol) {
    if (bundles.empty())
        return "bundles: []" + eol;
    std::string out = "bundles:" + eol;
    std::set<std::string> names;
    for (const BundleSpec& b : bundles) {
        if (!b.name.empty() && !names.insert(b.name).second)
            return fail(error, "duplicate bundle name '" + b.name + "'");
        const std::string entry = bundleToYaml(b, scene, error, eol);
        if (entry.empty())
            return {};
        out += entry;
    }
    return out;
}

}  // namespace mex
