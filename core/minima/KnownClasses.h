#pragma once
/// \file KnownClasses.h
/// The explorer's equivalence test: the classes one expansion has found so
/// far, their members, and whether a new path belongs to one of them: when
/// it deforms into a member by straight rungs (Deformation.h) or stays
/// within a tube of it.
///
/// Where every robot moves in the plane, their winding angles tell classes
/// apart for certain and cheaply, and under that guard the deformation is
/// looser: rungs are checked for eroded robots (two taut minima wrapping
/// one corner graze it), may move one robot before the others and step back
/// along a path (a dance in which the disks step into opposite pockets and
/// undo it), and may pass through a path mixing the two paths' robots (one
/// disk waits in a pocket, or the other), or be pulled onto each other
/// step by step with the robots pushed apart (three disks passing pair
/// after pair, or nearly at once: Pulling.h). Each class is shown by its
/// shortest member. Elsewhere nothing
/// certifies a difference, and rungs for eroded arms slipped between links
/// and merged an arm passing in front of the other with one passing behind
/// it, so the rungs are straight and checked for the full robots; where
/// every robot is a rigid body (drones), a path mixing the two paths'
/// robots may stand between them too, checked for the full robots, or
/// both may be re-timed to move each robot at a constant rate along its
/// own track (Retiming.h) and then lie within the tube.

#include "minima/Winding.h"
#include "spaces/LevelContext.h"

namespace mex {

/// The tube (discrete Frechet distance, as a fraction of the level's
/// measure mu) under which the explorer takes two minima for one class.
constexpr double kSameMinimumTube = 0.015;

/// Representatives of the classes found on one level under one parent.
class KnownClasses {
  public:
    /// Classes of paths on \p context's level of \p scene; paths closer than
    /// \p tube (discrete Frechet distance) are one class.
    KnownClasses(const Scene& scene, const LevelContext& context, double tube);

    /// Adds \p path as the representative of a new class; returns its index.
    /// A path that does not \p screens is left out of
    /// containsByStraightRungs() (the explorer's first minima: see
    /// Explorer::Search::First) until a member that does joins its class
    /// (off the plane: until a shorter one replaces it).
    int add(const Path& path, bool screens = true);
    /// Adds \p path to class \p index as one more of its members: a path
    /// that deforms into any member is of the class, so variants found on
    /// the way make the test transitive where one deformation does not
    /// reach from one end of a class to the other. Kept on planar levels
    /// only (see the file's note); elsewhere a class is its representative,
    /// replaced by \p path when that is shorter.
    /// Returns whether \p path is now the class's shortest member, the one
    /// a front end should show for it.
    bool addVariant(int index, const Path& path);
    /// The shortest member of class \p index.
    const Path& representative(int index) const { return paths_[representative_[index]]; }
    /// The class \p path belongs to, or -1 when it is none of those added.
    int find(const Path& path) const;
    /// Whether \p path belongs to a class already added.
    bool contains(const Path& path) const { return find(path) >= 0; }
    /// find()'s cheap half: the windings guard, straight rungs and the tube,
    /// without the staggered rungs and mixes that a wiggly unoptimized route
    /// makes costly (with three disks they took two thirds of an
    /// expansion's time). It may miss a class that find() sees, never the
    /// other way round: the screen for routes before they are optimized.
    /// Members added as not screening are left out.
    bool containsByStraightRungs(const Path& path) const;
    /// Whether, on a planar level, \p path winds as a member of a class
    /// added does (no windingsDiffer()); false elsewhere. Not a proof of one
    /// class, but the routes it passes are the likely new ones: the screen
    /// of the explorer's first searches, which must cost little.
    bool sharesWindings(const Path& path) const;
    /// sharesWindings() for a path whose windings() are \p w.
    bool sharesWindings(const Windings& w) const;
    /// Number of classes added.
    int size() const { return classes_; }

  private:
    /// Whether \p a and \p b lie within the tube of each other.
    bool withinTube(const Path& a, const Path& b) const;

    const Scene& scene_;
    const LevelContext& context_;
    double tube_;
    bool planar_ = false;      ///< Whether the windings guard a looser deformation.
    bool rigidBodies_ = true;  ///< Whether no robot on the level is a chain.
    int classes_ = 0;
    std::vector<Path> paths_;          ///< Members of all classes.
    std::vector<Windings> windings_;   ///< Of each member.
    std::vector<int> classOf_;         ///< Class of each member.
    std::vector<bool> screens_;        ///< Whether each member screens routes.
    std::vector<int> representative_;  ///< Shortest member of each class.
    std::vector<double> cost_;         ///< Its length.
};

}  // namespace mex
