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

class RobotProductSpace;

/// OMPL state validity through our CollisionChecker (thread-safe).
class LevelValidityChecker : public ompl::base::StateValidityChecker {
  public:
    /// Checks states of \p si's space with \p checker.
    LevelValidityChecker(const ompl::base::SpaceInformationPtr& si,
                         std::shared_ptr<const CollisionChecker> checker);
    bool isValid(const ompl::base::State* state) const override;
    /// isValid() of the state whose flat reals are \p x, for spaces that
    /// flatSpace() accepts (flat() here): no state is needed.
    bool isValidReals(const double* x) const;
    /// The space's flat operations (flatSpace()), or null where it has none.
    const RobotProductSpace* flat() const;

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

/// \p space as a level space with flat operations (RobotProductSpace.h),
/// or null: every level's space (makeLevelSpace()) has them once it is set
/// up (its space information's setup() does that), none before.
const RobotProductSpace* flatSpace(const ompl::base::StateSpace& space);
/// Whether \p space, a level's (makeLevelSpace()), measures distances on
/// flat reals alone: flatSpace() accepts it.
bool distanceOnReals(const ompl::base::StateSpace& space);
/// The distance of \p space between flat configurations \p a and \p b,
/// for spaces distanceOnReals() accepts: OMPL's distance operation for
/// operation, so equal to the last bit, without copying into states.
double realsDistance(const ompl::base::StateSpace& space, const double* a, const double* b);

}  // namespace mex
