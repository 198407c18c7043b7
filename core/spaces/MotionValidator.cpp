#include "spaces/MotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <queue>

namespace ob = ompl::base;

namespace mex {

MotionValidator::MotionValidator(ob::SpaceInformation* si) : ob::MotionValidator(si) {}

bool MotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    if (!si_->isValid(s2))
        return false;
    const unsigned n = si_->getStateSpace()->validSegmentCount(s1, s2);
    if (n < 2)
        return true;
    ob::State* s = si_->allocState();
    // Bisection order over the n-1 interior points: ranges [lo, hi] of indices.
    std::queue<std::pair<unsigned, unsigned>> ranges;
    ranges.emplace(1, n - 1);
    bool ok = true;
    while (ok && !ranges.empty()) {
        const auto [lo, hi] = ranges.front();
        ranges.pop();
        const unsigned mid = (lo + hi) / 2;
        si_->getStateSpace()->interpolate(s1, s2, double(mid) / n, s);
        ok = si_->isValid(s);
        if (lo < mid)
            ranges.emplace(lo, mid - 1);
        if (mid < hi)
            ranges.emplace(mid + 1, hi);
    }
    si_->freeState(s);
    return ok;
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
