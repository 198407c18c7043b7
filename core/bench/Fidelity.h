#pragma once
/// \file Fidelity.h
/// Ground truth for the explorer: constructed planar problems whose solution
/// classes are known and written down, and an oracle that names the class of
/// a path from geometry alone — the winding of each pair of robots about
/// each other and of each robot about each round obstacle. The oracle shares
/// no code with the explorer's own equivalence test (minima/Deformation):
/// it only reads robot positions along the path.

#include <functional>
#include <string>
#include <vector>

#include "bundle/Level.h"
#include "params/ExplorerParams.h"
#include "scene/Scene.h"
#include "spaces/Path.h"

namespace mex {

/// The class of a path as the oracle sees it.
struct WindingClass {
    /// "disk1-disk2:+1 disk@north:-1": per pair of robots and per round
    /// obstacle, the swept angle in units of pi, rounded.
    std::string signature;
    /// Whether some pair winds 3 pi or more about each other, or a robot
    /// loops an obstacle (|angle| > 1.5 pi): a real class, but a cycling one.
    bool cycling = false;
};

/// The winding class of \p path on \p level of \p scene (robot positions from
/// each component's root pose; round obstacles: cylinders, spheres, disks).
WindingClass windingClass(const Scene& scene, const Level& level, const Path& path);

/// The passing word of \p path on \p level of \p scene, for robots on
/// segments through one common point: the sequence of crossings of that
/// point ("disk1+ disk2+ disk1- disk3+ disk1+": disk 1 passes, disk 2
/// passes, disk 1 backs up through it, ...), with a crossing undone at once
/// by the same robot cancelled. For such robots the free space deforms onto
/// the graph of the k-cube (a sign per robot, at most one robot at the
/// crossing), so this reduced walk is the path's homotopy class: finer than
/// the windings, which cannot tell which disk backs up.
std::string passingWord(const Scene& scene, const Level& level, const Path& path);

/// Every reduced passing word of robots \p names from all before the
/// crossing to all past it, with at most \p backups back-ups (a word k + 2b
/// long): the k! passing orders, and for one back-up k C(k,3) (k-1)! more
/// (6 for three robots, 96 for four).
std::vector<std::string> everyPassingWord(const std::vector<std::string>& names, int backups);

/// How a case's oracle names a class.
enum class Oracle {
    Winding,     ///< windingClass(): pairwise windings, windings about round obstacles.
    PassingWord  ///< passingWord(): robots on segments through one point.
};

/// A constructed problem with its classes written down.
struct FidelityCase {
    std::string name;                 ///< Short name for tables.
    std::string scene;                ///< Scene file, relative to the scenes folder.
    std::vector<std::string> truth;   ///< Signatures of every non-cycling class.
    Oracle oracle = Oracle::Winding;  ///< What names a listed minimum's class.
};

/// The class signature of \p path by the oracle of \p c.
std::string classOf(const FidelityCase& c, const Scene& scene, const Level& level,
                    const Path& path);

/// The fidelity suite's cases (scenes under scenes/ and scenes/fidelity/).
const std::vector<FidelityCase>& fidelityCases();

/// The case whose scene is \p scene (relative to the scenes folder); null if none.
const FidelityCase* findFidelityCase(const std::string& scene);

/// What one exploration of a case's full problem gave.
struct FidelityRun {
    unsigned seed = 0;
    int listed = 0;      ///< Minima listed.
    int found = 0;       ///< Ground-truth classes among them.
    int duplicates = 0;  ///< Minima listed beyond the first of their class.
    int cycling = 0;     ///< Cycling minima listed.
    int unknown = 0;     ///< Minima of no ground-truth class that do not cycle.
    /// Minima of real classes past the truth's bound (passing words with
    /// more back-ups than the truth holds: costlier ways, not errors).
    int beyond = 0;
    std::vector<std::string> classes;  ///< The class of each listed minimum, as listed.
    double minimalityGap = 0.0;        ///< Largest relative cost drop when re-optimized.
    double timeToRecall = -1.0;        ///< Seconds until every class was listed; -1 if never.
    double seconds = 0.0;              ///< The expansion's duration.
    long samples = 0;                  ///< Samples the expansion drew.
    std::string stop;                  ///< Why its sampling ended (stopName()).
    bool hung = false;                 ///< The watchdog stopped the expansion.
};

/// Opens \p c from \p scenesDir, expands the root of its full problem with
/// the scene's parameters and \p seed, and judges the minima by the oracle.
/// A watchdog cancels an expansion still running after \p watchdogSeconds
/// (FidelityRun::hung, whether or not minima were listed by then; longer
/// than the 60 s time cap on sampling, after which the search for minima
/// still runs). \p adjust, when given, changes the scene's
/// parameters before the run (the command line's overrides). Throws
/// LoadError when the scene cannot be opened.
FidelityRun runFidelity(const FidelityCase& c, const std::string& scenesDir, unsigned seed,
                        double watchdogSeconds = 240.0,
                        const std::function<void(ExplorerParams&)>& adjust = {});

}  // namespace mex
