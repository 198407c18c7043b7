#include "bench/TeeClasses.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

namespace mex::tee {

namespace {

/// The third disk counts as higher at a swap when it is this far above the
/// upper disk; no valid state has it between 0 and 0.087 above.
constexpr double kHigher = 0.04;
/// A third disk less than this above the upper one makes a reading unsound.
constexpr double kBand = 0.085;
/// The disks' radius that kHigher and kBand are set for.
constexpr double kRadius = 0.1;

/// Appends \p s to \p w, cancelling it against a reverse at the end.
void push(Word& w, const Swap& s) {
    if (!w.empty() && w.back() == s.reversed())
        w.pop_back();
    else
        w.push_back(s);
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

/// The radius of \p c when it is a single disk, else 0.
double diskRadius(const LevelComponent& c) {
    const Shape* s = c.model ? c.model->singleShape() : nullptr;
    return s && s->type == ShapeType::Disk ? s->radius : 0.0;
}

}  // namespace

bool Swap::operator==(const Swap& o) const {
    return before == o.before && after == o.after && over == o.over && third == o.third;
}

bool Swap::operator<(const Swap& o) const {
    return std::tie(before, after, over, third) < std::tie(o.before, o.after, o.over, o.third);
}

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

Word swaps(const std::vector<Centres>& path, double angle, bool& clean) {
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle)), n(-u.y(), u.x());
    Word w;
    if (path.empty())
        return w;
    Order order{1, 2, 3};
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return path[0][a - 1].dot(u) < path[0][b - 1].dot(u); });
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
            if (third > 0.0 && third < kBand)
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

bool applies(const Scene& scene, const Level& level) {
    if (std::filesystem::path(scene.path).stem() != "solovey_tee" || level.components.size() != 3)
        return false;
    for (const LevelComponent& c : level.components)
        if (c.robot < 0 || c.robot > 2 || c.space.kind != SpaceKind::R2 ||
            std::abs(diskRadius(c) - kRadius) > 1e-9)
            return false;
    // The stem must be narrower than two disks side by side: the reading's
    // "waits higher" label and its band assume that.
    const Obstacle *left = nullptr, *right = nullptr;
    for (const Obstacle& o : scene.obstacles) {
        if (o.shape.type != ShapeType::Box)
            continue;
        if (o.name == "stem_left")
            left = &o;
        if (o.name == "stem_right")
            right = &o;
    }
    if (!left || !right)
        return false;
    const double inner = (right->shape.origin.translation().x() - right->shape.size.x() / 2) -
                         (left->shape.origin.translation().x() + left->shape.size.x() / 2);
    return inner > 2 * kRadius && inner < 4 * kRadius;
}

std::string classWord(const Scene& scene, const Level& level, const Path& path) {
    std::vector<Centres> centres;
    for (const auto& x : path) {
        Centres c;
        for (const LevelComponent& comp : level.components)
            c[comp.robot] = comp.rootPose(scene, x.data()).translation().head<2>();
        centres.push_back(c);
    }
    bool clean = true;
    const std::string word = text(reduce(swaps(centres, 0.0123, clean)));
    for (double angle : {-0.0071, 0.0031})
        if (text(reduce(swaps(centres, angle, clean))) != word)
            return {};
    return clean ? word : std::string();
}

}  // namespace mex::tee
