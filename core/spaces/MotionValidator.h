#pragma once
/// \file MotionValidator.h
/// Straight-line motion validation at a fixed resolution. Unlike OMPL's
/// DiscreteMotionValidator it keeps no counters, so one instance can serve
/// several threads, and it visits the segment coarse-to-fine (midpoint first)
/// so that a collision is usually found after a few checks.

#include <ompl/base/MotionValidator.h>

#include <cstdint>

namespace mex {

class LevelValidityChecker;

/// Checks segments at the space's longest valid segment length.
class MotionValidator : public ompl::base::MotionValidator {
  public:
    /// Validates motions of \p si's space with \p si's validity checker.
    explicit MotionValidator(ompl::base::SpaceInformation* si);
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;
    /// Whether the points checkMotion() visits strictly between \p s1 and
    /// \p s2 are valid, in the same order: checkMotion() less its check of
    /// \p s2, for callers that know both ends are valid (a path's waypoints).
    bool checkInterior(const ompl::base::State* s1, const ompl::base::State* s2) const;

  private:
    /// checkInterior() of a level space's motion, its \p n - 1 points
    /// interpolated and checked on flat reals by \p level.
    bool checkFlat(const LevelValidityChecker& level, const ompl::base::State* s1,
                   const ompl::base::State* s2, unsigned n) const;

    std::uint64_t id_;  ///< Unique over the process: keys the per-thread scratch state.
};

}  // namespace mex
