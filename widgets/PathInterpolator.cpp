#include "PathInterpolator.h"

#include <algorithm>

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
    ompl::base::State* a = space_->allocState();
    ompl::base::State* b = space_->allocState();
    for (size_t i = 1; i < path_.size(); ++i) {
        fromReals(*space_, path_[i - 1], a);
        fromReals(*space_, path_[i], b);
        cumulative_.push_back(cumulative_.back() + space_->distance(a, b));
    }
    space_->freeState(a);
    space_->freeState(b);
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
    ompl::base::State* a = space_->allocState();
    ompl::base::State* b = space_->allocState();
    ompl::base::State* x = space_->allocState();
    fromReals(*space_, path_[i - 1], a);
    fromReals(*space_, path_[i], b);
    space_->interpolate(a, b, t, x);
    std::vector<double> out;
    toReals(*space_, x, out);
    for (ompl::base::State* st : {a, b, x})
        space_->freeState(st);
    return out;
}

}  // namespace mex
