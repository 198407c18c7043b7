#include "minima/Attraction.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "minima/Deformation.h"

namespace mex {

namespace {

/// Points of the attracted path: as many as the rung tests use.
constexpr int kPoints = 48;
/// Kept moves between two rung tests: those cost far more than a move.
constexpr int kMovesPerRungTest = 40;
/// Starting temperature as a fraction of the starting distance.
constexpr double kStartTemperature = 0.03;
/// Relative drop of the distance that counts as closing in.
constexpr double kCloser = 0.01;
/// Largest random spread of a move, as a fraction of the measure mu.
constexpr double kSpread = 0.02;

/// Summed squared distances between matching points.
double gap(const LevelContext& c, const Path& a, const Path& b) {
    double sum = 0.0;
    for (size_t k = 0; k < a.size(); ++k) {
        const double d = c.distance(a[k], b[k]);
        sum += d * d;
    }
    return sum;
}

}  // namespace

bool deformableByAttraction(const LevelContext& c, const Path& a, const Path& b, int moves,
                            unsigned long seed, const ompl::base::SpaceInformationPtr& rungSi) {
    if (a.size() < 2 || b.size() < 2)
        return false;
    Path at = resample(c, a, kPoints);
    const Path target = resample(c, b, kPoints);
    const auto& comps = c.level().components;
    const size_t dim = at.front().size();
    std::mt19937_64 rng(seed ^ 0x2545f4914f6cdd1dull);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    double distance = gap(c, at, target), closest = distance;
    const double startTemperature = kStartTemperature * distance;
    int kept = 0, sinceCloser = 0;
    for (int move = 0; move < moves && sinceCloser < kAttractionStall; ++move, ++sinceCloser) {
        const int span = std::uniform_int_distribution<int>(2, kPoints / 2)(rng);
        const int i = std::uniform_int_distribution<int>(0, kPoints - 1 - span)(rng);
        const int j = i + span;
        // All robots, or one robot alone (the one that has to give way).
        const int pick = std::uniform_int_distribution<int>(-1, int(comps.size()) - 1)(rng);
        const int lo = pick < 0 ? 0 : comps[pick].offset;
        const int hi = pick < 0 ? int(dim) : lo + comps[pick].space.reals();
        static const double fractions[4] = {1.0, 0.5, 0.25, 0.1};
        const double f = fractions[std::uniform_int_distribution<int>(0, 3)(rng)];
        const double spread = unit(rng) < 0.5 ? 0.0 : kSpread * c.measure() * unit(rng);
        std::vector<double> offset(dim);
        for (double& v : offset)
            v = spread * gauss(rng);
        Path moved = at;
        for (int k = i + 1; k < j; ++k) {
            const double w = std::sin(M_PI * double(k - i) / double(j - i));
            const std::vector<double> toward =
                c.interpolate(at[k], target[k], std::min(1.0, f * w));
            for (int r = lo; r < hi; ++r)
                moved[k][r] = toward[r] + w * offset[r];
            c.sampler().normalize(moved[k].data());
        }
        const double now = gap(c, moved, target);
        const double temperature = startTemperature * (1.0 - double(move) / moves);
        if (now >= distance &&
            !(temperature > 0.0 && unit(rng) < std::exp(-(now - distance) / temperature)))
            continue;
        bool free = true;
        for (int k = i + 1; k <= j && free; ++k)  // checkMotion checks the end state too
            free = c.checkMotion(moved[k - 1], moved[k]);
        // Each point's own move: with the points as close as they are, the
        // stretch sweeps through free space.
        for (int k = i + 1; k < j && free; ++k)
            free = c.checkMotion(at[k], moved[k]);
        if (!free)
            continue;
        at = std::move(moved);
        distance = now;
        if (distance < (1.0 - kCloser) * closest) {
            closest = distance;
            sinceCloser = -1;  // the loop's increment makes it 0
        }
        if (++kept % kMovesPerRungTest == 0 && (deformableStaggered(c, at, b, kPoints, rungSi) ||
                                                deformableThroughMixes(c, at, b, kPoints, rungSi)))
            return true;
    }
    return false;
}

}  // namespace mex
