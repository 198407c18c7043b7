#include "minima/Cycling.h"

#include <cmath>

#include "minima/Winding.h"

namespace mex {

bool cycles(const Scene& scene, const LevelContext& context, const Path& path) {
    const Windings w = windings(scene, context, path);
    const double limit = kCyclingWinding;
    for (double t : w.pairs)
        if (std::abs(t) > limit)
            return true;
    for (double t : w.obstacles)
        if (std::abs(t) > limit)
            return true;
    return false;
}

}  // namespace mex
