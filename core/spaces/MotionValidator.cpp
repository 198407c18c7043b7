#include "spaces/MotionValidator.h"
#include "spaces/LevelSpace.h"
#include "spaces/RobotProductSpace.h"
#include "spaces/ThreadScratch.h"

#include <ompl/base/SpaceInformation.h>

#include <array>
#include <atomic>
#include <vector>

namespace ob = ompl::base;

namespace mex {

namespace {
std::atomic<std::uint64_t> nextValidatorId{1};

/// The state a thread's checks of one validator interpolate into, reused:
/// allocating one per motion checked cost as much as checking a disk.
struct Probe {
    std::uint64_t owner = 0;
    ob::StateSpacePtr space;
    ob::State* state = nullptr;
    ~Probe() {
        if (space)
            space->freeState(state);
    }
};

std::array<Probe, 4>& probeCache() {
    thread_local std::array<Probe, 4> cache;
    return cache;
}

ob::State* probeState(std::uint64_t id, const ob::StateSpacePtr& space) {
    std::array<Probe, 4>& cache = probeCache();
    thread_local unsigned next = 0;
    for (Probe& p : cache)
        if (p.owner == id)
            return p.state;
    Probe& p = cache[next++ % cache.size()];
    if (p.space)
        p.space->freeState(p.state);
    p.owner = id;
    p.space = space;
    p.state = space->allocState();
    return p.state;
}
/// Whether \p valid(t) holds at every interior point t = i / n of a motion
/// (0 < i < n), visited in bisection order, midpoint first, so that a
/// collision is found after a few checks; stops at the first that fails.
template <typename Valid>
bool inBisectionOrder(unsigned n, Valid&& valid) {
    // Ranges [lo, hi] of indices, first in first out (a vector kept by the
    // thread: no allocation per motion).
    thread_local std::vector<std::pair<unsigned, unsigned>> ranges;
    ranges.clear();
    ranges.emplace_back(1, n - 1);
    for (size_t head = 0; head < ranges.size(); ++head) {
        const auto [lo, hi] = ranges[head];
        const unsigned mid = (lo + hi) / 2;
        if (!valid(double(mid) / n))
            return false;
        if (lo < mid)
            ranges.emplace_back(lo, mid - 1);
        if (mid < hi)
            ranges.emplace_back(mid + 1, hi);
    }
    return true;
}

}  // namespace

void releaseValidatorScratch() {
    for (Probe& p : probeCache()) {
        if (p.space)
            p.space->freeState(p.state);
        p.space.reset();
        p.state = nullptr;
        p.owner = 0;
    }
}

MotionValidator::MotionValidator(ob::SpaceInformation* si)
    : ob::MotionValidator(si), id_(nextValidatorId.fetch_add(1)) {}

bool MotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    return si_->isValid(s2) && checkInterior(s1, s2);
}

bool MotionValidator::checkInterior(const ob::State* s1, const ob::State* s2) const {
    const unsigned n = si_->getStateSpace()->validSegmentCount(s1, s2);
    if (n < 2)
        return true;
    // Level spaces interpolate and check their points on flat reals
    // (RobotProductSpace.h): OMPL's SO(3) interpolation computes a motion's
    // arc again for every point, and with the copies into states that was
    // a sixth of the drones' full level.
    if (const auto* level =
            dynamic_cast<const LevelValidityChecker*>(si_->getStateValidityChecker().get());
        level && level->flat())
        return checkFlat(*level, s1, s2, n);
    ob::State* s = probeState(id_, si_->getStateSpace());
    return inBisectionOrder(n, [&](double t) {
        si_->getStateSpace()->interpolate(s1, s2, t, s);
        return si_->isValid(s);
    });
}

bool MotionValidator::checkFlat(const LevelValidityChecker& level, const ob::State* s1,
                                const ob::State* s2, unsigned n) const {
    const RobotProductSpace& space = *level.flat();
    thread_local std::vector<double> a, b, x;
    thread_local RobotProductSpace::Motion motion;
    space.toReals(s1, a);
    space.toReals(s2, b);
    x.resize(a.size());
    motion.reset(space, a.data(), b.data());
    return inBisectionOrder(n, [&](double t) {
        motion.at(t, x.data());
        return level.isValidReals(x.data());
    });
}

bool MotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                  std::pair<ob::State*, double>& lastValid) const {
    const unsigned n = si_->getStateSpace()->validSegmentCount(s1, s2);
    ob::State* s = si_->allocState();
    bool ok = true;
    unsigned i = 1;
    for (; i <= n; ++i) {
        si_->getStateSpace()->interpolate(s1, s2, double(i) / n, s);
        if (!si_->isValid(s)) {
            ok = false;
            break;
        }
    }
    if (!ok) {
        lastValid.second = double(i - 1) / n;
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
    }
    si_->freeState(s);
    return ok;
}

}  // namespace mex
