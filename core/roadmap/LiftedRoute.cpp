#include "roadmap/LiftedRoute.h"

#include <algorithm>
#include <cmath>

#include "minima/Deformation.h"

namespace mex {

namespace {

/// \p b (a configuration of level k-1) lifted onto level k with the fiber
/// that \p c's configuration \p from has.
std::vector<double> liftWithFiberOf(const FiberBundle& bundle, int k, const LevelContext& top,
                                    const std::vector<double>& b, const std::vector<double>& from) {
    std::vector<double> f(bundle.fiberReals(k - 1)), x(top.level().reals());
    bundle.fiber(k - 1, from.data(), f.data());
    bundle.lift(k - 1, b.data(), f.data(), x.data());
    return x;
}

}  // namespace

LiftedRoute::LiftedRoute(const FiberBundle& bundle, int k, const LevelContext& base,
                         const LevelContext& top, const Path& minimum, double step)
    : bundle_(bundle), k_(k), base_(base), top_(top) {
    const int n = std::max(2, static_cast<int>(std::ceil(2.0 * base.length(minimum) / step)) + 1);
    minimum_ = resample(base, minimum, n);
    const std::vector<double>&start = top.level().start, &goal = top.level().goal;
    for (int i = 0; i < n; ++i)
        path_.push_back(i == 0 ? start
                        : i == n - 1
                            ? goal
                            : top.interpolate(liftWithFiberOf(bundle, k, top, minimum_[i], start),
                                              liftWithFiberOf(bundle, k, top, minimum_[i], goal),
                                              double(i) / (n - 1)));
    // Each waypoint, then the motion to it, as a tree's step is checked.
    auto passes = [&](size_t from, size_t to) {
        return top.isValid(path_[to]) && top.checkBetween(path_[from], path_[to], top.si());
    };
    const size_t last = path_.size() - 1;
    while (prefixEnd_ < last && passes(prefixEnd_, prefixEnd_ + 1))
        ++prefixEnd_;
    suffixBegin_ = last;
    while (suffixBegin_ > prefixEnd_ + 1 && passes(suffixBegin_, suffixBegin_ - 1))
        --suffixBegin_;
}

Path LiftedRoute::prefix() const {
    return Path(path_.begin() + 1, path_.begin() + static_cast<long>(prefixEnd_) + 1);
}

Path LiftedRoute::suffix() const {
    Path out(path_.begin() + static_cast<long>(suffixBegin_), path_.end() - 1);
    std::reverse(out.begin(), out.end());
    return out;
}

bool LiftedRoute::sampleGap(Rng& rng, double spread, std::vector<double>& x) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double s =
        static_cast<double>(prefixEnd_) + u(rng) * static_cast<double>(suffixBegin_ - prefixEnd_);
    const size_t i = std::min(suffixBegin_ - 1, static_cast<size_t>(s));
    std::vector<double> b = base_.interpolate(minimum_[i], minimum_[i + 1], s - double(i));
    std::normal_distribution<double> n(0.0, spread / std::sqrt(double(b.size())));
    for (double& v : b)
        v += n(rng);
    base_.sampler().normalize(b.data());
    if (!base_.isValid(b))
        return false;
    std::vector<double> any(top_.level().reals());
    top_.sampler().sample(rng, any.data());
    const double t = s / static_cast<double>(path_.size() - 1);
    const std::vector<double> straight =
        top_.interpolate(liftWithFiberOf(bundle_, k_, top_, b, top_.level().start),
                         liftWithFiberOf(bundle_, k_, top_, b, top_.level().goal), t);
    x = top_.interpolate(straight, liftWithFiberOf(bundle_, k_, top_, b, any),
                         u(rng) * kFiberSpread);
    return true;
}

}  // namespace mex
