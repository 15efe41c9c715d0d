#!/usr/bin/env bash
# Issue 3's and 4's peer and memory targets, measured in one run on this machine:
#  - pipeline_peer_bench: HES's threshold level set against ITK 5.2's (fast marching from the same
#    seeds, the example's parameters) and HES's surface extraction against VTK 9.1's flying
#    edges, on the shared cases and a phantom; built only when libinsighttoolkit5-dev and
#    libvtk9-dev were installed when BUILD_DIR was configured (the peers are never linked into
#    the product), skipped with a note otherwise;
#  - mesh_peer_bench: HES's smoothing and squared-edge-length decimation against ITK 5.2's
#    QuadEdgeMesh filters (25 rounds with Delaunay flips; to 12,000 triangles), needing ITK only;
#  - the peak resident memory of `hes-pipeline segment` on ircadb-ct-1.17 (target: under 1 GB).
# Prints figures and met / NOT met; asserts nothing about speed, but fails when a run fails.
#
#   scripts/run-peer-benchmark.sh BUILD_DIR [PEER_BENCH_ARGS...]
#     e.g. scripts/run-peer-benchmark.sh build --itk-max-iterations 300
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 BUILD_DIR [pipeline_peer_bench arguments...]" >&2
  exit 2
fi
build_dir=$(cd "$1" && pwd)
shift
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
shared=${HES_SHARED_DATA:-$source_dir/../shared/data}
export HES_SHARED_DATA=$shared
ct=$shared/ircadb-ct-1.17

# The stage plugins hes-pipeline loads by name, whatever stages the tree has.
mapfile -t plugins < <(cmake --build "$build_dir" --target help 2>/dev/null |
  grep -o 'hesplugin_[A-Za-z0-9_]*_stage' | sort -u || true)
have_peers=0 have_mesh_peers=0
if [[ -d $build_dir/tests/peers/CMakeFiles/pipeline_peer_bench.dir ]]; then
  have_peers=1
fi
if [[ -d $build_dir/tests/peers/CMakeFiles/mesh_peer_bench.dir ]]; then
  have_mesh_peers=1
fi
targets=(hes-pipeline "${plugins[@]}")
if [[ $have_peers -eq 1 ]]; then
  targets+=(pipeline_peer_bench)
fi
if [[ $have_mesh_peers -eq 1 ]]; then
  targets+=(mesh_peer_bench)
fi
cmake --build "$build_dir" --target "${targets[@]}"

status=0
if [[ $have_peers -eq 1 ]]; then
  echo
  echo "== Peers: ITK's threshold level set and VTK's flying edges"
  "$build_dir/bin/pipeline_peer_bench" "$@" || status=$?
else
  echo
  echo "== Peers skipped: $build_dir was configured without ITK 5.2 and VTK 9.1" \
    "(apt-get install libinsighttoolkit5-dev libvtk9-dev, then configure again)"
fi

if [[ $have_mesh_peers -eq 1 ]]; then
  echo
  echo "== Peers: ITK's SmoothingQuadEdgeMeshFilter and SquaredEdgeLengthDecimation (issue 4)"
  "$build_dir/bin/mesh_peer_bench" || status=$?
fi

echo
echo "== Memory: peak resident memory of hes-pipeline segment on $(basename "$ct")"
if [[ ! -d $ct/dicom ]]; then
  echo "$0: missing $ct/dicom" >&2
  exit 1
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/hes-peer-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC2054 # the commas belong to the seeds i,j,k
segment=("$build_dir/bin/hes-pipeline" segment --dicom "$ct/dicom" --seed 117,221,34
  --seed 121,230,57 --seed 135,168,79 --lower 23 --upper 164 --out "$work/mask.mha" --quiet)

# Peak resident set in kB, from GNU time, or from getrusage through Python where time is missing.
peak_kb=""
if [[ -x /usr/bin/time ]]; then
  if ! /usr/bin/time -v -o "$work/time.txt" "${segment[@]}" >"$work/segment.log" 2>&1; then
    echo "$0: failed: ${segment[*]}" >&2
    cat "$work/segment.log" >&2
    exit 1
  fi
  peak_kb=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$work/time.txt")
elif command -v python3 >/dev/null; then
  peak_kb=$(python3 - "${segment[@]}" <<'EOF'
import resource, subprocess, sys
if subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL).returncode != 0:
    sys.exit(1)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
EOF
  ) || {
    echo "$0: failed: ${segment[*]}" >&2
    exit 1
  }
else
  echo "$0: neither /usr/bin/time (apt-get install time) nor python3: cannot measure" >&2
  exit 1
fi
echo "${segment[*]}" | sed "s|$work|TMP|g; s|$build_dir|BUILD|g; s|$shared|SHARED|g"
awk -v kb="$peak_kb" 'BEGIN {
  printf "peak resident memory: %.0f MB\n", kb / 1024
  printf "target: under 1 GB: %s\n", (kb < 1024 * 1024) ? "met" : "NOT met" }'
exit "$status"
