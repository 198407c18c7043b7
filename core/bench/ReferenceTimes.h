#pragma once
/// \file ReferenceTimes.h
/// The times `motion-explorer-cli bench` compares the explorer against: the
/// paper's own table (Orthey & Toussaint, WAFR 2020, section 4, its 4-core
/// 2.5 GHz laptop) and the paper's code run on our scenes on this project's
/// 2-core machine (the *peer*). Kept apart from the scene files because they
/// describe other programs, not the problem: a user's edited scene has none.

#include <string>

namespace mex {

/// Reference times of one level, seconds; -1 where there is none.
struct ReferenceTime {
    double paper = -1.0;  ///< The paper's table: time for the level.
    /// The peer's median time to the level's first minimum, 10 seeds.
    double peer = -1.0;
    /// The peer's median is not known, only above \p peer: most of its runs
    /// did not finish within \p peer seconds.
    bool peerAtLeast = false;
};

/// The reference times of level \p level (0-based) of bundle \p bundle of
/// the shipped scene whose file name without extension is \p sceneStem.
ReferenceTime referenceTime(const std::string& sceneStem, const std::string& bundle, int level);

/// Where the figures come from, for the tables' notes.
const char* referenceTimesSource();

}  // namespace mex
