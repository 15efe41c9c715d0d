#!/usr/bin/env bash
# Every test: installs what is missing, then
#   1. a release build (GCC) and the whole test suite,
#   2. a clang build with AddressSanitizer and UndefinedBehaviorSanitizer, the suite again,
#      and each libFuzzer target for HES_FUZZ_SECONDS (default 30) seconds,
#   3. the formatting check, and the conversion benchmark's figures (printed, not asserted).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc)
"$root/scripts/setup.sh"

echo "== formatting"
"$root/scripts/check-format.sh"

echo "== release build and tests"
"$root/scripts/build.sh" "$root/build"
(cd "$root/build" && ctest --output-on-failure -j "$jobs")

echo "== sanitizer build (clang, ASan + UBSan) and tests"
CC=clang CXX=clang++ "$root/scripts/build.sh" "$root/build-asan" -DHES_SANITIZE=ON -DHES_FUZZ=ON
(cd "$root/build-asan" &&
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions=$root/tests/lsan.supp \
    ctest --output-on-failure -j "$jobs" -E package_install)

echo "== fuzzing"
"$root/scripts/run-fuzzers.sh" "$root/build-asan" "${HES_FUZZ_SECONDS:-30}"

echo "== benchmark (figures only)"
HES_BENCH_RUNS=${HES_BENCH_RUNS:-3} "$root/scripts/run-benchmark.sh" "$root/build" || \
  echo "benchmark did not complete (figures only; not a test)"
echo "== all tests passed"
