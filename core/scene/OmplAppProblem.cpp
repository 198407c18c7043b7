#include "scene/OmplAppProblem.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "scene/IniFile.h"
#include "scene/MeshLoader.h"

namespace fs = std::filesystem;

namespace mex {

namespace {

/// Keys of `[problem]` that OMPL.app reads but a geometric explorer has no
/// use for (goal tolerance, optimization objective): accepted quietly.
const std::set<std::string> kQuietKeys = {"threshold", "objective", "objective.threshold"};

/// Reads one OMPL.app problem, collecting every message before giving up.
class ProblemReader {
  public:
    ProblemReader(const IniFile& ini, const std::string& file, const std::string& baseDir,
                  Diagnostics& d)
        : ini_(ini), file_(file), baseDir_(baseDir), d_(d) {}

    void read(Scene& s);

  private:
    SourceLocation at(int line) const { return {file_, line, 1}; }
    const IniEntry* entry(const std::string& key) const { return ini_.find("problem", key); }
    /// The number under \p key; false (with an error) if it is missing or not a number.
    bool number(const std::string& key, double& out);
    /// A pose of the robot from `prefix.*`: (x, y, yaw) or (x, y, z, qx, qy, qz, qw).
    bool pose(const std::string& prefix, bool spatial, std::vector<double>& out);
    /// The mesh named under \p key, read as OMPL.app reads it; nullptr after an error.
    std::shared_ptr<const TriangleMesh> mesh(const std::string& key);
    /// The workspace from `volume.*`, or from \p world's bounds when no volume is given.
    bool volume(bool spatial, const TriangleMesh* world, Eigen::AlignedBox3d& out);

