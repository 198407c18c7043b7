#include "spaces/RobotProductSpace.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include <cmath>
#include <limits>
#include <typeinfo>

namespace ob = ompl::base;

namespace mex {

namespace {

/// OMPL's tolerance on a quaternion's norm (MAX_QUATERNION_NORM_ERROR in
/// SO3StateSpace.cpp, not in its headers).
constexpr double kQuaternionNormError = 1e-9;
constexpr double kPi = M_PI;

/// OMPL's SO(3) arc length between unit quaternions \p p and \p q (x, y, z, w).
double arcLength(const double* p, const double* q) {
    const double dq = std::fabs(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3]);
    return dq > 1.0 - kQuaternionNormError ? 0.0 : std::acos(dq);
}

}  // namespace

void RobotProductSpace::setup() {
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
                     : type == ob::STATE_SPACE_SO3       ? Leaf::SO3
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

    // The tree of the flat operations, its leaves' offsets checked against
    // the value locations: a leaf's first value must be where OMPL puts it.
    nodes_.clear();
    roots_.clear();
    so3_.clear();
    flat_ = true;
    std::size_t offset = 0;
    for (unsigned i = 0; i < componentCount_ && flat_; ++i) {
        const long n = addNode(*components_[i], offset);
        flat_ = n >= 0;
        if (flat_)
            roots_.push_back(static_cast<std::size_t>(n));
    }
    flat_ = flat_ && offset == reals_;
    for (const Node& n : nodes_)
        if (flat_ && n.kind != Leaf::Other)
            flat_ = n.offset < locations.size() &&
                    locations[n.offset].stateLocation.space == n.space &&
                    locations[n.offset].index == 0;
}

long RobotProductSpace::addNode(const ob::StateSpace& space, std::size_t& offset) {
    Node node;
    node.space = &space;
    node.offset = offset;
    // Exact types, not subclasses: a subclass may measure or interpolate
    // otherwise (OMPL's Dubins space is an SE(2) compound by its type).
    const std::type_info& type = typeid(space);
    if (type == typeid(ob::RealVectorStateSpace)) {
        node.kind = Leaf::RealVector;
        node.dimension = space.getDimension();
    } else if (type == typeid(ob::SO2StateSpace)) {
        node.kind = Leaf::SO2;
        node.dimension = 1;
    } else if (type == typeid(ob::SO3StateSpace)) {
        node.kind = Leaf::SO3;
        node.dimension = 4;  // the quaternion's values, x, y, z, w
    } else if (type == typeid(ob::CompoundStateSpace) || type == typeid(ob::SE2StateSpace) ||
               type == typeid(ob::SE3StateSpace)) {
        const auto& compound = *space.as<ob::CompoundStateSpace>();
        for (unsigned i = 0; i < compound.getSubspaceCount(); ++i) {
            const long child = addNode(*compound.getSubspace(i), offset);
            if (child < 0)
                return -1;
            node.children.push_back(static_cast<std::size_t>(child));
            node.weights.push_back(compound.getSubspaceWeight(i));
        }
        nodes_.push_back(std::move(node));
        return static_cast<long>(nodes_.size() - 1);
    } else {
        return -1;
    }
    offset += node.dimension;
    if (node.kind == Leaf::SO3)
        so3_.push_back(nodes_.size());
    nodes_.push_back(std::move(node));
    return static_cast<long>(nodes_.size() - 1);
}

double* RobotProductSpace::valuesAt(const Block& b, ob::State* leaf) {
    switch (b.kind) {
        case Leaf::RealVector:
            return leaf->as<ob::RealVectorStateSpace::StateType>()->values + b.index;
        case Leaf::SO2:
            return &leaf->as<ob::SO2StateSpace::StateType>()->value;
        case Leaf::SO3:
            return &leaf->as<ob::SO3StateSpace::StateType>()->x + b.index;
        case Leaf::Other:
            break;
    }
    return b.leaf->getValueAddressAtIndex(leaf, b.index);
}

void RobotProductSpace::fromReals(const double* in, ob::State* s) const {
    for (const Block& b : blocks_) {
        double* v = valuesAt(b, leafOf(s, b));
        // Blocks are short (a position, an angle): a loop, not memmove.
        for (std::size_t k = 0; k < b.count; ++k)
            v[k] = in[b.offset + k];
    }
}

void RobotProductSpace::toReals(const ob::State* s, std::vector<double>& out) const {
    out.resize(reals_);
    for (const Block& b : blocks_) {
        const double* v = valuesAt(b, const_cast<ob::State*>(leafOf(s, b)));
        for (std::size_t k = 0; k < b.count; ++k)
            out[b.offset + k] = v[k];
    }
}

