#pragma once
/// \file ClassCount.h
/// The fidelity oracle's classes of a level's minima as the bench counts
/// them: the windings' classes (Fidelity.h), split further by the tee's,
/// the three spheres' and the Bhattacharya square's own oracles on their
/// full levels (TeeClasses.h, SegmentClasses.h, BraidClasses.h). Shares no
/// code with the explorer's class test.

#include <set>
#include <string>
#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"
#include "spaces/Path.h"

namespace mex {

/// Whether the fidelity oracle can name the classes of \p level: every robot
/// moves in one horizontal plane (R2, SE2, or a segment at one height).
bool oracleApplies(const Scene& scene, const Level& level);

/// Distinct non-cycling oracle classes among \p paths on \p level: the
/// windings' classes, split by the tee's or the three spheres' own oracle
/// (TeeClasses.h, SegmentClasses.h) on the levels those read; -1 where
/// oracleApplies() does not hold.
int oracleClasses(const Scene& scene, const Level& level, const std::vector<Path>& paths);

/// What the time to a level's expected count counts, as minima are listed
/// one by one: distinct non-cycling oracle classes where the oracle applies
/// (a variant of a found class is no new way to solve the problem), minima
/// elsewhere.
class ClassCount {
  public:
    /// A count of \p level's minima; both must outlive it.
    ClassCount(const Scene& scene, const Level& level);
    /// The count once \p path has been listed as the \p minima-th minimum.
    int count(int minima, const Path& path);
    /// The classes counted so far by name, in the order they were first
    /// counted (empty where no oracle applies).
    const std::vector<std::string>& seen() const { return order_; }

  private:
    /// The word of a scene's own oracle where one reads this level (the
    /// tee's, the three spheres' and the square's braids tell classes apart
    /// that the windings put together), else "": appended to the windings, it can only split
    /// their classes. False when that oracle cannot read \p path: its class
    /// is then unknown, and it counts for none rather than for a new one.
    bool finer(const Path& path, std::string& word) const;

    const Scene& scene_;
    const Level& level_;
    bool oracle_, tee_, segments_, braids_;
    std::set<std::string> seen_;
    std::vector<std::string> order_;
};

}  // namespace mex
