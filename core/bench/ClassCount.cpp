#include "bench/ClassCount.h"

#include <cmath>

#include "bench/BraidClasses.h"
#include "bench/Fidelity.h"
#include "bench/SegmentClasses.h"
#include "bench/TeeClasses.h"

namespace mex {

ClassCount::ClassCount(const Scene& scene, const Level& level)
    : scene_(scene),
      level_(level),
      oracle_(oracleApplies(scene, level)),
      tee_(tee::applies(scene, level)),
      segments_(segments::applies(scene, level)),
      braids_(braids::applies(scene, level)) {}

int ClassCount::count(int minima, const Path& path) {
    if (!oracle_)
        return minima;
    const WindingClass w = windingClass(scene_, level_, path);
    std::string word;
    if (!w.cycling && finer(path, word) && seen_.insert(w.signature + word).second)
        order_.push_back(w.signature + word);
    return static_cast<int>(seen_.size());
}

bool ClassCount::finer(const Path& path, std::string& word) const {
    word.clear();
    if (!tee_ && !segments_ && !braids_)
        return true;
    const std::string w = tee_        ? tee::classWord(scene_, level_, path)
                          : segments_ ? segments::classWord(scene_, level_, path)
                                      : braids::classWord(scene_, level_, path);
    if (w.empty())
        return false;
    word = " | " + w;
    return true;
}

bool oracleApplies(const Scene& scene, const Level& level) {
    for (const LevelComponent& c : level.components) {
        const SpaceKind k = c.space.kind;
        if (k != SpaceKind::Line && k != SpaceKind::R2 && k != SpaceKind::SE2)
            return false;
        const double z0 = c.rootPose(scene, level.start.data()).translation().z();
        const double z1 = c.rootPose(scene, level.goal.data()).translation().z();
        if (std::abs(z0 - z1) > 1e-9)
            return false;
    }
    return true;
}

int oracleClasses(const Scene& scene, const Level& level, const std::vector<Path>& paths) {
    if (!oracleApplies(scene, level))
        return -1;
    ClassCount classes(scene, level);
    int n = 0;
    for (const Path& p : paths)
        n = classes.count(0, p);
    return n;
}

}  // namespace mex
