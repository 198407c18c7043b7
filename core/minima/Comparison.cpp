#include "minima/Comparison.h"

#include <algorithm>

#include "spaces/PathInterpolator.h"

namespace mex {

std::vector<RobotDeviation> compareRobots(const Scene& scene, const Level& level, const Path& a,
                                          const Path& b, double tolerance, int samples) {
    const auto fits = [&](const Path& p) {
        return !p.empty() && std::all_of(p.begin(), p.end(), [&](const std::vector<double>& x) {
            return static_cast<int>(x.size()) == level.reals();
        });
    };
    if (!fits(a) || !fits(b) || samples < 1)
        return {};
    const PathInterpolator along(scene, level, a), other(scene, level, b);
    std::vector<RobotDeviation> out(level.components.size());
    for (size_t i = 0; i < out.size(); ++i) {
        out[i].component = static_cast<int>(i);
        out[i].robot = scene.robots[level.components[i].robot].name;
    }
    std::vector<Eigen::Isometry3d> px, py;
    for (int k = 0; k <= samples; ++k) {
        const double s = static_cast<double>(k) / samples;
        const std::vector<double> x = along.at(s), y = other.at(s);
        for (size_t i = 0; i < out.size(); ++i) {
            // The farthest apart of its links: an arm's tip, a base's origin.
            const LevelComponent& c = level.components[i];
            c.linkPoses(scene, x.data(), px);
            c.linkPoses(scene, y.data(), py);
            double d = 0.0;
            for (size_t l = 0; l < px.size() && l < py.size(); ++l)
                d = std::max(d, (px[l].translation() - py[l].translation()).norm());
            if (d > out[i].largest) {
                out[i].largest = d;
                out[i].at = s;
            }
            if (out[i].from < 0 && d > tolerance)
                out[i].from = s;
        }
    }
    std::stable_sort(out.begin(), out.end(), [](const RobotDeviation& p, const RobotDeviation& q) {
        return p.largest > q.largest;
    });
    return out;
}

}  // namespace mex
