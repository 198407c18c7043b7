#!/usr/bin/env bash
# Builds the libFuzzer targets (scene loader, session loader) with clang,
# AddressSanitizer and UBSan in build-fuzz/, and runs each for SECONDS
# (default 60) over a working copy of the seed corpus in tests/fuzz/corpus.
# Crashing inputs land in build-fuzz/crashes/TARGET/; keep each one as a
# regression input under tests/fuzz/regressions/ (test_fuzz_regressions
# replays them in the normal suite).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
"$root/packaging/install-deps.sh"
need=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || need+=("$p")
done
if [ "${#need[@]}" -gt 0 ]; then
  sudo_cmd=(); [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
build="$root/build-fuzz"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMEX_FUZZ=ON -DMEX_BUILD_GUI=OFF -DMEX_BUILD_TESTS=OFF
fi
cmake --build "$build" --target fuzz_scene_loader fuzz_session_loader
status=0
for target in scene session; do
  work="$build/corpus/$target"
  crashes="$build/crashes/$target"
  mkdir -p "$work" "$crashes"
  cp -n "$root/tests/fuzz/corpus/$target/"* "$work/" 2>/dev/null || true
  echo "== fuzz_${target}_loader for ${seconds}s"
  if ! ASAN_OPTIONS=detect_leaks=1 "$build/tests/fuzz/fuzz_${target}_loader" "$work" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=16384 \
      -artifact_prefix="$crashes/" -print_final_stats=1 2>"$build/fuzz_${target}.log"; then
    echo "fuzz_${target}_loader found a problem; see $build/fuzz_${target}.log and $crashes" >&2
    status=1
  fi
  grep -E '^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+ +DONE' "$build/fuzz_${target}.log" || true
done
exit "$status"