    const IniFile& ini_;
    std::string file_;
    std::string baseDir_;
    Diagnostics& d_;
    int problemLine_ = 1;
};

bool ProblemReader::number(const std::string& key, double& out) {
    const IniEntry* e = entry(key);
    if (!e) {
        d_.error(at(problemLine_), "[problem] needs the key '" + key + "'");
        return false;
    }
    const char* begin = e->value.c_str();
    char* end = nullptr;
    errno = 0;
    out = std::strtod(begin, &end);
    while (end && *end && std::isspace(static_cast<unsigned char>(*end)))
        ++end;
    if (e->value.empty() || end == begin || *end != '\0' || errno == ERANGE ||
        !std::isfinite(out)) {
        d_.error(at(e->line), "key '" + key + "': '" + e->value + "' is not a number");
        return false;
    }
    return true;
}

bool ProblemReader::pose(const std::string& prefix, bool spatial, std::vector<double>& out) {
    const std::vector<std::string> keys =
        spatial ? std::vector<std::string>{"x", "y", "z", "axis.x", "axis.y", "axis.z", "theta"}
                : std::vector<std::string>{"x", "y", "theta"};
    std::vector<double> v(keys.size());
    bool ok = true;
    for (std::size_t i = 0; i < keys.size(); ++i)
        ok = number(prefix + "." + keys[i], v[i]) && ok;
    if (!ok)
        return false;
    if (!spatial) {
        out = v;
        return true;
    }
    const Eigen::Vector3d axis(v[3], v[4], v[5]);
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    if (axis.norm() > 1e-12) {
        q = Eigen::Quaterniond(Eigen::AngleAxisd(v[6], axis.normalized()));
    } else if (std::abs(v[6]) > 1e-12) {
        d_.error(at(entry(prefix + ".axis.x")->line),
                 "'" + prefix + ".axis' is the zero vector, so it names no rotation by '" + prefix +
                     ".theta'");
        return false;
    }
    out = {v[0], v[1], v[2], q.x(), q.y(), q.z(), q.w()};
    return true;
}

std::shared_ptr<const TriangleMesh> ProblemReader::mesh(const std::string& key) {
    const IniEntry* e = entry(key);
    if (!e) {
        d_.error(at(problemLine_), "[problem] needs the key '" + key + "' (a mesh file)");
        return nullptr;
    }
    if (e->value.empty()) {
        d_.error(at(e->line), "key '" + key + "' names no file");
        return nullptr;
    }
    const fs::path p(e->value);
    const std::string path = p.is_absolute() ? p.string() : (fs::path(baseDir_) / p).string();
    std::string error;
    auto m = loadMesh(path, Eigen::Vector3d::Ones(), &error, MeshAxes::Assimp);
    if (!m)
        d_.error(at(e->line), "key '" + key + "': " + error);
    return m;
}

bool ProblemReader::volume(bool spatial, const TriangleMesh* world, Eigen::AlignedBox3d& out) {
    const std::vector<std::string> axes =
        spatial ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"x", "y"};
    std::vector<std::string> present;
    for (const char* side : {"min", "max"})
        for (const std::string& a : axes)
            if (entry(std::string("volume.") + side + "." + a))
                present.push_back(std::string("volume.") + side + "." + a);
    if (present.empty()) {
        // OMPL.app infers the bounds from the environment's vertices.
        if (!world || world->vertices.empty()) {
            d_.error(at(problemLine_),
                     "[problem] has no 'volume.*' bounds and no 'world' to "
                     "infer them from");
            return false;
        }
        out.setEmpty();
        for (const Eigen::Vector3d& v : world->vertices)
            out.extend(v);
        return true;
    }
    bool ok = true;
    Eigen::Vector3d lo = out.min(), hi = out.max();
    for (std::size_t i = 0; i < axes.size(); ++i) {
        ok = number("volume.min." + axes[i], lo[i]) && ok;
        ok = number("volume.max." + axes[i], hi[i]) && ok;
    }
    if (!ok)
        return false;
    for (std::size_t i = 0; i < axes.size(); ++i)
        if (!(lo[i] < hi[i])) {
            d_.error(at(entry("volume.max." + axes[i])->line),
                     "'volume.max." + axes[i] + "' must exceed 'volume.min." + axes[i] + "'");
            ok = false;
        }
    out = Eigen::AlignedBox3d(lo, hi);
    return ok;
}

void ProblemReader::read(Scene& s) {
    const IniSection* problem = ini_.section("problem");
    if (!problem) {
        d_.error(at(1), "an OMPL.app problem file needs a [problem] section");
        return;
    }
    problemLine_ = problem->line;
    for (const IniSection& sec : ini_.sections)
        if (sec.name != "problem" && sec.name != "benchmark" && sec.name != "planner")
            d_.warning(at(sec.line), "section [" + sec.name + "] is not read");
    const bool spatial =
        entry("start.z") || entry("goal.z") || entry("start.axis.x") || entry("goal.axis.x");
    std::set<std::string> known = {"name", "robot", "world"};
    for (const char* side : {"start", "goal"})
        for (const char* k : {"x", "y", "theta"})
            known.insert(std::string(side) + "." + k);
    for (const char* side : {"min", "max"})
        for (const char* a : {"x", "y"})
            known.insert(std::string("volume.") + side + "." + a);
    if (spatial)
        for (const std::string k :
             {"start.z", "goal.z", "start.axis.x", "start.axis.y", "start.axis.z", "goal.axis.x",
              "goal.axis.y", "goal.axis.z", "volume.min.z", "volume.max.z"})
            known.insert(k);
    for (const IniEntry& e : ini_.entries)
        if (e.section == "problem" && !known.count(e.key) && !kQuietKeys.count(e.key))
            d_.warning(at(e.line), "key '" + e.key + "' in [problem] is not read");

    if (const IniEntry* n = entry("name"); n && !n->value.empty())
        s.name = n->value;
    auto robotMesh = mesh("robot");
    std::shared_ptr<const TriangleMesh> worldMesh;
    if (entry("world"))
        worldMesh = mesh("world");
    std::vector<double> start, goal;
    const bool startOk = pose("start", spatial, start);
    const bool goalOk = pose("goal", spatial, goal);
    Eigen::AlignedBox3d box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const bool boxOk = volume(spatial, worldMesh.get(), box);
    if (!robotMesh || !startOk || !goalOk || !boxOk)
        return;

    // OMPL.app moves the robot by the mean of its vertices; planar robots keep
    // their height. Ours is the robot's frame at that mean, raised by the
    // height of it for planar ones: the same placement (a turn about z leaves
    // heights alone), and the root's origin inside the robot, where the
    // inscribed disk of a bundle's proxy is centred.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : robotMesh->vertices)
        centre += v;
    centre /= static_cast<double>(robotMesh->vertices.size());
    Eigen::Isometry3d mounting = Eigen::Isometry3d::Identity();
    if (!spatial)
        mounting.translation().z() = centre.z();
    Shape body;
    body.type = ShapeType::Mesh;
    body.mesh = robotMesh;
    body.origin = Eigen::Translation3d(-centre);

    if (!spatial) {
        // The plane's bounds come from the file; the height holds robot and world.
        Eigen::AlignedBox3d height;
        for (const Eigen::Vector3d& v : robotMesh->vertices)
            height.extend(mounting * (v - centre));
        if (worldMesh)
            for (const Eigen::Vector3d& v : worldMesh->vertices)
                height.extend(v);
        double lo = height.min().z(), hi = height.max().z();
        if (hi - lo < 1e-9) {
            const double pad = 0.05 * (box.max() - box.min()).head<2>().maxCoeff();
            lo -= pad;
            hi += pad;
        }
        box.min().z() = lo;
        box.max().z() = hi;
    }
    const int dims = spatial ? 3 : 2;
    for (const auto& [side, q] :
         {std::pair<const char*, const std::vector<double>*>{"start", &start}, {"goal", &goal}})
        for (int i = 0; i < dims; ++i)
            if ((*q)[i] < box.min()[i] || (*q)[i] > box.max()[i]) {
                const std::string key = std::string(side) + "." + "xyz"[i];
                d_.error(at(entry(key)->line), "'" + key + "' lies outside the volume");
                return;
            }
    s.workspace = box;

    Robot robot;
    robot.name = "robot";
    robot.color = {0.9f, 0.3f, 0.15f, 1.0f};
    body.color = robot.color;
    robot.model = std::make_shared<RobotModel>(RobotModel::singleBody(robot.name, body));
    robot.space = SpaceSpec{spatial ? SpaceKind::SE3 : SpaceKind::SE2, 0};
    robot.base = mounting;
    robot.start = start;
    robot.goal = goal;
    robot.where = at(entry("robot")->line);
    s.robots.push_back(std::move(robot));
    if (worldMesh) {
        Obstacle world;
        world.name = "world";
        world.shape.type = ShapeType::Mesh;
        world.shape.mesh = worldMesh;
        world.shape.color = {0.55f, 0.55f, 0.6f, 1.0f};
        world.shape.hasColor = true;
        world.where = at(entry("world")->line);
        s.obstacles.push_back(std::move(world));
    }
    s.bundles.push_back(s.fullBundle());
}

}  // namespace

bool isOmplAppProblem(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".cfg";
}

Scene loadOmplAppProblemFromString(const std::string& text, const std::string& name,
                                   const std::string& baseDir, Diagnostics& diagnostics) {
    Diagnostics local;
    Scene scene;
    scene.path = name;
    scene.contentHash = contentHash(text);
    scene.name = fs::path(name).stem().string();
    const IniFile ini = readIni(text, name, local);
    ProblemReader(ini, name, baseDir, local).read(scene);
    diagnostics.append(local);
    if (local.hasErrors())
        throw LoadError(local);
    return scene;
}

}  // namespace mex
