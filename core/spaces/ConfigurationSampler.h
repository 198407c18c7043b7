#pragma once
/// \file ConfigurationSampler.h
/// Uniform sampling of a level's configurations in its flat layout, driven by
/// our own seeded generator so that a seed gives the same samples everywhere
/// (OMPL's samplers draw from a process-wide seed sequence).

#include <random>
#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"

namespace mex {

/// The random engine used throughout the explorer.
using Rng = std::mt19937_64;

/// Draws uniform configurations of one level.
class ConfigurationSampler {
  public:
    /// Sampler for \p level of \p scene (both must outlive it).
    ConfigurationSampler(const Scene& scene, const Level& level);
    /// Writes a uniform configuration (level.reals() values) to \p out.
    void sample(Rng& rng, double* out) const;
    /// Brings a perturbed configuration back into the space: angles wrapped to
    /// [-pi, pi), quaternions normalised, everything else clamped to bounds.
    void normalize(double* x) const;
    /// Lower and upper bound of every real (quaternion parts span [-1, 1]).
    const std::vector<double>& lower() const { return lower_; }
    /// Upper bounds, see lower().
    const std::vector<double>& upper() const { return upper_; }

  private:
    std::vector<double> lower_, upper_;
    std::vector<int> quaternionAt_;  ///< Offsets of SE3 rotations (sampled as a whole).
    std::vector<bool> angle_;        ///< Whether a real is an angle that wraps.
    /// Whether a real is part of a quaternion (normalize() makes no mask
    /// per call: it runs for every waypoint an optimizer moves).
    std::vector<bool> inQuaternion_;
};

}  // namespace mex
