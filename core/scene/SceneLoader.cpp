#include "scene/SceneLoader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "bundle/FiberBundle.h"
#include "scene/MeshLoader.h"
#include "scene/UrdfLoader.h"

namespace fs = std::filesystem;

namespace mex {

namespace {

/// Reads YAML nodes while recording every problem with its file position.
class Reader {
  public:
    Reader(std::string file, std::string baseDir, Diagnostics& d)
        : file_(std::move(file)), baseDir_(std::move(baseDir)), d_(d) {}

    SourceLocation at(const YAML::Node& n) const {
        if (!n.IsDefined())
            return {file_, 0, 0};
        const YAML::Mark m = n.Mark();
        if (m.line < 0)
            return {file_, 0, 0};
        return {file_, m.line + 1, m.column + 1};
    }
    void error(const YAML::Node& n, const std::string& msg) { d_.error(at(n), msg); }
    void warning(const YAML::Node& n, const std::string& msg) { d_.warning(at(n), msg); }
    bool failed() const { return d_.hasErrors(); }
    Diagnostics& diagnostics() { return d_; }

    /// Checks that \p n is a map with only \p allowed keys.
    bool checkMap(const YAML::Node& n, const std::string& what,
                  const std::set<std::string>& allowed) {
        if (!n.IsMap()) {
            error(n, what + " must be a map");
            return false;
        }
        for (const auto& kv : n) {
            const std::string key = kv.first.Scalar();
            if (!allowed.count(key)) {
                std::string list;
                for (const auto& a : allowed)
                    list += (list.empty() ? "" : ", ") + a;
                error(kv.first,
                      "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
            }
        }
        return true;
    }

    bool number(const YAML::Node& n, const std::string& field, double& out) {
        if (!n.IsScalar()) {
            error(n, "'" + field + "' must be a number");
            return false;
        }
        try {
            out = n.as<double>();
        } catch (const YAML::Exception&) {
            error(n, "'" + field + "' must be a number, got '" + n.Scalar() + "'");
            return false;
        }
        if (!std::isfinite(out)) {
            error(n, "'" + field + "' must be finite");
            return false;
        }
        return true;
    }
    bool positive(const YAML::Node& n, const std::string& field, double& out) {
        if (!number(n, field, out))
            return false;
        if (out <= 0.0) {
            error(n, "'" + field + "' must be positive, got " + n.Scalar());
            return false;
        }
        return true;
    }
    bool integer(const YAML::Node& n, const std::string& field, long& out) {
        double v = 0;
        if (!number(n, field, v))
            return false;
        if (v != std::floor(v)) {
            error(n, "'" + field + "' must be a whole number, got " + n.Scalar());
            return false;
        }
        out = static_cast<long>(v);
        return true;
    }
    bool string(const YAML::Node& n, const std::string& field, std::string& out) {
        if (!n.IsScalar() || n.Scalar().empty()) {
            error(n, "'" + field + "' must be a non-empty string");
            return false;
        }
        out = n.Scalar();
        return true;
    }
    /// A list of numbers whose length is one of \p lengths (empty: any).
    bool vector(const YAML::Node& n, const std::string& field, std::vector<double>& out,
                const std::vector<size_t>& lengths = {}) {
        if (!n.IsSequence()) {
            error(n, "'" + field + "' must be a list of numbers");
            return false;
        }
        out.clear();
        bool ok = true;
        for (const auto& e : n) {
            double v = 0;
            ok = number(e, field, v) && ok;
            out.push_back(v);
        }
        if (!ok)
            return false;
        if (!lengths.empty()) {
            bool match = false;
            std::string want;
            for (size_t l : lengths) {
                match = match || out.size() == l;
                want += (want.empty() ? "" : " or ") + std::to_string(l);
            }
            if (!match) {
                error(n, "'" + field + "' must have " + want + " numbers, got " +
                             std::to_string(out.size()));
                return false;
            }
        }
        return true;
    }
    std::string resolve(const std::string& p) const {
        fs::path path(p);
        return path.is_absolute() ? p : (fs::path(baseDir_) / path).lexically_normal().string();
    }

  private:
    std::string file_;
    std::string baseDir_;
    Diagnostics& d_;
};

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

bool readPose(Reader& r, const YAML::Node& n, const std::string& what, Eigen::Isometry3d& out) {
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

bool readColor(Reader& r, const YAML::Node& n, Color& c) {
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

/// Reads a primitive `shape:` map.
bool readShape(Reader& r, const YAML::Node& n, const std::string& what, Shape& s) {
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

/// Names of what a configuration of \p space is written as in the scene file.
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

class SceneParser {
  public:
    SceneParser(Reader& r, Scene& s) : r_(r), s_(s) {}

    void parse(const YAML::Node& root) {
        if (!r_.checkMap(root, "the scene",
                         {"name", "workspace", "robots", "obstacles", "bundles", "explorer"}))
            return;
        if (root["name"])
            r_.string(root["name"], "name", s_.name);
        if (root["workspace"])
            workspace(root["workspace"]);
        if (root["explorer"])
            explorer(root["explorer"]);
        if (!root["robots"] || !root["robots"].IsSequence() || root["robots"].size() == 0) {
            r_.error(root["robots"] ? root["robots"] : root,
                     "the scene needs a non-empty list 'robots'");
        } else {
            for (const auto& n : root["robots"])
                robot(n);
        }
        if (root["obstacles"]) {
            if (!root["obstacles"].IsSequence())
                r_.error(root["obstacles"], "'obstacles' must be a list");
            else
                for (const auto& n : root["obstacles"])
                    obstacle(n);
        }
        if (root["bundles"] && !r_.failed()) {
            if (!root["bundles"].IsSequence())
                r_.error(root["bundles"], "'bundles' must be a list");
            else
                for (const auto& n : root["bundles"])
                    bundle(n);
        }
        if (s_.bundles.empty() && !s_.robots.empty())
            s_.bundles.push_back(s_.fullBundle());
    }

  private:
    void workspace(const YAML::Node& n) {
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

    void explorer(const YAML::Node& n) {
        if (!r_.checkMap(n, "explorer",
                         {"minima", "budget", "samples", "visibility", "bias", "perturbation",
                          "seed", "resolution"}))
            return;
        ExplorerParams& p = s_.params;
        long v = 0;
        if (n["minima"] && r_.integer(n["minima"], "minima", v)) {
            if (v < 1)
                r_.error(n["minima"], "'minima' must be at least 1");
            p.minimaPerExpansion = static_cast<int>(v);
        }
        if (n["budget"] && r_.number(n["budget"], "budget", p.budgetSeconds) && p.budgetSeconds < 0)
            r_.error(n["budget"], "'budget' must not be negative");
        if (n["samples"] && r_.integer(n["samples"], "samples", v)) {
            if (v < 0)
                r_.error(n["samples"], "'samples' must not be negative");
            p.budgetSamples = static_cast<int>(v);
        }
        if (n["visibility"])
            r_.positive(n["visibility"], "visibility", p.visibilityFactor);
        if (n["bias"])
            r_.positive(n["bias"], "bias", p.biasFactor);
        if (n["perturbation"])
            r_.positive(n["perturbation"], "perturbation", p.perturbationFactor);
        if (n["resolution"] && r_.positive(n["resolution"], "resolution", p.resolution) &&
            p.resolution > 0.5)
            r_.error(n["resolution"],
                     "'resolution' is a fraction of the space's extent and must be at most 0.5");
        if (n["seed"] && r_.integer(n["seed"], "seed", v)) {
            if (v < 0)
                r_.error(n["seed"], "'seed' must not be negative");
            p.seed = static_cast<unsigned>(v);
        }
    }

    bool uniqueName(const YAML::Node& n, const std::string& name) {
        if (!names_.insert(name).second) {
            r_.error(n, "duplicate name '" + name + "'");
            return false;
        }
        return true;
    }

    void robot(const YAML::Node& n) {
        if (!r_.checkMap(n, "robot",
                         {"name", "shape", "urdf", "space", "base", "start", "goal", "color"}))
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
        if (n["shape"] && n["urdf"]) {
            r_.error(n["urdf"], what + " has both 'shape' and 'urdf'; give one");
            return;
        }
        if (n["shape"]) {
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
            r_.error(n, what + " needs a 'shape' or a 'urdf'");
            return;
        }
        if (!n["space"]) {
            r_.error(
                n,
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
                                         std::to_string(space->joints) +
                                         " joints but the robot has " + std::to_string(dof));
                return;
            }
        } else if (dof != 0) {
            r_.error(n["space"], what + " has " + std::to_string(dof) + " joints; space " +
                                     space->name() + " has none (use " + space->name() + "xR" +
                                     std::to_string(dof) + ")");
            return;
        }
        if (space->kind == SpaceKind::SO2n && !rb.model->allContinuous()) {
            r_.error(n["space"],
                     what + ": SO2^n needs continuous joints; use R" + std::to_string(dof));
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

    /// Reads a start or goal and checks it against the workspace and joint limits.
    bool configuration(const YAML::Node& n, const std::string& field, Robot& rb,
                       std::vector<double>& out) {
        const SpaceSpec& s = rb.space;
        std::vector<double> w;
        if (s.kind == SpaceKind::Line) {
            if (!r_.vector(n, field, w, {2, 3}))
                return false;
            const Eigen::Vector3d p(w[0], w[1], w.size() == 3 ? w[2] : rb.base.translation().z());
            if (!s_.workspace.contains(p)) {
                r_.error(n,
                         "'" + field + "' of robot '" + rb.name + "' lies outside the workspace");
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
                                "' lies outside the workspace (coordinate " +
                                std::to_string(i + 1) + ")");
                return false;
            }
        const size_t first = writtenLength(s) - static_cast<size_t>(std::max(0, s.joints));
        const auto& model = *rb.model;
        for (int k = 0; k < std::max(0, s.joints); ++k) {
            const Joint& J = model.joints()[model.activeJoints()[k]];
            const double v = w[first + k];
            if (J.type != JointType::Continuous && (v < J.lower - 1e-9 || v > J.upper + 1e-9)) {
                std::ostringstream m;
                m << "'" << field << "' of robot '" << rb.name << "': joint '" << J.name
                  << "' value " << v << " is outside its limits [" << J.lower << ", " << J.upper
                  << "]";
                r_.error(n, m.str());
                return false;
            }
        }
        out = toFlat(s, w);
        return true;
    }

    void obstacle(const YAML::Node& n) {
        if (!r_.checkMap(n, "obstacle", {"name", "shape", "mesh", "scale", "pose", "color"}))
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
            std::string file;
            if (!r_.string(n["mesh"], "mesh", file))
                return;
            std::vector<double> scale{1, 1, 1};
            if (n["scale"] && !r_.vector(n["scale"], "scale", scale, {3}))
                return;
            std::string err;
            o.shape.type = ShapeType::Mesh;
            o.shape.mesh =
                loadMesh(r_.resolve(file), Eigen::Vector3d(scale[0], scale[1], scale[2]), &err);
            if (!o.shape.mesh) {
                r_.error(n["mesh"], what + ": " + err);
                return;
            }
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

    void bundle(const YAML::Node& n) {
        if (!r_.checkMap(n, "bundle", {"name", "levels", "expected", "samples"}))
            return;
        BundleSpec b;
        b.where = r_.at(n);
        if (!n["name"] || !r_.string(n["name"], "name", b.name)) {
            if (!n["name"])
                r_.error(n, "bundle needs a 'name'");
            return;
        }
        for (const auto& other : s_.bundles)
            if (other.name == b.name) {
                r_.error(n["name"], "duplicate bundle name '" + b.name + "'");
                return;
            }
        if (!n["levels"] || !n["levels"].IsSequence()) {
            r_.error(n["levels"] ? n["levels"] : n,
                     "bundle '" + b.name + "' needs a list 'levels'");
            return;
        }
        int index = 0;
        for (const auto& ln : n["levels"]) {
            ++index;
            LevelSpec level;
            level.where = r_.at(ln);
            const std::string what =
                "level " + std::to_string(index) + " of bundle '" + b.name + "'";
            if (!ln.IsSequence() || ln.size() == 0) {
                r_.error(ln, what + " must be a non-empty list of robots");
                return;
            }
            for (const auto& cn : ln)
                if (!component(cn, what, level))
                    return;
            b.levels.push_back(level);
        }
        // The full problem closes every sequence; users list only the simplifications.
        const BundleSpec full = s_.fullBundle();
        if (b.levels.empty() || !sameAsFull(b.levels.back()))
            b.levels.push_back(full.levels.front());
        if (n["expected"] &&
            !wholeNumbers(n["expected"], "expected", "minima", b.levels.size(), 0, b.expected))
            return;
        if (n["samples"] &&
            !wholeNumbers(n["samples"], "samples", "samples", b.levels.size(), 1, b.samples))
            return;
        validateBundle(s_, b, r_.diagnostics());
        s_.bundles.push_back(std::move(b));
    }

    /// One whole number of \p what per level, each at least \p least.
    bool wholeNumbers(const YAML::Node& n, const std::string& field, const std::string& what,
                      size_t levels, int least, std::vector<int>& out) {
        std::vector<double> values;
        if (!r_.vector(n, field, values, {levels}))
            return false;
        for (double v : values) {
            if (v < least || v != std::floor(v) || v > 1e9) {
                r_.error(n, "'" + field + "' holds whole numbers of " + what + " per level" +
                                (least > 0 ? ", each at least " + std::to_string(least) : ""));
                return false;
            }
            out.push_back(static_cast<int>(v));
        }
        return true;
    }

    bool sameAsFull(const LevelSpec& l) const {
        if (l.components.size() != s_.robots.size())
            return false;
        for (const auto& c : l.components)
            if (c.geometry.kind != GeometrySpec::Kind::Full || c.space != s_.robots[c.robot].space)
                return false;
        return true;
    }

    bool component(const YAML::Node& cn, const std::string& what, LevelSpec& level) {
        ComponentSpec c;
        c.where = r_.at(cn);
        // Never assign one YAML::Node to another: yaml-cpp's operator= rewrites
        // the referenced node in place.
        if (!cn.IsScalar()) {
            if (!r_.checkMap(cn, "component of " + what, {"robot", "geometry", "space"}))
                return false;
            if (!cn["robot"]) {
                r_.error(cn, "component of " + what + " needs a 'robot'");
                return false;
            }
        }
        const YAML::Node nameNode = cn.IsScalar() ? cn : cn["robot"];
        std::string robotName;
        if (!r_.string(nameNode, "robot", robotName))
            return false;
        c.robot = s_.robotIndex(robotName);
        if (c.robot < 0) {
            r_.error(nameNode, what + " names robot '" + robotName + "', which does not exist");
            return false;
        }
        for (const auto& other : level.components)
            if (other.robot == c.robot) {
                r_.error(nameNode, what + " names robot '" + robotName + "' twice");
                return false;
            }
        const Robot& rb = s_.robots[c.robot];
        c.space = rb.space;
        if (cn.IsMap() && cn["geometry"] && !geometry(cn["geometry"], what, c))
            return false;
        if (cn.IsMap() && cn["space"]) {
            auto sp = SpaceSpec::parse(cn["space"].Scalar());
            if (!sp) {
                r_.error(cn["space"], what + ": unknown space '" + cn["space"].Scalar() + "'");
                return false;
            }
            if (sp->joints < 0)
                sp->joints = c.geometry.kind == GeometrySpec::Kind::Links ? c.geometry.links
                                                                          : rb.model->dof();
            if ((sp->kind == SpaceKind::R2 || sp->kind == SpaceKind::R3) &&
                rb.space.kind == SpaceKind::Rn)
                sp = SpaceSpec{SpaceKind::Rn, sp->reals()};  // joints of a chain, not a position
            c.space = *sp;
        } else if (c.geometry.kind != GeometrySpec::Kind::Full) {
            r_.error(cn,
                     what + ": robot '" + robotName + "' with reduced geometry needs a 'space'");
            return false;
        }
        // Keep the components in robot order so every level lays out its state alike.
        auto pos = level.components.begin();
        while (pos != level.components.end() && pos->robot < c.robot)
            ++pos;
        level.components.insert(pos, c);
        return true;
    }

    bool geometry(const YAML::Node& g, const std::string& what, ComponentSpec& c) {
        if (g.IsScalar()) {
            const std::string k = g.Scalar();
            if (k == "full")
                c.geometry.kind = GeometrySpec::Kind::Full;
            else if (k == "sphere")
                c.geometry.kind = GeometrySpec::Kind::Sphere;
            else {
                r_.error(g, what + ": unknown geometry '" + k +
                                "' (expected full, sphere, {sphere: R} or {links: K})");
                return false;
            }
            return true;
        }
        if (!r_.checkMap(g, "geometry of " + what, {"sphere", "links"}))
            return false;
        if (g["sphere"]) {
            c.geometry.kind = GeometrySpec::Kind::Sphere;
            return r_.positive(g["sphere"], "sphere", c.geometry.radius);
        }
        if (g["links"]) {
            long k = 0;
            if (!r_.integer(g["links"], "links", k))
                return false;
            if (k < 0) {
                r_.error(g["links"], "'links' must not be negative");
                return false;
            }
            c.geometry.kind = GeometrySpec::Kind::Links;
            c.geometry.links = static_cast<int>(k);
            return true;
        }
        r_.error(g, what + ": geometry map needs 'sphere' or 'links'");
        return false;
    }

    Reader& r_;
    Scene& s_;
    std::set<std::string> names_;
};

}  // namespace

Scene loadSceneFromString(const std::string& text, const std::string& name,
                          const std::string& baseDir, Diagnostics& diagnostics) {
    Diagnostics local;
    Reader reader(name, baseDir, local);
    Scene scene;
    scene.path = name;
    scene.contentHash = contentHash(text);
    scene.name = fs::path(name).stem().string();
    try {
        const YAML::Node root = YAML::Load(text);
        if (!root || root.IsNull()) {
            local.error({name, 1, 1}, "the scene file is empty");
        } else {
            SceneParser(reader, scene).parse(root);
        }
    } catch (const YAML::ParserException& e) {
        local.error({name, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
    } catch (const YAML::Exception& e) {
        local.error({name, e.mark.line + 1, e.mark.column + 1},
                    std::string("YAML error: ") + e.msg);
    } catch (const std::exception& e) {
        // Whatever a library throws on strange input becomes a message, not a crash.
        local.error({name, 0, 0}, std::string("cannot read the scene: ") + e.what());
    }
    for (const auto& d : local.all()) {
        if (d.severity == Diagnostic::Severity::Error)
            diagnostics.error(d.where, d.message);
        else
            diagnostics.warning(d.where, d.message);
    }
    if (local.hasErrors())
        throw LoadError(local);
    return scene;
}

Scene loadScene(const std::string& path, Diagnostics& diagnostics) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        Diagnostics d;
        d.error({path, 0, 0}, "cannot open scene file");
        throw LoadError(d);
    }
    std::stringstream ss;
    ss << in.rdbuf();
    const fs::path dir = fs::absolute(path).parent_path();
    return loadSceneFromString(ss.str(), path, dir.string(), diagnostics);
}

}  // namespace mex
