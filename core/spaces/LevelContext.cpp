#include "spaces/LevelContext.h"

#include <array>
#include <atomic>

#include "spaces/LevelSpace.h"
#include "spaces/MotionValidator.h"
#include "spaces/RobotProductSpace.h"
#include "spaces/ThreadScratch.h"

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

/// Numbers the contexts, so that scratch states are never reused for another
/// context's space (an address can come back after a context is gone).
std::atomic<std::uint64_t> nextContextId{1};

/// Two OMPL states of one context's space that a thread reuses: distance,
/// interpolation and the checks run millions of times (path lengths,
/// resampling, the optimizer, the roadmaps), and allocating their states was
/// a fifth of an expansion.
struct Scratch {
    std::uint64_t owner = 0;
    const ob::StateSpace* key = nullptr;  ///< si() and fineSi() have spaces of their own.
    ob::StateSpacePtr space;              ///< Kept alive to free the states.
    ob::State* a = nullptr;
    ob::State* b = nullptr;
    void reset(std::uint64_t id, const ob::StateSpacePtr& s) {
        release();
        owner = id;
        key = s.get();
        space = s;
        a = space->allocState();
        b = space->allocState();
    }
    void release() {
        if (space) {
            space->freeState(a);
            space->freeState(b);
        }
        space.reset();
    }
    ~Scratch() { release(); }
    Scratch() = default;
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
};

/// This thread's scratch states for context \p id and \p space (a few at
/// once: an expansion works on its level, finely and coarsely, and the one
/// below). A caller holds them only while it makes no other call here.
std::array<Scratch, 8>& threadScratch() {
    thread_local std::array<Scratch, 8> cache;
    return cache;
}

Scratch& scratch(std::uint64_t id, const ob::StateSpacePtr& space) {
    std::array<Scratch, 8>& cache = threadScratch();
    thread_local unsigned next = 0;
    for (Scratch& s : cache)
        if (s.owner == id && s.key == space.get())
            return s;
    Scratch& s = cache[next++ % cache.size()];
    s.reset(id, space);
    return s;
}

/// This thread's scratch states of \p space (context \p id), holding a and b.
Scratch& holding(std::uint64_t id, const ob::StateSpacePtr& space, const std::vector<double>& a,
                 const std::vector<double>& b) {
    Scratch& s = scratch(id, space);
    fromReals(*space, a, s.a);
    fromReals(*space, b, s.b);
    return s;
}

/// \p si's checker if it checks flat reals (every level space's does once
/// set up, LevelSpace.h), else null. makeSi() gives every space information
/// a LevelValidityChecker, and nothing here replaces it.
const LevelValidityChecker* flatChecker(const ob::SpaceInformation& si) {
    const auto& checker = static_cast<const LevelValidityChecker&>(*si.getStateValidityChecker());
    return checker.flat() ? &checker : nullptr;
}

}  // namespace

void releaseThreadScratch() {
    releaseValidatorScratch();
    for (Scratch& s : threadScratch()) {
        s.release();
        s.owner = 0;
        s.key = nullptr;
    }
}

LevelContext::LevelContext(const Scene& scene, const Level& level, double resolution)
    : scene_(scene),
      level_(level),
      checker_(std::make_shared<CollisionChecker>(scene, level)),
      si_(makeSi(scene, level, checker_, resolution)),
      fineSi_(makeSi(scene, level, checker_, resolution / 10.0)),
      resolution_(resolution),
      sampler_(scene, level) {
    measure_ = si_->getMaximumExtent();
    distanceOnReals_ = distanceOnReals(*si_->getStateSpace());
    id_ = nextContextId.fetch_add(1);
    for (const LevelComponent& c : level_.components)
        radii_.push_back(c.model && c.space.rootInPlane() ? inscribedSphereRadius(*c.model) : 0.0);
}

const ob::SpaceInformationPtr& LevelContext::erodedSi() const {
    std::call_once(erodedOnce_, [this] {
        erodedSi_ =
            makeSi(scene_, level_, std::make_shared<CollisionChecker>(scene_, level_, kErosion),
                   resolution_);
    });
    return erodedSi_;
}

bool LevelContext::isValid(const std::vector<double>& x) const {
    if (const LevelValidityChecker* flat = flatChecker(*si_))  // no copies into a state
        return flat->isValidReals(x.data());
    const ob::StateSpacePtr& space = si_->getStateSpace();
    Scratch& s = scratch(id_, space);
    fromReals(*space, x, s.a);
    return si_->isValid(s.a);
}

double LevelContext::distance(const std::vector<double>& a, const std::vector<double>& b) const {
    const ob::StateSpacePtr& space = si_->getStateSpace();
    if (distanceOnReals_)  // every level, once set up: no copies into states
        return realsDistance(*space, a.data(), b.data());
    Scratch& s = holding(id_, space, a, b);
    return space->distance(s.a, s.b);
}

bool LevelContext::checkMotion(const std::vector<double>& a, const std::vector<double>& b) const {
    return checkMotion(a, b, si_);
}

bool LevelContext::checkMotion(const std::vector<double>& a, const std::vector<double>& b,
                               const ob::SpaceInformationPtr& si) const {
    const ob::StateSpacePtr& space = si->getStateSpace();
    Scratch& s = holding(id_, space, a, b);
    return si->checkMotion(s.a, s.b);
}

bool LevelContext::checkBetween(const std::vector<double>& a, const std::vector<double>& b,
                                const ob::SpaceInformationPtr& si) const {
    const ob::StateSpacePtr& space = si->getStateSpace();
    Scratch& s = holding(id_, space, a, b);
    // Every space information of a level has our validator (makeSi); any
    // other checks b too, which is still right.
    if (const auto* v = dynamic_cast<const MotionValidator*>(si->getMotionValidator().get()))
        return v->checkInterior(s.a, s.b);
    return si->checkMotion(s.a, s.b);
}

std::vector<double> LevelContext::interpolate(const std::vector<double>& a,
                                              const std::vector<double>& b, double t) const {
    if (const LevelValidityChecker* flat = flatChecker(*si_)) {
        thread_local RobotProductSpace::Motion motion;
        motion.reset(*flat->flat(), a.data(), b.data());
        std::vector<double> x(a.size());
        motion.at(t, x.data());
        return x;
    }
    const ob::StateSpacePtr& space = si_->getStateSpace();
    Scratch& s = holding(id_, space, a, b);
    space->interpolate(s.a, s.b, t, s.a);
    return reals(s.a);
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
    fromReals(*si_->getStateSpace(), x, s.get());
    return s;
}

std::vector<double> LevelContext::reals(const ob::State* s) const {
    std::vector<double> x;
    toReals(*si_->getStateSpace(), s, x);
    return x;
}

}  // namespace mex
