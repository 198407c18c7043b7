#include "bench/Fidelity.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "exploration/Exploration.h"
#include "minima/PathOptimizer.h"

namespace mex {

namespace {

/// Planar position of every component at level configuration \p x.
std::vector<Eigen::Vector2d> positions(const Scene& scene, const Level& level,
                                       const std::vector<double>& x) {
    std::vector<Eigen::Vector2d> out;
    for (const LevelComponent& c : level.components)
        out.push_back(c.rootPose(scene, x.data()).translation().head<2>());
    return out;
}

/// Calls \p f with the planar positions of every component along \p path,
/// densified by straight lines (64 steps a segment), so that no step turns
/// a relative vector by more than a fraction of pi nor skips a crossing.
void alongPath(const Scene& scene, const Level& level, const Path& path,
               const std::function<void(const std::vector<Eigen::Vector2d>&)>& f) {
    const int steps = 64;
    for (size_t k = 1; k < path.size(); ++k)
        for (int s = 1; s <= steps; ++s) {
            std::vector<double> x(path[k].size());
            const double t = static_cast<double>(s) / steps;
            for (size_t d = 0; d < x.size(); ++d)
                x[d] = (1 - t) * path[k - 1][d] + t * path[k][d];
            f(positions(scene, level, x));
        }
}

/// Signed angle from \p a to \p b.
double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

bool round(const Shape& s) {
    return s.type == ShapeType::Cylinder || s.type == ShapeType::Sphere ||
           s.type == ShapeType::Disk;
}

/// disk1 ... diskk.
std::vector<std::string> disks(int k) {
    std::vector<std::string> out;
    for (int i = 1; i <= k; ++i)
        out.push_back("disk" + std::to_string(i));
    return out;
}

/// Where the lines of the first two components cross, from their positions
/// at the ends of \p path; false when they are parallel.
bool crossing(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to,
              Eigen::Vector2d* point) {
    if (from.size() < 2)
        return false;
    const Eigen::Vector2d d0 = to[0] - from[0], d1 = to[1] - from[1];
    const double det = d0.x() * -d1.y() + d1.x() * d0.y();
    if (std::abs(det) < 1e-12)
        return false;
    const Eigen::Vector2d r = from[1] - from[0];
    const double t = (r.x() * -d1.y() + d1.x() * r.y()) / det;
    *point = from[0] + t * d0;
    return true;
}

}  // namespace

std::string passingWord(const Scene& scene, const Level& level, const Path& path) {
    if (path.empty())
        return {};
    const std::vector<Eigen::Vector2d> from = positions(scene, level, path.front());
    const std::vector<Eigen::Vector2d> to = positions(scene, level, path.back());
    Eigen::Vector2d centre;
    if (!crossing(from, to, &centre))
        return {};
    const size_t n = from.size();
    // Past the crossing: on the goal's side of the point, along the segment.
    auto past = [&](const std::vector<Eigen::Vector2d>& p, size_t i) {
        return (p[i] - centre).dot(to[i] - from[i]) > 0.0;
    };
    std::vector<bool> side(n);
    for (size_t i = 0; i < n; ++i)
        side[i] = past(from, i);
    std::vector<std::pair<size_t, bool>> word;  // robot, crossed forward
    alongPath(scene, level, path, [&](const std::vector<Eigen::Vector2d>& now) {
        for (size_t i = 0; i < n; ++i) {
            if (past(now, i) == side[i])
                continue;
            side[i] = !side[i];
            if (!word.empty() && word.back().first == i && word.back().second != side[i])
                word.pop_back();  // crossed and went straight back: no event
            else
                word.emplace_back(i, side[i]);
        }
    });
    std::string out;
    for (const auto& [i, forward] : word)
        out += (out.empty() ? "" : " ") + scene.robots[level.components[i].robot].name +
               (forward ? "+" : "-");
    return out;
}

std::vector<std::string> everyPassingWord(const std::vector<std::string>& names, int backups) {
    const size_t k = names.size();
    const size_t longest = k + 2 * static_cast<size_t>(std::max(backups, 0));
    std::vector<std::string> out;
    std::vector<bool> past(k, false);
    std::vector<size_t> walk;
    // Depth first over walks on the k-cube that never undo the last step.
    std::function<void()> extend = [&] {
        if (std::all_of(past.begin(), past.end(), [](bool b) { return b; })) {
            std::string w;
            std::vector<bool> p(k, false);
            for (size_t i : walk) {
                p[i] = !p[i];
                w += (w.empty() ? "" : " ") + names[i] + (p[i] ? "+" : "-");
            }
            out.push_back(w);
        }
        if (walk.size() == longest)
            return;
        for (size_t i = 0; i < k; ++i) {
            if (!walk.empty() && walk.back() == i)
                continue;
            past[i] = !past[i];
            walk.push_back(i);
            extend();
            walk.pop_back();
            past[i] = !past[i];
        }
    };
    extend();
    return out;
}

std::string classOf(const FidelityCase& c, const Scene& scene, const Level& level,
                    const Path& path) {
    return c.oracle == Oracle::PassingWord ? passingWord(scene, level, path)
                                           : windingClass(scene, level, path).signature;
}

WindingClass windingClass(const Scene& scene, const Level& level, const Path& path) {
    const size_t n = level.components.size();
    std::vector<size_t> pillars;
    for (size_t o = 0; o < scene.obstacles.size(); ++o)
        if (round(scene.obstacles[o].shape))
            pillars.push_back(o);
    // Swept angles, accumulated over the densified path.
    std::vector<double> pair(n * n, 0.0), around(n * scene.obstacles.size(), 0.0);
    auto relative = [&](const std::vector<Eigen::Vector2d>& p, size_t i, size_t j) {
        return Eigen::Vector2d(p[j] - p[i]);
    };
    auto centre = [&](size_t o) {
        return Eigen::Vector2d(scene.obstacles[o].shape.origin.translation().head<2>());
    };
    std::vector<Eigen::Vector2d> previous = positions(scene, level, path.front());
    alongPath(scene, level, path, [&](const std::vector<Eigen::Vector2d>& now) {
        for (size_t i = 0; i < n; ++i) {
            for (size_t j = i + 1; j < n; ++j)
                pair[i * n + j] += turn(relative(previous, i, j), relative(now, i, j));
            for (size_t o : pillars)
                around[i * scene.obstacles.size() + o] +=
                    turn(previous[i] - centre(o), now[i] - centre(o));
        }
        previous = now;
    });
    WindingClass w;
    auto term = [&](const std::string& name, double angle, double loops) {
        const long k = std::lround(angle / M_PI);
        w.cycling = w.cycling || std::abs(angle) > loops * M_PI;
        w.signature +=
            (w.signature.empty() ? "" : " ") + name + ":" + (k > 0 ? "+" : "") + std::to_string(k);
    };
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            term(scene.robots[level.components[i].robot].name + "-" +
                     scene.robots[level.components[j].robot].name,
                 pair[i * n + j], 2.0);
    for (size_t i = 0; i < n; ++i)
        for (size_t o : pillars)
            term(scene.robots[level.components[i].robot].name + "@" + scene.obstacles[o].name,
                 around[i * scene.obstacles.size() + o], 1.5);
    return w;
}

const std::vector<FidelityCase>& fidelityCases() {
    static const std::vector<FidelityCase> cases = {
        {"crossing disks", "crossing_disks.yaml", {"disk1-disk2:+1", "disk1-disk2:-1"}},
        {"two disks swapping",
         "fidelity/two_disks_swap.yaml",
         {"disk1-disk2:+1", "disk1-disk2:-1"}},
        {"corridor, one pocket",
         "fidelity/corridor_pocket.yaml",
         {"disk1-disk2:+1", "disk1-disk2:-1"}},
        {"corridor, two pockets",
         "fidelity/corridor_two_pockets.yaml",
         {"disk1-disk2:+1", "disk1-disk2:-1"}},
        {"pillar beside the line",
         "fidelity/pillar_beside.yaml",
         {"disk@pillar:+1", "disk@pillar:-1"}},
        {"between two pillars",
         "fidelity/pillars_gap.yaml",
         {"disk@north:+1 disk@south:-1", "disk@north:-1 disk@south:-1",
          "disk@north:+1 disk@south:+1"}},
        {"three crossing disks", "fidelity/three_crossing_disks.yaml",
         everyPassingWord(disks(3), 1), Oracle::PassingWord},
        {"four crossing disks", "fidelity/four_crossing_disks.yaml", everyPassingWord(disks(4), 0),
         Oracle::PassingWord},
    };
    return cases;
}

const FidelityCase* findFidelityCase(const std::string& scene) {
    for (const FidelityCase& c : fidelityCases())
        if (c.scene == scene)
            return &c;
    return nullptr;
}

FidelityRun runFidelity(const FidelityCase& c, const std::string& scenesDir, unsigned seed,
                        double watchdogSeconds,
                        const std::function<void(ExplorerParams&)>& adjust) {
    Exploration e;
    Diagnostics d;
    if (!openScene(scenesDir + "/" + c.scene, {}, &e, d))
        throw LoadError(d);
    // The full problem on its own: the oracle judges the minima of one level.
    if (!openBundle(e.scene, e.scene->fullBundle(), &e, d))
        throw LoadError(d);
    ExplorerParams params = e.scene->params;
    params.seed = seed;
    if (adjust)
        adjust(params);
    e.params = params;
    std::string error;
    auto explorer = e.makeExplorer(&error);
    const ExpansionResult r =
        explorer->expand(0, params, ompl::base::timedPlannerTerminationCondition(watchdogSeconds));
    FidelityRun run;
    run.seed = seed;
    run.seconds = r.seconds;
    // Stopped with minima listed is a hang as much as stopped with none: the
    // list is cut short (most likely what four crossing disks, seed 4, met
    // when it once listed 36 minima where a run to its end lists 70: the
    // timings point there, the run was not repeated).
    run.hung = r.status == ExpansionResult::Status::Cancelled || r.seconds >= watchdogSeconds;
    run.samples = r.samples;
    run.stop = stopName(r.stop);
    const Level& level = e.bundle->levels().back();
    const PathOptimizer optimizer(explorer->level(e.bundle->size() - 1));
    const std::set<std::string> truth(c.truth.begin(), c.truth.end());
    std::map<std::string, double> firstFound;
    for (int id : explorer->tree().node(0).children) {
        const MinimumNode& n = explorer->tree().node(id);
        ++run.listed;
        const std::string signature = classOf(c, *e.scene, level, n.path);
        run.classes.push_back(signature);
        if (windingClass(*e.scene, level, n.path).cycling)
            ++run.cycling;
        else if (!truth.count(signature))
            ++(c.oracle == Oracle::PassingWord ? run.beyond : run.unknown);
        if (firstFound.count(signature))
            ++run.duplicates;
        else
            firstFound[signature] = n.timeFound;
        // A minimum is a fixed point of the optimizer: a long second run gains nothing.
        const Path again =
            optimizer.optimize(n.path, 7919, ompl::base::timedPlannerTerminationCondition(5.0));
        if (!again.empty() && n.cost > 0) {
            const double cost = explorer->level(level.index).length(again);
            run.minimalityGap = std::max(run.minimalityGap, (n.cost - cost) / n.cost);
        }
    }
    double last = 0.0;
    for (const std::string& t : c.truth)
        if (firstFound.count(t)) {
            ++run.found;
            last = std::max(last, firstFound[t]);
        }
    if (run.found == static_cast<int>(c.truth.size()))
        run.timeToRecall = last;
    return run;
}

}  // namespace mex
