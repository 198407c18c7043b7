#include "minima/KnownClasses.h"

#include "minima/Deformation.h"

namespace mex {

namespace {
/// Resampling of the deformation tests (as many rungs along each path).
constexpr int kPoints = 48;
}  // namespace

KnownClasses::KnownClasses(const Scene& scene, const LevelContext& context, double tube)
    : scene_(scene), context_(context), tube_(tube), planar_(allRigidPlanar(context.level())) {}

int KnownClasses::add(const Path& path) {
    addVariant(classes_, path);
    return classes_++;
}

void KnownClasses::addVariant(int index, const Path& path) {
    // Only where the windings spare most tests: elsewhere every member costs
    // a deformation test per route, and the arm levels ran three times longer.
    if (!planar_ && index < classes_)
        return;
    paths_.push_back(path);
    windings_.push_back(planar_ ? windings(scene_, context_, path) : Windings{});
    classOf_.push_back(index);
}

int KnownClasses::find(const Path& path) const {
    if (!planar_) {
        for (size_t i = 0; i < paths_.size(); ++i)
            if (deformable(context_, path, paths_[i], kPoints, tube_))
                return classOf_[i];
        return -1;
    }
    const Windings w = windings(scene_, context_, path);
    const auto& eroded = context_.erodedSi();
    for (size_t i = 0; i < paths_.size(); ++i) {
        if (windingsDiffer(w, windings_[i]))
            continue;
        if (deformable(context_, path, paths_[i], kPoints, tube_, eroded) ||
            deformableThroughMixes(context_, path, paths_[i], kPoints, eroded))
            return classOf_[i];
    }
    return -1;
}

}  // namespace mex
