#include "spaces/PathInterpolator.h"

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <cmath>

#include "spaces/LevelSpace.h"

namespace mex {

PathInterpolator::PathInterpolator(const Scene& scene, const Level& level, const Path& path) {
    for (const auto& x : path)
        if (static_cast<int>(x.size()) != level.reals())
            return;
    if (path.empty())
        return;
    space_ = makeLevelSpace(scene, level);
    space_->setup();
    path_ = path;
    cumulative_.assign(1, 0.0);
    ompl::base::ScopedState<> a(space_), b(space_);
    for (size_t i = 1; i < path_.size(); ++i) {
        fromReals(*space_, path_[i - 1], a.get());
        fromReals(*space_, path_[i], b.get());
        cumulative_.push_back(cumulative_.back() + space_->distance(a.get(), b.get()));
    }
}

PathInterpolator::~PathInterpolator() = default;
PathInterpolator::PathInterpolator(PathInterpolator&&) noexcept = default;
PathInterpolator& PathInterpolator::operator=(PathInterpolator&&) noexcept = default;

std::vector<double> PathInterpolator::waypointFractions() const {
    std::vector<double> out;
    const double total = length();
    for (double c : cumulative_)
        out.push_back(total > 0.0 ? c / total : 0.0);
    return out;
}

double PathInterpolator::durationHint() const {
    if (empty())
        return 0.0;
    const double extent = space_->getMaximumExtent();
    return extent > 0.0 ? std::clamp(length() / (0.25 * extent), 2.0, 12.0) : 2.0;
}

std::vector<double> PathInterpolator::at(double s) const {
    if (path_.empty())
        return {};
    const double total = length();
    if (path_.size() == 1 || total <= 0.0)
        return path_.front();
    const double d = std::clamp(s, 0.0, 1.0) * total;
    // The segment [i-1, i] holding arc length d.
    size_t i = std::upper_bound(cumulative_.begin(), cumulative_.end(), d) - cumulative_.begin();
    if (i >= path_.size())
        return path_.back();
    i = std::max<size_t>(i, 1);
    const double seg = cumulative_[i] - cumulative_[i - 1];
    const double t = seg > 0.0 ? (d - cumulative_[i - 1]) / seg : 0.0;
    ompl::base::ScopedState<> a(space_), b(space_), x(space_);
    fromReals(*space_, path_[i - 1], a.get());
    fromReals(*space_, path_[i], b.get());
    space_->interpolate(a.get(), b.get(), t, x.get());
    std::vector<double> out;
    toReals(*space_, x.get(), out);
    return out;
}

Path PathInterpolator::densified(double stepFraction, int maxSteps) const {
    if (path_.size() < 2)
        return path_;
    Path out{path_.front()};
    const double extent = space_->getMaximumExtent();
    ompl::base::ScopedState<> a(space_), b(space_), x(space_);
    std::vector<double> reals;
    for (size_t i = 1; i < path_.size(); ++i) {
        const double d = cumulative_[i] - cumulative_[i - 1];
        const int steps =
            extent > 0.0 && stepFraction > 0.0
                ? std::clamp(static_cast<int>(std::ceil(d / (stepFraction * extent))), 1, maxSteps)
                : 1;
        fromReals(*space_, path_[i - 1], a.get());
        fromReals(*space_, path_[i], b.get());
        for (int k = 1; k <= steps; ++k) {
            space_->interpolate(a.get(), b.get(), static_cast<double>(k) / steps, x.get());
            toReals(*space_, x.get(), reals);
            out.push_back(reals);
        }
    }
    return out;
}

}  // namespace mex
