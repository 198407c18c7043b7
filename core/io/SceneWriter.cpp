#include "io/SceneWriter.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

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

}  // namespace

std::string sceneToYaml(const Scene& s) {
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
        if (r.urdfPath.empty())
            shape(e, r.model->links()[0].collisions.front());
        else
            e << YAML::Key << "urdf" << YAML::Value << r.urdfPath;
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
            if (o.shape.type == ShapeType::Mesh)
                e << YAML::Key << "mesh" << YAML::Value << o.shape.mesh->path;
            else
                shape(e, o.shape);
            pose(e, "pose", o.shape.origin);
            color(e, o.shape.color);
            e << YAML::EndMap;
        }
        e << YAML::EndSeq;
    }
    e << YAML::Key << "bundles" << YAML::Value << YAML::BeginSeq;
    for (const BundleSpec& b : s.bundles) {
        e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << b.name << YAML::Key << "levels"
          << YAML::Value << YAML::BeginSeq;
        for (const LevelSpec& l : b.levels) {
            e << YAML::BeginSeq;
            for (const ComponentSpec& c : l.components) {
                e << YAML::Flow << YAML::BeginMap << YAML::Key << "robot" << YAML::Value
                  << s.robots[c.robot].name;
                e << YAML::Key << "geometry" << YAML::Value;
                switch (c.geometry.kind) {
                    case GeometrySpec::Kind::Full:
                        e << "full";
                        break;
                    case GeometrySpec::Kind::Sphere:
                        if (c.geometry.radius > 0)
                            e << YAML::Flow << YAML::BeginMap << YAML::Key << "sphere"
                              << YAML::Value << c.geometry.radius << YAML::EndMap;
                        else
                            e << "sphere";
                        break;
                    case GeometrySpec::Kind::Links:
                        e << YAML::Flow << YAML::BeginMap << YAML::Key << "links" << YAML::Value
                          << c.geometry.links << YAML::EndMap;
                        break;
                }
                e << YAML::Key << "space" << YAML::Value << c.space.name() << YAML::EndMap;
            }
            e << YAML::EndSeq;
        }
        e << YAML::EndSeq;
        for (const auto& [key, values] :
             {std::pair{"expected", &b.expected}, std::pair{"samples", &b.samples}}) {
            if (values->empty())
                continue;
            e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
            for (int v : *values)
                e << v;
            e << YAML::EndSeq;
        }
        e << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::Key << "explorer" << YAML::Value << YAML::BeginMap;
    for (const ParameterSpec& spec : parameterTable()) {
        e << YAML::Key << spec.key << YAML::Value;
        const double v = spec.get(s.params);
        if (spec.type == ParameterSpec::Type::Flag)
            e << (v != 0.0);
        else
            e << spec.format(v);  // the shortest text that reads back the same
    }
    e << YAML::EndMap;
    e << YAML::EndMap;
    return std::string(e.c_str()) + "\n";
}

}  // namespace mex
