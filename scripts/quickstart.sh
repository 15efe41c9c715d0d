#!/usr/bin/env bash
# The main job on the bundled data: installs what is missing, builds, and converts the bundled
# sample organ to the native format with smoothed normals.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
mkdir -p "$root/out"
"$root/build/bin/hes-conv" "$root/data/sample/organ.ply" "$root/out/organ.osgt" --smooth
echo "Open it with: osgviewer $root/out/organ.osgt"
