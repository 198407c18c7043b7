#include "minima/KnownClasses.h"

#include "minima/Deformation.h"
#include "minima/Pulling.h"
#include "minima/Retiming.h"

#include <algorithm>

namespace mex {

namespace {
/// Resampling of the deformation tests (as many rungs along each path).
constexpr int kPoints = 48;
}  // namespace

KnownClasses::KnownClasses(const Scene& scene, const LevelContext& context, double tube)
    : scene_(scene), context_(context), tube_(tube), planar_(allRigidPlanar(context.level())) {
    for (const LevelComponent& c : context.level().components)
        rigidBodies_ =
            rigidBodies_ && (c.space.kind == SpaceKind::Line || c.space.kind == SpaceKind::R2 ||
                             c.space.kind == SpaceKind::R3 || c.space.kind == SpaceKind::SE2 ||
                             c.space.kind == SpaceKind::SE3);
}

int KnownClasses::add(const Path& path, bool screens) {
    representative_.push_back(static_cast<int>(paths_.size()));
    screens_.push_back(screens);
    cost_.push_back(context_.length(path));
    paths_.push_back(path);
    windings_.push_back(planar_ ? windings(scene_, context_, path) : Windings{});
    classOf_.push_back(classes_);
    return classes_++;
}

bool KnownClasses::addVariant(int index, const Path& path) {
    const double cost = context_.length(path);
    const bool shorter = cost < cost_[index];
    // Variants are kept only where the windings spare most tests: elsewhere
    // every member costs a deformation test per route, and the arm levels
    // ran three times longer. There the class is its shortest member.
    if (!planar_) {
        if (shorter) {
            paths_[representative_[index]] = path;
            screens_[representative_[index]] = true;
            cost_[index] = cost;
        }
        return shorter;
    }
    if (shorter) {
        representative_[index] = static_cast<int>(paths_.size());
        cost_[index] = cost;
    }
    paths_.push_back(path);
    screens_.push_back(true);
    windings_.push_back(windings(scene_, context_, path));
    classOf_.push_back(index);
    return shorter;
}

bool KnownClasses::withinTube(const Path& a, const Path& b) const {
    const int n = std::min(deformationRungs(context_, a, b), kPoints);
    return frechetDistance(context_, resample(context_, a, n), resample(context_, b, n)) < tube_;
}

int KnownClasses::find(const Path& path) const {
    if (!planar_) {
        for (size_t i = 0; i < paths_.size(); ++i)
            if (deformable(context_, path, paths_[i], kPoints, tube_))
                return classOf_[i];
        // Through a mix of the two paths' robots, checked for the full
        // robots: two drones' minima that differ in when each one passes the
        // trunk. Rigid bodies only: between two rungs an arm's far links
        // sweep more than the rungs see, and mixes of arm motions merged
        // the manipulators' ways of passing each other.
        if (!rigidBodies_)
            return -1;
        for (size_t i = 0; i < paths_.size(); ++i)
            if (deformableThroughMixes(context_, path, paths_[i], kPoints, context_.si()))
                return classOf_[i];
        // Or the two differ mostly in when each robot moves: one drone a
        // tenth of the path ahead of where it is in the other (Retiming.h).
        for (size_t i = 0; i < paths_.size(); ++i)
            if (deformableByRetiming(context_, path, paths_[i], kPoints, tube_, context_.si()))
                return classOf_[i];
        return -1;
    }
    const Windings w = windings(scene_, context_, path);
    const auto& eroded = context_.erodedSi();
    for (size_t i = 0; i < paths_.size(); ++i) {
        if (windingsDiffer(w, windings_[i]))
            continue;
        if (deformableStaggered(context_, path, paths_[i], kPoints, eroded) ||
            withinTube(path, paths_[i]) ||
            deformableThroughMixes(context_, path, paths_[i], kPoints, eroded) ||
            deformableByPulling(context_, path, paths_[i], kPoints, eroded))
            return classOf_[i];
    }
    return -1;
}

bool KnownClasses::containsByStraightRungs(const Path& path) const {
    if (!planar_) {  // find()'s test, on the members that screen
        for (size_t i = 0; i < paths_.size(); ++i)
            if (screens_[i] && deformable(context_, path, paths_[i], kPoints, tube_))
                return true;
        return false;
    }
    const Windings w = windings(scene_, context_, path);
    const auto& eroded = context_.erodedSi();
    for (size_t i = 0; i < paths_.size(); ++i)
        if (screens_[i] && !windingsDiffer(w, windings_[i]) &&
            (withinTube(path, paths_[i]) ||
             deformable(context_, path, paths_[i], kPoints, 0.0, eroded)))
            return true;
    return false;
}

bool KnownClasses::sharesWindings(const Path& path) const {
    return planar_ && sharesWindings(windings(scene_, context_, path));
}

bool KnownClasses::sharesWindings(const Windings& w) const {
    if (!planar_)
        return false;
    return std::any_of(windings_.begin(), windings_.end(),
                       [&](const Windings& m) { return !windingsDiffer(w, m); });
}

}  // namespace mex
