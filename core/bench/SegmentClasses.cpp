#include "bench/SegmentClasses.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace mex::segments {

namespace {

/// The radius of \p c when it is a single sphere, else 0.
double sphereRadius(const LevelComponent& c) {
    const Shape* s = c.model ? c.model->singleShape() : nullptr;
    return s && s->type == ShapeType::Sphere ? s->radius : 0.0;
}

bool allowed(const std::string& crossing, const std::string& state) {
    return crossing[0] == '2' ? (state == "L" || state == "B" || state == "R")
                              : (state == "L" || state == "A" || state == "R");
}

bool isCrossing(const std::string& t) {
    return t[0] == '2' || t[0] == '3';
}

}  // namespace

std::string Blocks::state(double x) const {
    const bool inA = std::abs(x - a) < reachA, inB = std::abs(x - b) < reachB;
    if (inA && inB)
        return "AB";
    if (inA)
        return "A";
    if (inB)
        return "B";
    return x < a ? "L" : "R";
}

bool applies(const Scene& scene, const Level& level, Blocks* blocks) {
    if (std::filesystem::path(scene.path).stem() != "three_spheres" || level.components.size() != 3)
        return false;
    double radius[3] = {0, 0, 0};
    for (const LevelComponent& c : level.components) {
        if (c.robot < 0 || c.robot > 2 || c.space.kind != SpaceKind::Line)
            return false;
        radius[c.robot] = sphereRadius(c);
        if (radius[c.robot] <= 0.0)
            return false;
    }
    const Robot &one = scene.robots[0], &two = scene.robots[1], &three = scene.robots[2];
    const double eps = 1e-9;
    if (std::abs(one.lineFrom.y() - one.lineTo.y()) > eps ||
        std::abs(two.lineFrom.x() - two.lineTo.x()) > eps ||
        std::abs(three.lineFrom.x() - three.lineTo.x()) > eps)
        return false;
    Blocks g;
    g.line = one.lineFrom.y();
    g.a = two.lineFrom.x();
    g.b = three.lineFrom.x();
    g.reachA = radius[0] + radius[1];
    g.reachB = radius[0] + radius[2];
    const double lo = std::min(one.lineFrom.x(), one.lineTo.x());
    const double hi = std::max(one.lineFrom.x(), one.lineTo.x());
    // The states L ... R hold when A is left of B, the blocks overlap, and
    // sphere 1's segment runs from left of both blocks to right of both.
    if (!(g.a < g.b) || g.b - g.a >= g.reachA + g.reachB || lo > g.a - g.reachA ||
        hi < g.b + g.reachB)
        return false;
    for (const Robot* r : {&two, &three})
        if ((r->lineFrom.y() - g.line) * (r->lineTo.y() - g.line) >= 0.0)
            return false;
    if (blocks)
        *blocks = g;
    return true;
}

std::vector<std::string> walk(const Scene& scene, const Level& level, const Path& path) {
    Blocks g;
    if (path.empty() || !applies(scene, level, &g))
        return {};
    int of[3] = {0, 0, 0};  // component of each robot
    for (size_t i = 0; i < level.components.size(); ++i)
        of[level.components[i].robot] = static_cast<int>(i);
    auto at = [&](const std::vector<double>& x, int robot) -> Eigen::Vector3d {
        return level.components[of[robot]].rootPose(scene, x.data()).translation();
    };
    std::vector<std::string> w{g.state(at(path.front(), 0).x())};
    std::vector<double> x = path.front();
    // Readings close enough that sphere 1 cannot step over a state (AB is
    // a tenth wide in the shipped scene), and at least 20 a motion.
    const double stride = 0.2 * std::min(g.reachA + g.reachB - (g.b - g.a), g.b - g.a);
    for (size_t i = 1; i < path.size(); ++i) {
        const double dx = std::abs(at(path[i], 0).x() - at(path[i - 1], 0).x());
        const int n = std::max(20, static_cast<int>(std::ceil(dx / stride)));
        for (int k = 1; k <= n; ++k) {
            std::vector<double> y(x.size());
            for (size_t r = 0; r < y.size(); ++r)
                y[r] = path[i - 1][r] + (path[i][r] - path[i - 1][r]) * k / double(n);
            const std::string s = g.state(at(y, 0).x());
            if (s != w.back() && !(w.back() == "L" && s == "R") && !(w.back() == "R" && s == "L"))
                w.push_back(s);
            for (int robot : {1, 2}) {
                const double y0 = at(x, robot).y() - g.line, y1 = at(y, robot).y() - g.line;
                if (y0 < 0.0 && y1 >= 0.0)
                    w.push_back(std::to_string(robot + 1) + "+");
                else if (y1 < 0.0 && y0 >= 0.0)
                    w.push_back(std::to_string(robot + 1) + "-");
            }
            x = std::move(y);
        }
    }
    return w;
}

std::string canonical(std::vector<std::string> w) {
    for (bool changed = true; changed;) {
        changed = false;
        std::string state;
        for (size_t i = 0; i + 1 < w.size() && !changed; ++i) {
            const std::string &a = w[i], &b = w[i + 1];
            if (!isCrossing(a))
                state = a;
            if (isCrossing(a) && !isCrossing(b) && allowed(a, state) && allowed(a, b)) {
                std::swap(w[i], w[i + 1]);
                changed = true;
            } else if (isCrossing(a) && isCrossing(b) && a[0] == b[0] && a[1] != b[1]) {
                w.erase(w.begin() + static_cast<long>(i), w.begin() + static_cast<long>(i) + 2);
                changed = true;
            } else if (isCrossing(a) && isCrossing(b) && a > b) {
                std::swap(w[i], w[i + 1]);
                changed = true;
            } else if (!isCrossing(a) && !isCrossing(b) && i + 2 < w.size() && w[i + 2] == a) {
                w.erase(w.begin() + static_cast<long>(i) + 1, w.begin() + static_cast<long>(i) + 3);
                changed = true;
            }
        }
    }
    std::string s;
    for (const std::string& t : w)
        s += (s.empty() ? "" : " ") + t;
    return s;
}

std::string classWord(const Scene& scene, const Level& level, const Path& path) {
    return canonical(walk(scene, level, path));
}

}  // namespace mex::segments
