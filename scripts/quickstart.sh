#!/usr/bin/env bash
# The main job on the bundled data: installs what is missing, builds, writes the synthetic phantom
# case, segments its liver with the case's seeds and window (printing Dice against its truth),
# and converts the surface to the native format with smoothed normals.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
bin=$root/build/bin
out=$root/out
mkdir -p "$out"
# The phantom is deterministic: one written earlier is the same case, so it is reused.
if [ -f "$out/phantom/case.json" ]; then
  echo "Using the phantom in $out/phantom"
else
  "$bin/hes-pipeline" phantom "$out/phantom"
fi
"$bin/hes-pipeline" segment --case "$out/phantom" --out "$out/liver_mask.mha" \
  --mesh "$out/liver.stl" --report "$out/report.json"
"$bin/hes-conv" "$out/liver.stl" "$out/liver.osgt" --smooth
echo "View it with: osgviewer $out/liver.osgt"
