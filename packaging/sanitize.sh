#!/usr/bin/env bash
# Sanitizer runs of the test suite:
#   packaging/sanitize.sh        AddressSanitizer + UBSan build (preset asan), whole suite
#   packaging/sanitize.sh tsan   ThreadSanitizer build, the tests that run threads
# Reports fail the run; suppressions (packaging/sanitizers/*.supp) each name
# the upstream library bug they cover.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode="${1:-asan}"
"$root/packaging/install-deps.sh"
supp="$root/packaging/sanitizers"
case "$mode" in
  asan)
    build="$root/build-asan"
    [ -f "$build/CMakeCache.txt" ] || cmake --preset asan -S "$root"
    cmake --build "$build"
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$supp/asan.supp"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
    # Instrumented code runs several times slower: QtTest's own 5-minute
    # watchdog per test function would stop the demonstration and CLI suites.
    export QTEST_FUNCTION_TIMEOUT=3600000
    cd "$build" && QT_QPA_PLATFORM=offscreen ctest --output-on-failure --timeout 3600 -j "$(nproc)" -E test_package
    ;;
  tsan)
    build="$root/build-tsan"
    [ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEX_TSAN=ON
    cmake --build "$build"
    export QTEST_FUNCTION_TIMEOUT=3600000
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
    cd "$build" && QT_QPA_PLATFORM=offscreen ctest --output-on-failure --timeout 1200 -R 'explorer|worker|session|main_window|end_to_end'
    ;;
  *) echo "usage: packaging/sanitize.sh [asan|tsan]" >&2; exit 2 ;;
esac
