#pragma once
/// \file CpuClock.h
/// Process CPU time, for telling how many cores a phase kept busy (CPU time
/// over wall time: 2 is both cores of this machine throughout).

#include <ctime>

namespace mex {

/// CPU time of the whole process so far (all threads), seconds.
inline double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace mex
