// The three spheres on segments (paper Fig. 3) list more minima than the
// windings tell apart (a median 2.5 of 2 over 10 seeds): are the extra ones
// variants? An oracle of their own says they are classes. Sphere 1 crosses
// sphere 2's segment at A and sphere 3's at B, 0.5 apart, and blocks A (B)
// while it is within 0.3 (two radii) of it; the blocks overlap. So a path
// is a walk of sphere 1 through the states L, A, AB, B, R (left of both
// blocks, in A's only, in both, in B's only, right of both), with sphere 2
// crossing where sphere 1 does not block A (L, B, R) and sphere 3 where it
// does not block B (L, A, R). Two such walks are one class when moving
// crossings past the moves of sphere 1 that keep them allowed, cancelling
// back-and-forth steps and swapping crossings of 2 and 3 carry one onto the
// other; the canonical word pushes every crossing as late as it can go.
// Windings cannot tell "3 passes while sphere 1 waits in A, then 2 while it
// waits in B" from "2 passes while it waits in B, then it backs into A and
// 3 passes": this can. Nothing here shares code with the explorer's class
// test, and nothing depends on machine speed.
#include <QtTest>

#include <set>

#include "ExplorerFor.h"
#include "explorer/Explorer.h"

using namespace mex;

namespace {

constexpr double kBlock = 0.3;    ///< Two sphere radii (0.15 in the scene).
const double kA = 0.0, kB = 0.5;  ///< x of spheres 2's and 3's segments.

/// Sphere 1's state at x.
std::string blockState(double x) {
    const bool a = std::abs(x - kA) < kBlock, b = std::abs(x - kB) < kBlock;
    if (a && b)
        return "AB";
    if (a)
        return "A";
    if (b)
        return "B";
    return x < kA ? "L" : "R";
}

bool allowed(const std::string& crossing, const std::string& state) {
    return crossing[0] == '2' ? (state == "L" || state == "B" || state == "R")
                              : (state == "L" || state == "A" || state == "R");
}

bool isCrossing(const std::string& t) {
    return t[0] == '2' || t[0] == '3';
}

/// The walk of \p path: sphere 1's states and the crossings (y through 0)
/// of spheres 2 and 3, "2+" northward, "3-" southward.
std::vector<std::string> walk(const Scene& scene, const Level& level, const Path& path) {
    auto at = [&](const std::vector<double>& x, int robot) -> Eigen::Vector3d {
        return level.components[robot].rootPose(scene, x.data()).translation();
    };
    std::vector<std::string> w{blockState(at(path.front(), 0).x())};
    std::vector<double> x = path.front();
    for (size_t i = 1; i < path.size(); ++i)
        for (int k = 1; k <= 20; ++k) {
            std::vector<double> y(x.size());
            for (size_t r = 0; r < y.size(); ++r)
                y[r] = path[i - 1][r] + (path[i][r] - path[i - 1][r]) * k / 20.0;
            const std::string s = blockState(at(y, 0).x());
            if (s != w.back() && !(w.back() == "L" && s == "R") && !(w.back() == "R" && s == "L"))
                w.push_back(s);
            for (int robot : {1, 2}) {
                const double y0 = at(x, robot).y(), y1 = at(y, robot).y();
                if (y0 < 0.0 && y1 >= 0.0)
                    w.push_back(std::to_string(robot + 1) + "+");
                else if (y1 < 0.0 && y0 >= 0.0)
                    w.push_back(std::to_string(robot + 1) + "-");
            }
            x = std::move(y);
        }
    return w;
}

/// The canonical word of walk \p w (see the file's comment).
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

}  // namespace

class TestSegmentClasses : public QObject {
    Q_OBJECT
  private slots:
    void oneWordIsOneClass() {
        // The oracle itself: a walk that goes back and forth, or crosses
        // where it could cross later, is the walk without the detour.
        QCOMPARE(canonical({"L", "A", "3+", "AB", "B", "2+", "R"}),
                 canonical({"L", "A", "3+", "AB", "B", "R", "2+"}));
        QCOMPARE(canonical({"L", "A", "AB", "A", "AB", "B", "R", "2+", "3-", "3+", "3+"}),
                 canonical({"L", "A", "AB", "B", "R", "3+", "2+"}));
        // Sphere 1 backing into A to let 3 by, after 2 passed: another class.
        QVERIFY(canonical({"L", "A", "AB", "B", "2+", "AB", "A", "3+", "AB", "B", "R"}) !=
                canonical({"L", "A", "3+", "AB", "B", "2+", "R"}));
    }

    void everyListedMinimumIsItsOwnClass() {
        // Seeds that list 3 and 4 minima under the expanded base minimum
        // (the windings name 2 classes among them; measured at f9f8216).
        for (unsigned seed : {3u, 4u, 6u}) {
            const auto explorer =
                test::explorerFor("scenes/three_spheres.yaml", "remove-sphere3", seed);
            Explorer& ex = *explorer;
            const Scene& scene = ex.scene();
            ex.expand(0);
            const int parent = ex.tree().cheapestChild(0);
            QVERIFY(parent > 0);
            ex.expand(parent);
            const Level& level = ex.bundle().levels().back();
            std::set<std::string> words;
            for (int id : ex.tree().node(parent).children)
                words.insert(canonical(walk(scene, level, ex.tree().node(id).path)));
            const size_t listed = ex.tree().node(parent).children.size();
            QVERIFY2(listed >= 2 && words.size() == listed,
                     qPrintable(QString("seed %1: %2 minima, %3 classes")
                                    .arg(seed)
                                    .arg(listed)
                                    .arg(words.size())));
        }
    }
};

QTEST_GUILESS_MAIN(TestSegmentClasses)
#include "test_segment_classes.moc"
