#!/usr/bin/env bash
# The main job on the bundled data: installs what is missing, builds, writes the synthetic phantom
# case, and runs the paper's whole pipeline on it (hes-pipeline liver: segmentation from the
# case's seeds and window, surface, smoothing, the two decimated meshes, texture coordinates, the
# generated texture, the scene), printing how close the model lies to the phantom's true liver.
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
"$bin/hes-pipeline" liver --case "$out/phantom" --out "$out/liver"
echo "The model: $out/liver/liver.osgt (with liver.ply, liver_texture.png, liver_normal.png and"
echo "report.json beside it). Look at it with: osgviewer $out/liver/liver.osgt"
