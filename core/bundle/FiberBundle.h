#pragma once
/// \file FiberBundle.h
/// A fiber-bundle sequence X_K -> ... -> X_1 built from a BundleSpec: the
/// levels, and per pair of adjacent levels the component-wise projection and
/// lift of DESIGN.md's table (empty set, identity, prefix of the reals).

#include <memory>
#include <string>
#include <vector>

#include "bundle/Level.h"
#include "scene/Diagnostics.h"
#include "scene/Scene.h"

namespace mex {

/// How one component of level k+1 maps to level k.
struct ComponentProjection {
    enum class Type { Empty, Identity, Prefix };
    Type type = Type::Empty;
    int bundleOffset = 0;  ///< First real of the component on level k+1.
    int bundleReals = 0;   ///< Its reals on level k+1.
    int baseOffset = -1;   ///< First real on level k; -1 when the robot is absent there.
    int keep = 0;          ///< Reals kept by the projection (a prefix).

    /// "empty", "identity", "SE2->R2", ... for listings.
    std::string describe(const SpaceSpec& bundle, const SpaceSpec* base) const;
};

/// Number of leading reals of \p bundle that make up \p base when \p base is an
/// admissible projection target of \p bundle (DESIGN.md table); -1 otherwise.
int projectionPrefix(const SpaceSpec& base, const SpaceSpec& bundle);

/// Number of joints that geometry \p geometry moves on a robot with \p dof
/// joints: all of them for the full robot, the kept ones for its first links,
/// none for a sphere about the root.
int geometryJoints(const GeometrySpec& geometry, int dof);

/// Whether a component may use space \p space with geometry \p geometry on a
/// robot with \p dof joints: the space has as many joints as the geometry
/// moves, and a sphere needs a moving base (on a fixed one it has no degrees
/// of freedom). FiberBundle::build applies this rule; editors use it to pick
/// a fitting space. When it does not fit, \p error (if given) gets why.
bool spaceFitsGeometry(const SpaceSpec& space, const GeometrySpec& geometry, int dof,
                       std::string* error = nullptr);

/// The sequence of levels with their projections.
class FiberBundle {
  public:
    /// Builds and validates \p spec on \p scene; on any problem the messages
    /// (naming level and component) go to \p diagnostics and nullptr is returned.
    static std::shared_ptr<const FiberBundle> build(const Scene& scene, const BundleSpec& spec,
                                                    Diagnostics& diagnostics);

    /// The bundle's name.
    const std::string& name() const { return name_; }
    /// The specification it was built from (for sessions and editors).
    const BundleSpec& spec() const { return spec_; }
    /// Levels, base first; the last is the full problem.
    const std::vector<Level>& levels() const { return levels_; }
    /// Number of levels.
    int size() const { return static_cast<int>(levels_.size()); }
    /// Component projections from level \p k+1 to level \p k, in level k+1's component order.
    const std::vector<ComponentProjection>& projections(int k) const { return projections_[k]; }

    /// Projects configuration \p x of level k+1 to level k (\p out gets level k's reals).
    void project(int k, const double* x, double* out) const;
    /// Number of fiber reals between levels k and k+1.
    int fiberReals(int k) const;
    /// The fiber part of \p x (level k+1), the reals the projection drops.
    void fiber(int k, const double* x, double* out) const;
    /// Lifts base configuration \p base (level k) with fiber \p f to level k+1.
    void lift(int k, const double* base, const double* f, double* out) const;

  private:
    std::string name_;
    BundleSpec spec_;
    std::vector<Level> levels_;
    std::vector<std::vector<ComponentProjection>> projections_;
};

/// Validates \p spec against \p scene, reporting every problem; true if usable.
bool validateBundle(const Scene& scene, const BundleSpec& spec, Diagnostics& diagnostics);

}  // namespace mex
