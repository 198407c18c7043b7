// The Solovey tee's full level lists more minima than the pairwise windings
// tell apart (a median 5 of 2 over 10 seeds): are the extra ones variants?
// An oracle of its own says they are classes. Read along a direction a hair
// off x, the three disks' centres have one of 6 left-to-right orders; a path
// changes order by swaps of two neighbours, and at a swap one of the two
// passes above the other, the upper one in the stem's mouth (the corridor is
// one disk wide). The stem is too narrow for the third disk to be beside
// the upper one there, so "the third waits higher in the stem" is fixed at
// each swap and labels it. A swap and its reverse cancel; a vertical stack
// of three disks lets the order run once around all 6 orders, and that
// loop is the only other relation (one per stack). Each loop holds two swaps
// of the "third waits higher" kind: writing one of them as the rest of its
// loop leaves words in free letters, where cancelling back-and-forth swaps
// decides equality. Different words are different classes; that equal words
// are one class is not proven (it assumes each order region and each kind
// of swap is one contractible piece). Nothing here shares code with the
// explorer's class test, and nothing depends on machine speed.
#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "ExplorerFor.h"
#include "explorer/Explorer.h"

using namespace mex;

namespace {

using Order = std::array<int, 3>;  ///< Disks (1-3) from left to right.

/// One swap: the orders before and after, the disk that passes above, and
/// whether the third disk waits higher in the stem.
struct Swap {
    Order before, after;
    int over = 0;
    bool third = false;
    Swap reversed() const { return {after, before, over, third}; }
    bool operator==(const Swap& o) const {
        return before == o.before && after == o.after && over == o.over && third == o.third;
    }
    bool operator<(const Swap& o) const {
        return std::tie(before, after, over, third) < std::tie(o.before, o.after, o.over, o.third);
    }
};
using Word = std::vector<Swap>;

/// The third disk counts as higher at a swap when it is this far above the
/// upper disk; no valid state has it between 0 and 0.087 above.
constexpr double kHigher = 0.04;

/// Appends \p s to \p w, cancelling it against a reverse at the end.
void push(Word& w, const Swap& s) {
    if (!w.empty() && w.back() == s.reversed())
        w.pop_back();
    else
        w.push_back(s);
}

/// The loop of a vertical stack top/middle/bottom (disks): six swaps around
/// all six orders, the upper disk always the one passing above, the top disk
/// higher during the middle/bottom swaps.
Word stackLoop(int top, int middle, int bottom) {
    std::map<int, int> rank{{top, 3}, {middle, 2}, {bottom, 1}};
    Order p{top, middle, bottom};
    Word loop;
    for (int k = 0; k < 6; ++k) {
        const int pos = k % 2;
        Order q = p;
        std::swap(q[pos], q[pos + 1]);
        const int a = p[pos], b = p[pos + 1];
        const bool mb = (a == middle && b == bottom) || (a == bottom && b == middle);
        loop.push_back({p, q, rank[a] > rank[b] ? a : b, mb});
        p = q;
    }
    return loop;
}

/// Each stack's loop with one of its "third higher" swaps written as the
/// rest of the loop: the substitutions that leave a free alphabet.
std::map<Swap, Word> substitutions() {
    std::map<Swap, Word> out;
    std::array<int, 3> d{1, 2, 3};
    do {
        const Word loop = stackLoop(d[0], d[1], d[2]);
        for (size_t k = 0; k < loop.size(); ++k) {
            const Swap& e = loop[k];
            if (!e.third || e.before[0] != d[0])
                continue;
            Word rest(loop.begin() + static_cast<long>(k) + 1, loop.end());
            rest.insert(rest.end(), loop.begin(), loop.begin() + static_cast<long>(k));
            Word inverse;
            for (auto it = rest.rbegin(); it != rest.rend(); ++it)
                inverse.push_back(it->reversed());
            out[e] = inverse;  // e is the rest of its loop, reversed
            out[e.reversed()] = rest;
        }
    } while (std::next_permutation(d.begin(), d.end()));
    return out;
}

/// The reduced word of a word of swaps.
Word reduce(const Word& swaps) {
    static const std::map<Swap, Word> subst = substitutions();
    Word out;
    for (const Swap& s : swaps) {
        const auto it = subst.find(s);
        for (const Swap& f : it == subst.end() ? Word{s} : it->second)
            push(out, f);
    }
    return out;
}

/// The swaps of a path of disk centres (x, y per disk per waypoint), read
/// along the direction at \p angle; exact on each straight motion. \p clean
/// turns false where the reading is not sound: two swaps at one instant, a
/// swap of disks that are not neighbours, or a third disk in the band above
/// the upper one that no valid state has.
Word swaps(const std::vector<std::array<Eigen::Vector2d, 3>>& path, double angle, bool& clean) {
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle)), n(-u.y(), u.x());
    Order order{1, 2, 3};
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return path[0][a - 1].dot(u) < path[0][b - 1].dot(u); });
    Word w;
    for (size_t k = 1; k < path.size(); ++k) {
        const auto &p = path[k - 1], &q = path[k];
        struct Event {
            double t;
            int i, j;
        };
        std::vector<Event> events;
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j) {
                const double d0 = (p[i] - p[j]).dot(u), d1 = (q[i] - q[j]).dot(u);
                if ((d0 < 0.0) != (d1 < 0.0))
                    events.push_back({d0 / (d0 - d1), i, j});
            }
        std::sort(events.begin(), events.end(),
                  [](const Event& a, const Event& b) { return a.t < b.t; });
        for (size_t e = 0; e < events.size(); ++e) {
            const Event& ev = events[e];
            if (e > 0 && ev.t - events[e - 1].t < 1e-12)
                clean = false;
            auto at = [&](int d) -> Eigen::Vector2d { return p[d] + ev.t * (q[d] - p[d]); };
            const int over = at(ev.i).dot(n) > at(ev.j).dot(n) ? ev.i : ev.j;
            const double third = at(3 - ev.i - ev.j).y() - at(over).y();
            if (third > 0.0 && third < 0.085)
                clean = false;
            const auto a = std::find(order.begin(), order.end(), ev.i + 1);
            const auto b = std::find(order.begin(), order.end(), ev.j + 1);
            if (std::abs(a - b) != 1)
                clean = false;
            Swap s;
            s.before = order;
            std::iter_swap(a, b);
            s.after = order;
            s.over = over + 1;
            s.third = third > kHigher;
            w.push_back(s);
        }
    }
    return w;
}

