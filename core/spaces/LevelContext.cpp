#include "spaces/LevelContext.h"

#include "spaces/LevelSpace.h"
#include "spaces/MotionValidator.h"

namespace ob = ompl::base;

namespace mex {

namespace {

ob::SpaceInformationPtr makeSi(const Scene& scene, const Level& level,
                               std::shared_ptr<const CollisionChecker> c, double resolution) {
    auto si = std::make_shared<ob::SpaceInformation>(makeLevelSpace(scene, level));
    si->setStateValidityChecker(std::make_shared<LevelValidityChecker>(si, std::move(c)));
    si->setStateValidityCheckingResolution(resolution);
    si->setMotionValidator(std::make_shared<MotionValidator>(si.get()));
    si->setup();
    return si;
}

}  // namespace

LevelContext::LevelContext(const Scene& scene, const Level& level, double resolution)
    : scene_(scene),
      level_(level),
      checker_(std::make_shared<CollisionChecker>(scene, level)),
      si_(makeSi(scene, level, checker_, resolution)),
      fineSi_(makeSi(scene, level, checker_, resolution / 10.0)),
      sampler_(scene, level) {
    measure_ = si_->getMaximumExtent();
}

bool LevelContext::isValid(const std::vector<double>& x) const {
    ob::State* s = state(x);
    const bool ok = si_->isValid(s);
    si_->freeState(s);
    return ok;
}

double LevelContext::distance(const std::vector<double>& a, const std::vector<double>& b) const {
    ob::State* sa = state(a);
    ob::State* sb = state(b);
    const double d = si_->distance(sa, sb);
    si_->freeState(sa);
    si_->freeState(sb);
    return d;
}

bool LevelContext::checkMotion(const std::vector<double>& a, const std::vector<double>& b) const {
    return checkMotion(a, b, si_);
}

bool LevelContext::checkMotion(const std::vector<double>& a, const std::vector<double>& b,
                               const ob::SpaceInformationPtr& si) const {
    ob::State* sa = state(a);
    ob::State* sb = state(b);
    const bool ok = si->checkMotion(sa, sb);
    si_->freeState(sa);
    si_->freeState(sb);
    return ok;
}

std::vector<double> LevelContext::interpolate(const std::vector<double>& a,
                                              const std::vector<double>& b, double t) const {
    ob::State* sa = state(a);
    ob::State* sb = state(b);
    si_->getStateSpace()->interpolate(sa, sb, t, sa);
    std::vector<double> out = reals(sa);
    si_->freeState(sa);
    si_->freeState(sb);
    return out;
}

double LevelContext::length(const Path& path) const {
    double l = 0.0;
    for (size_t i = 1; i < path.size(); ++i)
        l += distance(path[i - 1], path[i]);
    return l;
}

bool LevelContext::pathValid(const Path& path, const ob::SpaceInformationPtr& si) const {
    if (path.empty())
        return false;
    std::vector<ob::State*> states;
    for (const auto& x : path)
        states.push_back(state(x));
    bool ok = si->isValid(states.front());
    for (size_t i = 1; ok && i < states.size(); ++i)
        ok = si->checkMotion(states[i - 1], states[i]);
    for (ob::State* s : states)
        si_->freeState(s);
    return ok;
}

ob::State* LevelContext::state(const std::vector<double>& x) const {
    ob::State* s = si_->allocState();
    si_->getStateSpace()->copyFromReals(s, x);
    return s;
}

std::vector<double> LevelContext::reals(const ob::State* s) const {
    std::vector<double> x;
    si_->getStateSpace()->copyToReals(x, s);
    return x;
}

}  // namespace mex
