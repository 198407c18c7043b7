#pragma once
/// \file RobotProductSpace.h
/// The compound OMPL space of a level (makeLevelSpace(), LevelSpace.h): one
/// component per robot, combined by the Euclidean norm of their distances,
/// with the explorer's hot operations (copies, distances, interpolation,
/// bounds) on flat reals, each OMPL's own to the last bit.

#include <ompl/base/StateSpace.h>

#include <cstddef>
#include <vector>

namespace mex {

/// Robots combine by the Euclidean norm of their own distances. OMPL's
/// compound space adds them (an L1 norm), under which every monotone
/// schedule of two robots is equally short and "the" minimum is not unique.
/// Component-wise interpolation stays the geodesic of this product metric.
class RobotProductSpace : public ompl::base::CompoundStateSpace {
  public:
    void setup() override;
    double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
    double getMaximumExtent() const override;

    /// copyFromReals(), a block at a time.
    void fromReals(const double* in, ompl::base::State* s) const;
    /// copyToReals(), a block at a time.
    void toReals(const ompl::base::State* s, std::vector<double>& out) const;

    /// Whether distance, interpolation and bounds work on flat reals: every
    /// leaf space is a real vector, SO(2) or SO(3) space (each kind a level
    /// has), and each leaf's values lie in the reals where a walk of the
    /// components finds them.
    bool flat() const { return flat_; }
    /// distance() on flat reals, for flat() spaces: each leaf's distance as
    /// OMPL computes it, combined as OMPL's compounds and distance() combine
    /// them, in the same order of operations.
    double realsDistance(const double* a, const double* b) const;
    /// satisfiesBounds() on flat reals, for flat() spaces.
    bool realsInBounds(const double* x) const;

    /// A straight motion a -> b prepared for its points, for flat() spaces:
    /// each rotation's arc and its sine are computed once per motion, where
    /// OMPL's SO(3) interpolation computes them again for every point.
    /// One object serves motion after motion (reset()), keeping its memory.
    class Motion {
      public:
        /// Makes this motion \p a -> \p b of \p space, which, like both
        /// arrays, must outlive its use.
        void reset(const RobotProductSpace& space, const double* a, const double* b);
        /// The point at \p t in [0, 1]: interpolate()'s, to the last bit.
        void at(double t, double* out) const;

      private:
        /// One rotation's slerp constants (OMPL's theta, 1/sin(theta) and
        /// the sign that takes the short way).
        struct Arc {
            double theta, inverseSine;
            bool flip, still;
        };
        const RobotProductSpace* space_ = nullptr;
        const double* a_ = nullptr;
        const double* b_ = nullptr;
        std::vector<Arc> arcs_;  ///< One per SO(3) leaf, in leaf order.
    };

  private:
    /// Leaf spaces whose values are found without a virtual call.
    enum class Leaf { RealVector, SO2, SO3, Other };
    /// Values of one leaf space that lie side by side in every state.
    struct Block {
        std::vector<std::size_t> chain;  ///< Components from the root to the leaf.
        const ompl::base::StateSpace* leaf;
        unsigned index;      ///< The leaf's index of the first value.
        std::size_t offset;  ///< Its place among the reals.
        std::size_t count;
        Leaf kind;
    };
    /// A node of the space's tree for the flat operations: a leaf with its
    /// values at `offset`, or a compound of the `children` nodes.
    struct Node {
        Leaf kind = Leaf::Other;
        const ompl::base::StateSpace* space = nullptr;
        std::size_t offset = 0;
        unsigned dimension = 0;
        std::vector<std::size_t> children;  ///< Indices into nodes_ (compounds).
        std::vector<double> weights;        ///< The compound's weights.
    };
    /// The address of block \p b's first value in its leaf state \p leaf.
    static double* valuesAt(const Block& b, ompl::base::State* leaf);
    /// The leaf state of \p s that holds block \p b (State or const State).
    template <typename S>
    static S* leafOf(S* s, const Block& b) {
        for (std::size_t c : b.chain)
            s = s->template as<ompl::base::CompoundState>()->components[c];
        return s;
    }
    /// Adds \p space's node (and its children's) with its values from
    /// \p offset on; returns its index, advancing \p offset past them, or
    /// -1 if a leaf is of no flat kind.
    long addNode(const ompl::base::StateSpace& space, std::size_t& offset);
    /// Node \p n's distance on flat reals.
    double nodeDistance(std::size_t n, const double* a, const double* b) const;

    std::vector<Block> blocks_;
    std::size_t reals_ = 0;
    std::vector<Node> nodes_;
    std::vector<std::size_t> roots_;  ///< Each component's node.
    std::vector<std::size_t> so3_;    ///< The SO(3) leaves' nodes, in leaf order.
    bool flat_ = false;
};

}  // namespace mex
