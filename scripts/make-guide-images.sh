#!/usr/bin/env bash
# make-guide-images.sh [BUILD_DIR]: the README user guide's pictures, made by HES's own offscreen
# renderer from the synthetic phantom (no patient's scan goes into the repository): the seed
# view with the phantom's seeds and window, and the model the run makes from them.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-$root/build}/bin
images=$root/docs/images
work=$(mktemp -d "${TMPDIR:-/tmp}/hes-guide.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$images"
"$bin/hes-pipeline" phantom "$work/phantom" >/dev/null
"$bin/hes-view" --case "$work/phantom" --offscreen 1280x720 --output "$images/clinic-seeds.png"
"$bin/hes-view" --case "$work/phantom" --offscreen 1280x720 --run --out "$work/liver" >/dev/null \
  2>&1
"$bin/hes-view" "$work/liver/liver.osgt" --offscreen 1280x720 --frames 1 \
  --output "$images/clinic-model.png" >/dev/null
echo "Wrote $images/clinic-seeds.png and $images/clinic-model.png"
