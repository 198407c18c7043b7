#include "spaces/LevelSpace.h"

#include "spaces/RobotProductSpace.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <typeinfo>

namespace ob = ompl::base;

namespace mex {

namespace {

ob::RealVectorBounds positionBounds(const Scene& scene, int dims) {
    ob::RealVectorBounds b(dims);
    for (int i = 0; i < dims; ++i) {
        b.setLow(i, scene.workspace.min()[i]);
        b.setHigh(i, scene.workspace.max()[i]);
    }
    return b;
}

ob::StateSpacePtr jointSpace(const RobotModel& model, int joints, bool so2) {
    if (so2) {
        auto c = std::make_shared<ob::CompoundStateSpace>();
        for (int i = 0; i < joints; ++i)
            c->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        c->lock();
        return c;
    }
    auto r = std::make_shared<ob::RealVectorStateSpace>(joints);
    ob::RealVectorBounds b(joints);
    for (int i = 0; i < joints; ++i) {
        const Joint& J = model.joints()[model.activeJoints()[i]];
        b.setLow(i, J.lower);
        b.setHigh(i, J.upper);
    }
    r->setBounds(b);
    return r;
}

}  // namespace

ob::StateSpacePtr makeComponentSpace(const Scene& scene, const LevelComponent& c) {
    const RobotModel& m = *c.model;
    switch (c.space.kind) {
        case SpaceKind::Line: {
            auto s = std::make_shared<ob::RealVectorStateSpace>(1);
            s->setBounds(0.0, 1.0);
            return s;
        }
        case SpaceKind::R2:
        case SpaceKind::R3: {
            const int d = c.space.kind == SpaceKind::R2 ? 2 : 3;
            auto s = std::make_shared<ob::RealVectorStateSpace>(d);
            s->setBounds(positionBounds(scene, d));
            return s;
        }
        case SpaceKind::SE2: {
            auto s = std::make_shared<ob::SE2StateSpace>();
            s->setBounds(positionBounds(scene, 2));
            return s;
        }
        case SpaceKind::SE3: {
            auto s = std::make_shared<ob::SE3StateSpace>();
            s->setBounds(positionBounds(scene, 3));
            return s;
        }
        case SpaceKind::Rn:
            return jointSpace(m, c.space.joints, false);
        case SpaceKind::SO2n:
            return jointSpace(m, c.space.joints, true);
        case SpaceKind::SE2Rn:
        case SpaceKind::SE3Rn: {
            auto s = std::make_shared<ob::CompoundStateSpace>();
            if (c.space.kind == SpaceKind::SE2Rn) {
                auto se2 = std::make_shared<ob::SE2StateSpace>();
                se2->setBounds(positionBounds(scene, 2));
                s->addSubspace(se2, 1.0);
            } else {
                auto se3 = std::make_shared<ob::SE3StateSpace>();
                se3->setBounds(positionBounds(scene, 3));
                s->addSubspace(se3, 1.0);
            }
            s->addSubspace(jointSpace(m, c.space.joints, false), 1.0);
            s->lock();
            return s;
        }
    }
    return nullptr;
}

ob::StateSpacePtr makeLevelSpace(const Scene& scene, const Level& level) {
    auto s = std::make_shared<RobotProductSpace>();
    for (const auto& c : level.components)
        s->addSubspace(makeComponentSpace(scene, c), 1.0);
    s->lock();
    return s;
}

LevelValidityChecker::LevelValidityChecker(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const CollisionChecker> checker)
    : ob::StateValidityChecker(si), checker_(std::move(checker)) {}

const RobotProductSpace* LevelValidityChecker::flat() const {
    // Asked each time: the space is set up (and knows whether it is flat)
    // only after its space information has its checker.
    return flatSpace(*si_->getStateSpace());
}

bool LevelValidityChecker::isValid(const ob::State* state) const {
    thread_local std::vector<double> x;
    toReals(*si_->getStateSpace(), state, x);
    if (const RobotProductSpace* flat = this->flat())
        return flat->realsInBounds(x.data()) && checker_->isValid(x.data());
    return si_->satisfiesBounds(state) && checker_->isValid(x.data());
}

bool LevelValidityChecker::isValidReals(const double* x) const {
    const RobotProductSpace* space = flat();
    assert(space && "isValidReals() needs a flat space");
    return space->realsInBounds(x) && checker_->isValid(x);
}

ob::SpaceInformationPtr makeSpaceInformation(const Scene& scene, const Level& level,
                                             std::shared_ptr<const CollisionChecker> checker,
                                             double resolution) {
    auto si = std::make_shared<ob::SpaceInformation>(makeLevelSpace(scene, level));
    si->setStateValidityChecker(std::make_shared<LevelValidityChecker>(si, std::move(checker)));
    si->setStateValidityCheckingResolution(resolution);
    si->setup();
    return si;
}

void toReals(const ob::StateSpace& space, const ob::State* s, std::vector<double>& out) {
    // typeid, not dynamic_cast: this runs for every check, and a level's
    // space is a RobotProductSpace exactly.
    if (typeid(space) == typeid(RobotProductSpace))
        static_cast<const RobotProductSpace&>(space).toReals(s, out);
    else
        space.copyToReals(out, s);
}

const RobotProductSpace* flatSpace(const ob::StateSpace& space) {
    if (typeid(space) != typeid(RobotProductSpace))
        return nullptr;
    const auto& product = static_cast<const RobotProductSpace&>(space);
    return product.flat() ? &product : nullptr;
}

bool distanceOnReals(const ob::StateSpace& space) {
    return flatSpace(space) != nullptr;
}

double realsDistance(const ob::StateSpace& space, const double* a, const double* b) {
    return static_cast<const RobotProductSpace&>(space).realsDistance(a, b);
}

void fromReals(const ob::StateSpace& space, const std::vector<double>& in, ob::State* s) {
    if (typeid(space) == typeid(RobotProductSpace))
        static_cast<const RobotProductSpace&>(space).fromReals(in.data(), s);
    else
        space.copyFromReals(s, in);
}

}  // namespace mex
