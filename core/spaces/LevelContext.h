#pragma once
/// \file LevelContext.h
/// Everything the explorer's algorithms need to plan on one level: its OMPL
/// space information, collision checker, sampler and the paper's length
/// scale mu.

#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "bundle/Level.h"
#include "collision/CollisionChecker.h"
#include "scene/Scene.h"
#include "spaces/ConfigurationSampler.h"
#include "spaces/Path.h"

namespace mex {

/// Planning context of one level. Thread-safe for queries.
class LevelContext {
  public:
    /// Sets up \p level of \p scene with motion checks at \p resolution
    /// (a fraction of the space's extent).
    LevelContext(const Scene& scene, const Level& level, double resolution);

    /// The level.
    const Level& level() const { return level_; }
    /// The scene.
    const Scene& scene() const { return scene_; }
    /// OMPL space information (validity and motion checks at the resolution).
    const ompl::base::SpaceInformationPtr& si() const { return si_; }
    /// The same space checked ten times finer, to certify minima.
    const ompl::base::SpaceInformationPtr& fineSi() const { return fineSi_; }
    /// Robots eroded by this fraction of their thinnest extent in erodedSi().
    static constexpr double kErosion = 0.1;
    /// The same space with every robot eroded by kErosion (obstacles as they
    /// are), built on first use. The deformation test checks its rungs here:
    /// two taut minima wrapping one corner have rungs that graze it, while
    /// no hole of the free space closes (each C-obstacle only thins), so
    /// paths of different classes still do not deform into each other.
    const ompl::base::SpaceInformationPtr& erodedSi() const;
    /// inscribedSphereRadius() (Level.h) of each component's model whose
    /// root moves in the plane (0 for the others), in the level's component
    /// order, computed with the context: the windings
    /// need them for every path they measure (a bisection each time was a
    /// thirteenth of the tee's full level), and computed at their first use,
    /// they were a twentieth of the crossing disks' time to both minima.
    const std::vector<double>& inscribedRadii() const { return radii_; }
    /// The collision checker.
    const CollisionChecker& checker() const { return *checker_; }
    /// Uniform sampler.
    const ConfigurationSampler& sampler() const { return sampler_; }
    /// The paper's measure mu, taken as the space's maximum extent so that
    /// delta_S, rho and epsilon (fractions of mu) are distances.
    double measure() const { return measure_; }

    /// Whether configuration \p x is valid (in bounds and collision-free).
    bool isValid(const std::vector<double>& x) const;
    /// Distance between two configurations (OMPL's metric for the space).
    double distance(const std::vector<double>& a, const std::vector<double>& b) const;
    /// Whether the straight motion a -> b is valid at the resolution.
    bool checkMotion(const std::vector<double>& a, const std::vector<double>& b) const;
    /// Whether a -> b is valid in \p si (si() or fineSi()).
    bool checkMotion(const std::vector<double>& a, const std::vector<double>& b,
                     const ompl::base::SpaceInformationPtr& si) const;
    /// Whether a -> b is valid in \p si between its ends: checkMotion() less
    /// its check of \p b, for ends the caller knows to be valid in \p si.
    bool checkBetween(const std::vector<double>& a, const std::vector<double>& b,
                      const ompl::base::SpaceInformationPtr& si) const;
    /// Interpolates a -> b at t in [0, 1] (geodesic for rotations).
    std::vector<double> interpolate(const std::vector<double>& a, const std::vector<double>& b,
                                    double t) const;
    /// Length of \p path under distance().
    double length(const Path& path) const;
    /// Whether every motion of \p path is valid in \p si (si() or fineSi()).
    bool pathValid(const Path& path, const ompl::base::SpaceInformationPtr& si) const;

    /// Frees a state of the level's space when its owner goes.
    struct StateDeleter {
        const ompl::base::SpaceInformation* si;
        /// Frees \p s.
        void operator()(ompl::base::State* s) const { si->freeState(s); }
    };
    /// An OMPL state owned the RAII way (OMPL's ScopedState without its typed
    /// accessors: this code reads states through their reals only).
    using OwnedState = std::unique_ptr<ompl::base::State, StateDeleter>;

    /// A new OMPL state holding \p x.
    OwnedState state(const std::vector<double>& x) const;
    /// The flat form of \p s.
    std::vector<double> reals(const ompl::base::State* s) const;

  private:
    const Scene& scene_;
    const Level& level_;
    std::shared_ptr<CollisionChecker> checker_;
    ompl::base::SpaceInformationPtr si_, fineSi_;
    double resolution_ = 0.01;
    mutable std::once_flag erodedOnce_;
    mutable ompl::base::SpaceInformationPtr erodedSi_;
    std::vector<double> radii_;
    ConfigurationSampler sampler_;
    double measure_ = 1.0;
    bool distanceOnReals_ = false;  ///< distance() needs no states (LevelSpace.h).
    std::uint64_t id_ = 0;          ///< Unique over the process: keys the scratch states.
};

}  // namespace mex
