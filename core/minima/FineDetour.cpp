#include "minima/FineDetour.h"

#include <algorithm>
#include <cmath>

namespace mex {

namespace {

/// Waypoints drawn per contact before it counts as having no detour: a
/// third at each spread.
constexpr int kDraws = 48;
/// Farthest a detour's waypoint may lie from its contact, in coarse check
/// steps (twice the widest spread's).
constexpr double kFarthest = 8.0;

/// Where along a -> b the first refused state lies, as a fraction of the
/// motion, stepping by the fine resolution's segment length; the middle
/// should it find none. Not always the point the fine validator refuses
/// (its checkMotion() with the last valid state placed some contacts
/// elsewhere on the tee and the Bhattacharya square): only a point to draw
/// detours about, which a fine step either way does not move much.
double firstContact(const LevelContext& c, const std::vector<double>& a,
                    const std::vector<double>& b) {
    const double step = c.fineSi()->getStateSpace()->getLongestValidSegmentLength();
    const int n = std::max(2, static_cast<int>(std::ceil(c.distance(a, b) / step)));
    for (int k = 1; k < n; ++k)
        if (!c.isValid(c.interpolate(a, b, double(k) / n)))
            return double(k) / n;
    return 0.5;
}

}  // namespace

bool detourFineContacts(const LevelContext& c, Path& path, std::mt19937_64& rng,
                        const ompl::base::PlannerTerminationCondition& ptc) {
    const auto& fine = c.fineSi();
    const double step = c.si()->getStateSpace()->getLongestValidSegmentLength();
    std::normal_distribution<double> gauss(0.0, 1.0);
    // A detour can leave a contact on its second leg, which the next
    // iteration detours in turn; the budget ends a chase that gets nowhere.
    int detours = 2 * static_cast<int>(path.size()) + 8;
    for (size_t i = 0; i + 1 < path.size();) {
        if (ptc)
            return false;
        if (c.checkBetween(path[i], path[i + 1], fine)) {
            ++i;
            continue;
        }
        // Through an obstacle, not grazing it: no repair of ours.
        if (--detours < 0 || !c.checkBetween(path[i], path[i + 1], c.si()))
            return false;
        const std::vector<double> contact =
            c.interpolate(path[i], path[i + 1], firstContact(c, path[i], path[i + 1]));
        // Spreads of a quarter, one and four coarse steps (per coordinate,
        // so the displacement is about that long in any dimension): a dent
        // is mostly shallower than a step, and a wider detour is longer.
        const double perAxis = 0.25 * step / std::sqrt(double(contact.size()));
        bool placed = false;
        for (int k = 0; k < kDraws && !placed; ++k) {
            std::vector<double> v = contact;
            const double sigma = perAxis * double(1 << (2 * (3 * k / kDraws)));
            for (double& x : v)
                x += sigma * gauss(rng);
            c.sampler().normalize(v.data());
            // The leg to the detour must pass; the leg on is looked at next.
            if (c.distance(v, contact) > kFarthest * step || !c.isValid(v) ||
                !c.checkBetween(path[i], v, fine))
                continue;
            path.insert(path.begin() + static_cast<long>(i) + 1, std::move(v));
            placed = true;
        }
        if (!placed)
            return false;
        ++i;
    }
    return true;
}

}  // namespace mex