double RobotProductSpace::distance(const ob::State* a, const ob::State* b) const {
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

double RobotProductSpace::getMaximumExtent() const {
    double sum = 0.0;
    for (unsigned i = 0; i < componentCount_; ++i) {
        const double e = weights_[i] * components_[i]->getMaximumExtent();
        sum += e * e;
    }
    return std::sqrt(sum);
}

double RobotProductSpace::nodeDistance(std::size_t n, const double* a, const double* b) const {
    const Node& node = nodes_[n];
    const double* x = a + node.offset;
    const double* y = b + node.offset;
    switch (node.kind) {
        case Leaf::RealVector: {
            double squares = 0.0;
            for (unsigned k = 0; k < node.dimension; ++k) {
                const double diff = x[k] - y[k];
                squares += diff * diff;
            }
            return std::sqrt(squares);
        }
        case Leaf::SO2: {
            const double d = std::fabs(x[0] - y[0]);
            return d > kPi ? 2.0 * kPi - d : d;
        }
        case Leaf::SO3:
            return arcLength(x, y);
        case Leaf::Other:
            break;
    }
    double sum = 0.0;  // a compound: OMPL adds its weighted components
    for (std::size_t i = 0; i < node.children.size(); ++i)
        sum += node.weights[i] * nodeDistance(node.children[i], a, b);
    return sum;
}

double RobotProductSpace::realsDistance(const double* a, const double* b) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < roots_.size(); ++i) {
        const double d = weights_[i] * nodeDistance(roots_[i], a, b);
        sum += d * d;
    }
    return std::sqrt(sum);
}

bool RobotProductSpace::realsInBounds(const double* x) const {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (const Node& node : nodes_) {
        const double* v = x + node.offset;
        switch (node.kind) {
            case Leaf::RealVector: {
                const auto& bounds = node.space->as<ob::RealVectorStateSpace>()->getBounds();
                for (unsigned k = 0; k < node.dimension; ++k)
                    if (v[k] - eps > bounds.high[k] || v[k] + eps < bounds.low[k])
                        return false;
                break;
            }
            case Leaf::SO2:
                if (!(v[0] < kPi && v[0] >= -kPi))
                    return false;
                break;
            case Leaf::SO3: {
                const double squared = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3];
                const double norm = std::fabs(squared - 1.0) > eps ? std::sqrt(squared) : 1.0;
                if (!(std::fabs(norm - 1.0) < kQuaternionNormError))
                    return false;
                break;
            }
            case Leaf::Other:
                break;
        }
    }
    return true;
}

void RobotProductSpace::Motion::reset(const RobotProductSpace& space, const double* a,
                                      const double* b) {
    space_ = &space;
    a_ = a;
    b_ = b;
    arcs_.clear();
    for (std::size_t n : space.so3_) {
        const double* p = a + space.nodes_[n].offset;
        const double* q = b + space.nodes_[n].offset;
        Arc arc{arcLength(p, q), 0.0, false, true};
        if (arc.theta > std::numeric_limits<double>::epsilon()) {
            arc.still = false;
            arc.inverseSine = 1.0 / std::sin(arc.theta);
            arc.flip = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0;
        }
        arcs_.push_back(arc);
    }
}

void RobotProductSpace::Motion::at(double t, double* out) const {
    std::size_t arc = 0;
    for (const Node& node : space_->nodes_) {
        const double* x = a_ + node.offset;
        const double* y = b_ + node.offset;
        double* v = out + node.offset;
        switch (node.kind) {
            case Leaf::RealVector:
                for (unsigned k = 0; k < node.dimension; ++k)
                    v[k] = x[k] + (y[k] - x[k]) * t;
                break;
            case Leaf::SO2: {
                double diff = y[0] - x[0];
                if (std::fabs(diff) <= kPi) {
                    v[0] = x[0] + diff * t;
                } else {
                    diff = diff > 0.0 ? 2.0 * kPi - diff : -2.0 * kPi - diff;
                    v[0] = x[0] - diff * t;
                    if (v[0] > kPi)
                        v[0] -= 2.0 * kPi;
                    else if (v[0] < -kPi)
                        v[0] += 2.0 * kPi;
                }
                break;
            }
            case Leaf::SO3: {
                const Arc& r = arcs_[arc++];
                if (r.still) {
                    for (int k = 0; k < 4; ++k)
                        v[k] = x[k];
                    break;
                }
                const double s0 = std::sin((1.0 - t) * r.theta);
                const double s1 = r.flip ? -std::sin(t * r.theta) : std::sin(t * r.theta);
                for (int k = 0; k < 4; ++k)
                    v[k] = (x[k] * s0 + y[k] * s1) * r.inverseSine;
                break;
            }
            case Leaf::Other:
                break;
        }
    }
}

}  // namespace mex
