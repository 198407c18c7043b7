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
    return si_->isValid(state(x).get());
}

double LevelContext::distance(const std::vector<double>& a, const std::vector<double>& b) const {
    return si_->distance(state(a).get(), state(b).get());
}

bool LevelContext::checkMotion(const std::vector<double>& a, const std::vector<double>& b) const {
    return checkMotion(a, b, si_);
}

bool LevelContext::checkMotion(const std::vector<double>& a, const std::vector<double>& b,
                               const ob::SpaceInformationPtr& si) const {
    return si->checkMotion(state(a).get(), state(b).get());
}

std::vector<double> LevelContext::interpolate(const std::vector<double>& a,
                                              const std::vector<double>& b, double t) const {
    const OwnedState sa = state(a), sb = state(b);
    si_->getStateSpace()->interpolate(sa.get(), sb.get(), t, sa.get());
    return reals(sa.get());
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
    std::vector<OwnedState> states;
    for (const auto& x : path)
        states.push_back(state(x));
    bool ok = si->isValid(states.front().get());
    for (size_t i = 1; ok && i < states.size(); ++i)
        ok = si->checkMotion(states[i - 1].get(), states[i].get());
    return ok;
}

LevelContext::OwnedState LevelContext::state(const std::vector<double>& x) const {
    OwnedState s(si_->allocState(), StateDeleter{si_.get()});
    si_->getStateSpace()->copyFromReals(s.get(), x);
    return s;
}

std::vector<double> LevelContext::reals(const ob::State* s) const {
    std::vector<double> x;
    si_->getStateSpace()->copyToReals(x, s);
    return x;
}

}  // namespace mex
