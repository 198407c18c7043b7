#include "bench/BraidClasses.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace mex::braids {

namespace {

/// Direction of the reading, off the axes: the square's starts and goals
/// share coordinates along both axes, and a reading needs distinct ones.
constexpr double kAngle = 0.3;

using Matrix = std::array<Laurent, 4>;  // row by row

Laurent times(const Laurent& a, const Laurent& b) {
    Laurent out;
    for (const auto& [ea, ca] : a)
        for (const auto& [eb, cb] : b)
            out[ea + eb] += ca * cb;
    for (auto it = out.begin(); it != out.end();)
        it = it->second == 0 ? out.erase(it) : std::next(it);
    return out;
}

Laurent plus(Laurent a, const Laurent& b) {
    for (const auto& [e, c] : b)
        a[e] += c;
    for (auto it = a.begin(); it != a.end();)
        it = it->second == 0 ? a.erase(it) : std::next(it);
    return a;
}

Matrix product(const Matrix& a, const Matrix& b) {
    return {plus(times(a[0], b[0]), times(a[1], b[2])), plus(times(a[0], b[1]), times(a[1], b[3])),
            plus(times(a[2], b[0]), times(a[3], b[2])), plus(times(a[2], b[1]), times(a[3], b[3]))};
}

/// The reduced Burau matrices of sigma_1, sigma_2 and their inverses.
Matrix generator(int letter) {
    switch (letter) {
        case 1:
            return {Laurent{{1, -1}}, Laurent{{0, 1}}, Laurent{}, Laurent{{0, 1}}};
        case -1:
            return {Laurent{{-1, -1}}, Laurent{{-1, 1}}, Laurent{}, Laurent{{0, 1}}};
        case 2:
            return {Laurent{{0, 1}}, Laurent{}, Laurent{{1, 1}}, Laurent{{1, -1}}};
        default:
            return {Laurent{{0, 1}}, Laurent{}, Laurent{{0, 1}}, Laurent{{-1, -1}}};
    }
}

}  // namespace

bool applies(const Scene& scene, const Level& level) {
    if (std::filesystem::path(scene.path).stem() != "bhattacharya_square" ||
        level.components.size() != 3)
        return false;
    for (const LevelComponent& c : level.components)
        if (c.space.kind != SpaceKind::R2)
            return false;
    // Nothing inside the square: its walls alone.
    return std::all_of(scene.obstacles.begin(), scene.obstacles.end(),
                       [](const Obstacle& o) { return o.name.rfind("wall_", 0) == 0; });
}

Word braidWord(const Scene& scene, const Level& level, const Path& path) {
    const double c = std::cos(kAngle), s = std::sin(kAngle);
    // Along the reading (u) and across it (v), per waypoint and disk.
    std::vector<std::array<double, 3>> u, v;
    for (const auto& x : path) {
        std::array<double, 3> pu{}, pv{};
        for (size_t r = 0; r < 3; ++r) {
            const Eigen::Vector3d p = level.components[r].rootPose(scene, x.data()).translation();
            pu[r] = c * p.x() - s * p.y();
            pv[r] = s * p.x() + c * p.y();
        }
        u.push_back(pu);
        v.push_back(pv);
    }
    Word word;
    if (path.empty())
        return word;
    std::array<int, 3> order{0, 1, 2};  // disks from left to right
    std::sort(order.begin(), order.end(), [&](int a, int b) { return u[0][a] < u[0][b]; });
    for (size_t k = 0; k + 1 < path.size(); ++k) {
        // Within one motion every centre moves straight: the swaps come at
        // the times two neighbours' u meet, in their order.
        double t = 0.0;
        for (;;) {
            double next = 2.0;
            int at = -1;
            for (int i = 0; i < 2; ++i) {
                const int a = order[i], b = order[i + 1];
                const double d0 = u[k][b] - u[k][a], d1 = u[k + 1][b] - u[k + 1][a];
                if (d1 >= 0.0 || d0 == d1)
                    continue;  // still in order at the motion's end
                const double when = d0 / (d0 - d1);
                if (when >= t && when < next) {
                    next = when;
                    at = i;
                }
            }
            if (at < 0)
                break;
            const int a = order[at], b = order[at + 1];
            const double va = v[k][a] + next * (v[k + 1][a] - v[k][a]);
            const double vb = v[k][b] + next * (v[k + 1][b] - v[k][b]);
            word.push_back((va > vb ? 1 : -1) * (at + 1));
            std::swap(order[at], order[at + 1]);
            t = next;
        }
    }
    return word;
}

std::vector<Laurent> burau(const Word& word) {
    Matrix m{Laurent{{0, 1}}, Laurent{}, Laurent{}, Laurent{{0, 1}}};
    for (int letter : word)
        m = product(m, generator(letter));
    return {m.begin(), m.end()};
}

std::string classWord(const Scene& scene, const Level& level, const Path& path) {
    std::ostringstream o;
    for (const Laurent& entry : burau(braidWord(scene, level, path))) {
        o << "[";
        for (const auto& [e, c] : entry)
            o << c << "t^" << e << " ";
        o << "]";
    }
    return o.str();
}

}  // namespace mex::braids
