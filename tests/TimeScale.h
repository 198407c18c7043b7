#pragma once
// Hang guards for instrumented builds.
//
// The limits the suites put on child processes and on CTest are there to turn
// a hang into a failure, not to measure speed. Sanitizer builds run the same
// work several times slower (ASan at -O2 about 3x, TSan 5-15x), so their
// limits are stretched by MEX_TEST_TIME_SCALE, which tests/CMakeLists.txt sets
// to 10 for MEX_SANITIZE and MEX_TSAN builds and to 1 otherwise.

#ifndef MEX_TEST_TIME_SCALE
#define MEX_TEST_TIME_SCALE 1
#endif

namespace mex::test {

/// \p ms stretched for an instrumented build: use it for every hang guard.
constexpr int hangGuardMs(int ms) {
    return ms * MEX_TEST_TIME_SCALE;
}

}  // namespace mex::test
