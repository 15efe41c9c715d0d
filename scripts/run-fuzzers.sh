#!/usr/bin/env bash
# Runs every libFuzzer target of a HES_FUZZ build for a fixed time each.
#
#   scripts/run-fuzzers.sh BUILD_DIR SECONDS
#
# Each fuzzer starts from a copy of its seed corpus (tests/fuzz/corpus/<name>/) in a temporary
# folder, so the repository is never written. Exits non-zero if any fuzzer crashes, leaks, times
# out or runs out of memory, and prints where the reproducer was saved (that folder is kept).
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 BUILD_DIR SECONDS" >&2
  exit 2
fi
build_dir=$(cd "$1" && pwd)
seconds=$2
if ! [[ $seconds =~ ^[0-9]+$ ]] || [[ $seconds -eq 0 ]]; then
  echo "$0: SECONDS must be a positive whole number, not '$seconds'" >&2
  exit 2
fi
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

shopt -s nullglob
fuzzers=("$build_dir"/bin/fuzz_*)
if [[ ${#fuzzers[@]} -eq 0 ]]; then
  echo "$0: no fuzz_* executables in $build_dir/bin (configure with clang, -DHES_FUZZ=ON)" >&2
  exit 1
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/hes-fuzz.XXXXXX")
failed=()
for fuzzer in "${fuzzers[@]}"; do
  [[ -x $fuzzer ]] || continue
  name=$(basename "$fuzzer")
  name=${name#fuzz_}
  corpus=$work/$name/corpus
  artifacts=$work/$name/artifacts
  mkdir -p "$corpus" "$artifacts"
  seeds=$source_dir/tests/fuzz/corpus/$name
  if [[ -d $seeds ]]; then
    cp -R "$seeds"/. "$corpus"/
  else
    echo "warning: no seed corpus at $seeds; fuzzing $name from nothing" >&2
  fi
  echo "== fuzz_$name: ${seconds}s from $(find "$corpus" -type f | wc -l) seeds"
  status=0
  # -timeout: one input running longer than this is a hang, and counts as a failure.
  "$fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 -timeout=25 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" \
    >"$work/$name/log.txt" 2>&1 || status=$?
  tail -n 12 "$work/$name/log.txt"
  # slow-unit-* files are only slow inputs, not failures.
  for slow in "$artifacts"/slow-unit-*; do
    echo "warning: slow input for $name: $slow" >&2
  done
  reproducers=("$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*)
  if [[ $status -ne 0 || ${#reproducers[@]} -gt 0 ]]; then
    failed+=("$name")
    echo "FAILED: fuzz_$name exited with $status; log: $work/$name/log.txt" >&2
    for r in "${reproducers[@]}"; do
      echo "  reproducer: $r  (rerun: $fuzzer $r)" >&2
    done
  fi
done

if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzzers that failed: ${failed[*]} (kept $work)" >&2
  exit 1
fi
rm -rf "$work"
echo "all ${#fuzzers[@]} fuzzers ran ${seconds}s each without a failure"
