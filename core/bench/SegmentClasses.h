#pragma once
/// \file SegmentClasses.h
/// An oracle of its own for the three spheres on segments (paper Fig. 3),
/// finer than the pairwise windings. Sphere 1 runs along x and crosses
/// sphere 2's segment at A and sphere 3's at B; it blocks A (B) while it is
/// within two radii of it, and the blocks overlap. So a path is a walk of
/// sphere 1 through the states L, A, AB, B, R (left of both blocks, in A's
/// only, in both, in B's only, right of both), with sphere 2 crossing
/// sphere 1's line where sphere 1 does not block A (L, B, R) and sphere 3
/// where it does not block B (L, A, R). Two such walks are one class when
/// moving crossings past the moves of sphere 1 that keep them allowed,
/// cancelling back-and-forth steps and swapping crossings of 2 and 3 carry
/// one onto the other; the canonical word pushes every crossing as late as
/// it can go. The windings cannot tell "3 passes while sphere 1 waits in A,
/// then 2 while it waits in B" from "2 passes while it waits in B, then it
/// backs into A and 3 passes": this can. Nothing here shares code with the
/// explorer's class test.

#include <string>
#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"
#include "spaces/Path.h"

namespace mex::segments {

/// Where sphere 1 blocks the others' crossings, from the scene.
struct Blocks {
    double a = 0.0;       ///< x where sphere 2's segment crosses sphere 1's line.
    double b = 0.0;       ///< x where sphere 3's segment crosses it.
    double reachA = 0.0;  ///< Sphere 1 blocks A within this of it (two radii).
    double reachB = 0.0;  ///< ... and B within this.
    double line = 0.0;    ///< y of sphere 1's line, which 2 and 3 cross.

    /// Sphere 1's state at \p x: "L", "A", "AB", "B" or "R".
    std::string state(double x) const;
};

/// Whether this oracle reads \p level of \p scene: the shipped scene
/// (three_spheres) with all three spheres, sphere 1 on a line along x,
/// spheres 2 and 3 on lines along y that cross it, A left of B, blocks
/// that overlap. \p blocks, when given, gets the geometry.
bool applies(const Scene& scene, const Level& level, Blocks* blocks = nullptr);

/// The walk of \p path (applies() must hold): sphere 1's states and the
/// crossings of spheres 2 and 3, "2+" toward +y, "3-" toward -y, each
/// motion read at 20 points or more, so that sphere 1 cannot step over a
/// state between two readings.
std::vector<std::string> walk(const Scene& scene, const Level& level, const Path& path);

/// The canonical word of walk \p w (see the file's comment), one string.
std::string canonical(std::vector<std::string> w);

/// canonical(walk(...)): the class of \p path.
std::string classWord(const Scene& scene, const Level& level, const Path& path);

}  // namespace mex::segments
