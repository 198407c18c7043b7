#pragma once
/// \file LevelSpace.h
/// OMPL state spaces for a level: one component space per robot present,
/// combined in a compound space whose reals follow the level's flat layout.

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSpace.h>

#include <memory>
#include <vector>

#include "bundle/Level.h"
#include "collision/CollisionChecker.h"
#include "scene/Scene.h"

namespace mex {

/// The OMPL space of one component (R1-line, R2, ..., SE3xRn).
ompl::base::StateSpacePtr makeComponentSpace(const Scene& scene, const LevelComponent& component);

/// The compound OMPL space of \p level (components in robot order).
ompl::base::StateSpacePtr makeLevelSpace(const Scene& scene, const Level& level);

/// OMPL state validity through our CollisionChecker (thread-safe).
class LevelValidityChecker : public ompl::base::StateValidityChecker {
  public:
    LevelValidityChecker(const ompl::base::SpaceInformationPtr& si,
                         std::shared_ptr<const CollisionChecker> checker);
    bool isValid(const ompl::base::State* state) const override;

  private:
    std::shared_ptr<const CollisionChecker> checker_;
};

/// Space information for \p level: space, validity checker and motion
/// validation at \p resolution (a fraction of the space's extent), set up.
ompl::base::SpaceInformationPtr makeSpaceInformation(
    const Scene& scene, const Level& level, std::shared_ptr<const CollisionChecker> checker,
    double resolution);

/// Copies state \p s into flat reals.
void toReals(const ompl::base::StateSpace& space, const ompl::base::State* s,
             std::vector<double>& out);
/// Copies flat reals into state \p s.
void fromReals(const ompl::base::StateSpace& space, const std::vector<double>& in,
               ompl::base::State* s);

/// Whether \p space, a level's (makeLevelSpace()), measures distances on
/// flat reals alone: every robot's space is a real vector space (disks,
/// spheres, lines, joint vectors).
bool distanceOnReals(const ompl::base::StateSpace& space);
/// The distance of \p space between flat configurations \p a and \p b,
/// for spaces distanceOnReals() accepts: OMPL's distance operation for
/// operation, so equal to the last bit, without copying into states.
double realsDistance(const ompl::base::StateSpace& space, const double* a, const double* b);

}  // namespace mex
