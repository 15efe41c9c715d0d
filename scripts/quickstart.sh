#!/usr/bin/env bash
# The main job on the bundled data: installs what is missing, builds, writes the synthetic phantom
# case, and runs the paper's whole pipeline on it (hes-pipeline liver: segmentation from the
# case's seeds and window, surface, smoothing, the two decimated meshes, texture coordinates, the
# generated texture, the scene), printing how close the model lies to the phantom's true liver;
# then opens the viewer on the model with the simulated haptic device (with no display: renders
# the model and the slices with the seeds to PNG files and says where they are).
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
echo "The model: $out/liver/liver.osgt (with liver.ply, liver_mask.mha, the textures, case.json"
echo "and report.json beside it)."

# The picture of the choice the run was made from: the slices with the seeds and the window, read
# back from the case.json the run wrote beside the model.
show_offscreen() {
  "$bin/hes-view" --case "$out/liver" --offscreen 1280x720 --output "$out/liver/seeds.png" >/dev/null
  "$bin/hes-view" "$out/liver/liver.osgt" --offscreen 1280x720 --output "$out/liver/liver.png" \
    --frames 1 >/dev/null
  echo "No display here: the seeds on the slices are in $out/liver/seeds.png, the model in"
  echo "$out/liver/liver.png. On a machine with a display this opens the viewer on the model with"
  echo "the simulated haptic device; hes-view --case $out/phantom starts the clinic flow there."
}
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${HES_NO_WINDOW:-}" ]; then
  echo "Opening the model with the simulated haptic device: move the mouse over the liver, the"
  echo "wheel pushes the tip in, 1 to 5 set the stiffness, ? lists the keys, Esc quits."
  "$bin/hes-view" "$out/liver/liver.osgt" --haptic sim || show_offscreen
else
  show_offscreen
fi
