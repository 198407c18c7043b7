#include "scene/ShapeReader.h"

namespace mex {

Eigen::Isometry3d fromXyzRpy(const std::vector<double>& xyz, const std::vector<double>& rpy) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (xyz.size() == 3)
        T.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    if (rpy.size() == 3)
        T.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
    return T;
}

bool readPose(YamlReader& r, const YAML::Node& n, const std::string& what, Eigen::Isometry3d& out) {
    if (!r.checkMap(n, what, {"xyz", "rpy"}))
        return false;
    std::vector<double> xyz{0, 0, 0}, rpy{0, 0, 0};
    bool ok = true;
    if (n["xyz"])
        ok = r.vector(n["xyz"], "xyz", xyz, {3}) && ok;
    if (n["rpy"])
        ok = r.vector(n["rpy"], "rpy", rpy, {3}) && ok;
    out = fromXyzRpy(xyz, rpy);
    return ok;
}

bool readColor(YamlReader& r, const YAML::Node& n, Color& c) {
    std::vector<double> v;
    if (!r.vector(n, "color", v, {3, 4}))
        return false;
    for (double x : v)
        if (x < 0.0 || x > 1.0) {
            r.error(n, "'color' components must lie in [0, 1]");
            return false;
        }
    c = {float(v[0]), float(v[1]), float(v[2]), v.size() == 4 ? float(v[3]) : 1.0f};
    return true;
}

bool readShape(YamlReader& r, const YAML::Node& n, const std::string& what, Shape& s) {
    if (!r.checkMap(n, what, {"type", "radius", "length", "height", "size"}))
        return false;
    if (!n["type"]) {
        r.error(n, what + " needs a 'type' (disk, sphere, box, cylinder or capsule)");
        return false;
    }
    const std::string type = n["type"].Scalar();
    auto need = [&](const char* key, double& out) {
        if (!n[key]) {
            r.error(n, what + " of type " + type + " needs '" + key + "'");
            return false;
        }
        return r.positive(n[key], key, out);
    };
    if (type == "sphere") {
        s.type = ShapeType::Sphere;
        return need("radius", s.radius);
    }
    if (type == "disk") {
        s.type = ShapeType::Disk;
        s.length = 0.1;
        bool ok = need("radius", s.radius);
        if (n["height"])
            ok = r.positive(n["height"], "height", s.length) && ok;
        return ok;
    }
    if (type == "cylinder" || type == "capsule") {
        s.type = type == "cylinder" ? ShapeType::Cylinder : ShapeType::Capsule;
        const bool ok = need("radius", s.radius);
        return need("length", s.length) && ok;
    }
    if (type == "box") {
        s.type = ShapeType::Box;
        std::vector<double> size;
        if (!n["size"]) {
            r.error(n, what + " of type box needs 'size'");
            return false;
        }
        if (!r.vector(n["size"], "size", size, {3}))
            return false;
        for (double v : size)
            if (v <= 0.0) {
                r.error(n["size"], "'size' entries must be positive");
                return false;
            }
        s.size = Eigen::Vector3d(size[0], size[1], size[2]);
        return true;
    }
    r.error(n["type"],
            "unknown shape type '" + type + "' (expected disk, sphere, box, cylinder or capsule)");
    return false;
}

}  // namespace mex