std::string text(const Word& w) {
    std::string s;
    for (const Swap& e : w) {
        int under = 0;
        for (int d = 0; d < 3; ++d)
            if (e.before[d] != e.after[d] && e.before[d] != e.over)
                under = e.before[d];
        s += (s.empty() ? "" : " ") + std::to_string(e.over) + "/" + std::to_string(under) +
             (e.third ? "^" : "");
    }
    return s.empty() ? "(empty)" : s;
}

}  // namespace

class TestTeeClasses : public QObject {
    Q_OBJECT
  private slots:
    void everyStackLoopIsTrivial() {
        // The oracle itself: each stack's loop, from any of its orders and
        // either way round, reduces to nothing; a swap and its reverse too.
        std::array<int, 3> d{1, 2, 3};
        do {
            const Word loop = stackLoop(d[0], d[1], d[2]);
            for (size_t k = 0; k < loop.size(); ++k) {
                Word turned(loop.begin() + static_cast<long>(k), loop.end());
                turned.insert(turned.end(), loop.begin(), loop.begin() + static_cast<long>(k));
                QCOMPARE(text(reduce(turned)), std::string("(empty)"));
                Word back;
                for (auto it = turned.rbegin(); it != turned.rend(); ++it)
                    back.push_back(it->reversed());
                QCOMPARE(text(reduce(back)), std::string("(empty)"));
            }
            QCOMPARE(text(reduce({loop[0], loop[0].reversed()})), std::string("(empty)"));
        } while (std::next_permutation(d.begin(), d.end()));
        // "1 over 2, 1 over 3, 2 over 3" with and without disk 1 waiting
        // higher in the stem during the last swap: two classes.
        const Word low{{{1, 2, 3}, {2, 1, 3}, 1, false},
                       {{2, 1, 3}, {2, 3, 1}, 1, false},
                       {{2, 3, 1}, {3, 2, 1}, 2, false}};
        Word high = low;
        high.back().third = true;
        QVERIFY(text(reduce(low)) != text(reduce(high)));
    }

    void everyListedMinimumIsItsOwnClass() {
        // Seeds 1-3 list 5, 4 and 4 full-level minima under the expanded
        // second-level minimum with bundle 123, 2 classes by the windings;
        // 4, 5 and 5 with bundle 321 (c9dc4e8).
        for (const char* bundle : {"123", "321"})
            for (unsigned seed : {1u, 2u, 3u})
                ownClasses(bundle, seed);
    }

  private:
    /// Checks that the full-level minima of \p bundle with \p seed differ.
    void ownClasses(const char* bundle, unsigned seed) {
        const auto explorer = test::explorerFor("scenes/solovey_tee.yaml", bundle, seed);
        Explorer& ex = *explorer;
        const Scene& scene = ex.scene();
        int node = 0;
        for (int level = 0; level < 2; ++level) {
            ex.expand(node);
            node = ex.tree().cheapestChild(node);
            QVERIFY(node > 0);
        }
        ex.expand(node);
        const Level& level = ex.bundle().levels().back();
        std::set<std::string> words;
        for (int id : ex.tree().node(node).children) {
            std::vector<std::array<Eigen::Vector2d, 3>> centres;
            for (const auto& x : ex.tree().node(id).path) {
                std::array<Eigen::Vector2d, 3> c;
                for (const LevelComponent& comp : level.components)
                    c[comp.robot] = comp.rootPose(scene, x.data()).translation().head<2>();
                centres.push_back(c);
            }
            // Three directions off x: the reduced word must not depend on which.
            bool clean = true;
            const std::string word = text(reduce(swaps(centres, 0.0123, clean)));
            QCOMPARE(text(reduce(swaps(centres, -0.0071, clean))), word);
            QCOMPARE(text(reduce(swaps(centres, 0.0031, clean))), word);
            QVERIFY2(clean, qPrintable(QString("seed %1, minimum %2").arg(seed).arg(id)));
            words.insert(word);
        }
        const size_t listed = ex.tree().node(node).children.size();
        QVERIFY2(listed >= 4 && words.size() == listed,
                 qPrintable(QString("bundle %1, seed %2: %3 minima, %4 classes")
                                .arg(bundle)
                                .arg(seed)
                                .arg(listed)
                                .arg(words.size())));
    }
};

QTEST_GUILESS_MAIN(TestTeeClasses)
#include "test_tee_classes.moc"
