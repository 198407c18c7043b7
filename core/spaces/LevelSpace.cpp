#include "spaces/LevelSpace.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <algorithm>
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

namespace {

/// Robots combine by the Euclidean norm of their own distances. OMPL's
/// compound space adds them (an L1 norm), under which every monotone
/// schedule of two robots is equally short and "the" minimum is not unique.
/// Component-wise interpolation stays the geodesic of this product metric.
class RobotProductSpace : public ob::CompoundStateSpace {
  public:
    void setup() override {
        ob::CompoundStateSpace::setup();
        // OMPL copies reals value by value, each found through its chain of
        // components and a virtual call: millions of copies (every distance,
        // interpolation and check of the explorer's flat paths) made that a
        // seventh of an expansion. The values of one leaf space lie side by
        // side in a state, so each leaf's are copied as one block, in the
        // order of OMPL's value locations, and a real vector's or an angle's
        // are found without the virtual call; all checked on a test state.
        blocks_.clear();
        ob::State* test = allocState();
        const auto& locations = getValueLocations();
        const double* next = nullptr;
        for (std::size_t i = 0; i < locations.size(); ++i) {
            const ValueLocation& l = locations[i];
            const double* at = getValueAddressAtLocation(test, l);
            if (blocks_.empty() || at != next || blocks_.back().leaf != l.stateLocation.space ||
                blocks_.back().chain != l.stateLocation.chain) {
                Block b{l.stateLocation.chain,
                        l.stateLocation.space,
                        static_cast<unsigned>(l.index),
                        i,
                        0,
                        Leaf::Other};
                const int type = b.leaf->getType();
                b.kind = type == ob::STATE_SPACE_REAL_VECTOR ? Leaf::RealVector
                         : type == ob::STATE_SPACE_SO2       ? Leaf::SO2
                                                             : Leaf::Other;
                if (valuesAt(b, leafOf(test, b)) != at)
                    b.kind = Leaf::Other;
                blocks_.push_back(std::move(b));
            }
            ++blocks_.back().count;
            next = at + 1;
        }
        freeState(test);
        reals_ = locations.size();
        realDims_.clear();
        for (unsigned i = 0; i < componentCount_; ++i) {
            const ob::StateSpace& component = *components_[i];
            if (typeid(component) == typeid(ob::RealVectorStateSpace))  // not a subclass
                realDims_.push_back(component.getDimension());
        }
        if (realDims_.size() != componentCount_)
            realDims_.clear();
    }
    /// Whether every component is a real vector space.
    bool onReals() const { return !realDims_.empty(); }
    /// distance() on flat reals, for onReals() spaces: each component's as
    /// RealVectorStateSpace::distance() computes it, combined as distance()
    /// combines them, in the same order of operations.
    double realsDistance(const double* a, const double* b) const {
        double sum = 0.0;
        for (std::size_t i = 0; i < realDims_.size(); ++i) {
            double squares = 0.0;
            for (unsigned k = 0; k < realDims_[i]; ++k) {
                const double diff = *a++ - *b++;
                squares += diff * diff;
            }
            const double d = weights_[i] * std::sqrt(squares);
            sum += d * d;
        }
        return std::sqrt(sum);
    }
    /// copyFromReals(), a block at a time.
    void fromReals(const double* in, ob::State* s) const {
        for (const Block& b : blocks_) {
            double* v = valuesAt(b, leafOf(s, b));
            // Blocks are short (a position, an angle): a loop, not memmove.
            for (std::size_t k = 0; k < b.count; ++k)
                v[k] = in[b.offset + k];
        }
    }
    /// copyToReals(), a block at a time.
    void toReals(const ob::State* s, std::vector<double>& out) const {
        out.resize(reals_);
        for (const Block& b : blocks_) {
            const double* v = valuesAt(b, const_cast<ob::State*>(leafOf(s, b)));
            for (std::size_t k = 0; k < b.count; ++k)
                out[b.offset + k] = v[k];
        }
    }
    double distance(const ob::State* a, const ob::State* b) const override {
        const auto* ca = a->as<ob::CompoundState>();
        const auto* cb = b->as<ob::CompoundState>();
        double sum = 0.0;
        for (unsigned i = 0; i < componentCount_; ++i) {
            const double d =
                weights_[i] * components_[i]->distance(ca->components[i], cb->components[i]);
            sum += d * d;
        }
        return std::sqrt(sum);
    }
    double getMaximumExtent() const override {
        double sum = 0.0;
        for (unsigned i = 0; i < componentCount_; ++i) {
            const double e = weights_[i] * components_[i]->getMaximumExtent();
            sum += e * e;
        }
        return std::sqrt(sum);
    }

  private:
    /// Leaf spaces whose values are found without a virtual call.
    enum class Leaf { RealVector, SO2, Other };
    /// Values of one leaf space that lie side by side in every state.
    struct Block {
        std::vector<std::size_t> chain;  ///< Components from the root to the leaf.
        const ob::StateSpace* leaf;
        unsigned index;      ///< The leaf's index of the first value.
        std::size_t offset;  ///< Its place among the reals.
        std::size_t count;
        Leaf kind;
    };
    /// The address of block \p b's first value in its leaf state \p leaf.
    static double* valuesAt(const Block& b, ob::State* leaf) {
        switch (b.kind) {
            case Leaf::RealVector:
                return leaf->as<ob::RealVectorStateSpace::StateType>()->values + b.index;
            case Leaf::SO2:
                return &leaf->as<ob::SO2StateSpace::StateType>()->value;
            case Leaf::Other:
                break;
        }
        return b.leaf->getValueAddressAtIndex(leaf, b.index);
    }
    /// The leaf state of \p s that holds block \p b (State or const State).
    template <typename S>
    static S* leafOf(S* s, const Block& b) {
        for (std::size_t c : b.chain)
            s = s->template as<ob::CompoundState>()->components[c];
        return s;
    }
    std::vector<Block> blocks_;
    std::size_t reals_ = 0;
    std::vector<unsigned> realDims_;  ///< Of each component, when all are real vectors.
};

}  // namespace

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

bool LevelValidityChecker::isValid(const ob::State* state) const {
    thread_local std::vector<double> x;
    toReals(*si_->getStateSpace(), state, x);
    return si_->satisfiesBounds(state) && checker_->isValid(x.data());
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

bool distanceOnReals(const ob::StateSpace& space) {
    return typeid(space) == typeid(RobotProductSpace) &&
           static_cast<const RobotProductSpace&>(space).onReals();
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
