#!/usr/bin/env bash
# run-package-test.sh BUILD_DIR LIBDIR CXX_COMPILER EXPECT_OSGT
#
# 1. `cmake --install` BUILD_DIR into a temporary prefix and check the layout.
# 2. The installed hes-conv loads its plugins from the prefix ($ORIGIN-relative to libsg), not
#    from the build tree (whose path libsg also knows, as a later fallback).
# 3. The example plugins of examples/plugins/ build against the prefix with find_package(HES)
#    and hes_add_plugin(), as a plugin author builds them, and the installed tools load them
#    through HES_PLUGIN_PATH:
#    - reader-writer: hes-conv --formats lists hesdemo; .hesdemo converts to .hesdemo and .stl
#      and back (and to .osgt with the osgt plugin); a bad file fails naming file and line.
#    - stage: hes-pipeline stages lists dilate; hes-pipeline run runs it in a preset chain
#      (volume -> levelset -> dilate) and the mask grows; a bad parameter is refused.
#    - device: hes-haptics devices lists circle; checks/hes-device-check opens it through the
#      registry and runs servo-loop ticks with the tip on its circle.
#    checks/ also builds a plugin with the wrong ABI version: hes-conv refuses it, naming 999.
set -euo pipefail

if [[ $# -ne 4 ]]; then
  echo "usage: $0 BUILD_DIR LIBDIR CXX_COMPILER EXPECT_OSGT" >&2
  exit 2
fi
build_dir=$1
libdir=$2
cxx=$3
expect_osgt=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

work=$(mktemp -d "${TMPDIR:-/tmp}/hes-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
check_file() {
  [[ -f $prefix/$1 ]] || fail "missing $prefix/$1"
}

echo "-- install into $prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log" ||
  { cat "$work/install.log" >&2; echo "FAIL: cmake --install" >&2; exit 1; }

echo "-- layout"
[[ -x $prefix/bin/hes-conv ]] || fail "missing executable $prefix/bin/hes-conv"
compgen -G "$prefix/$libdir/libsg.so*" >/dev/null || fail "missing $prefix/$libdir/libsg.so*"
check_file "include/sg/io/Plugin.h"
check_file "include/sg/io/ReaderWriter.h"
check_file "include/sg/nodes/Geometry.h"
# What the example stage and device plugins build against, and the HID device rule.
compgen -G "$prefix/$libdir/libpipeline.so*" >/dev/null || fail "missing $prefix/$libdir/libpipeline.so*"
check_file "include/pipeline/stage/Stage.h"
check_file "include/sg/haptics/HapticDevice.h"
check_file "share/hes/udev/70-hes-haptics.rules"
for f in HESConfig.cmake HESConfigVersion.cmake HESTargets.cmake HesPlugin.cmake; do
  check_file "$libdir/cmake/HES/$f"
done
plugin_dir=$prefix/$libdir/hes/plugins
[[ -d $plugin_dir ]] || fail "missing plugin folder $plugin_dir"
shopt -s nullglob
built_plugins=("$build_dir/$libdir/hes/plugins"/hesplugin_*.so)
installed_plugins=("$plugin_dir"/hesplugin_*.so)
shopt -u nullglob
[[ ${#installed_plugins[@]} -eq ${#built_plugins[@]} ]] ||
  fail "${#built_plugins[@]} plugins built, ${#installed_plugins[@]} installed in $plugin_dir"

for built in "${built_plugins[@]}"; do
  manifest=${built%.so}.manifest
  [[ ! -f $manifest ]] || [[ -f $plugin_dir/$(basename "$manifest") ]] ||
    fail "$(basename "$manifest") built but not installed"
done

echo "-- installed hes-conv finds the installed plugins"
formats=$(env -u HES_PLUGIN_PATH "$prefix/bin/hes-conv" --formats 2>&1) ||
  fail "hes-conv --formats exited non-zero"
echo "$formats" | grep -qxF "  $plugin_dir" ||
  fail "plugin folder $plugin_dir not among the folders searched"
loaded=$(echo "$formats" | sed -n 's/^  loaded from //p')
loaded_count=$(echo -n "$loaded" | grep -c . || true)
[[ $loaded_count -eq ${#built_plugins[@]} ]] ||
  fail "$loaded_count plugins loaded, ${#built_plugins[@]} built"
while read -r path; do
  [[ -z $path || $path == "$plugin_dir"/* ]] || fail "plugin loaded from outside the prefix: $path"
done <<<"$loaded"
# The build tree's copies are listed as not used (the build-tree folder comes last); a refusal
# of an installed plugin is a failure.
if echo "$formats" | grep -qF "refused: $plugin_dir/"; then
  fail "installed plugins refused: $(echo "$formats" | grep -F "refused: $plugin_dir/")"
fi

examples=$(cd "$here/../../examples/plugins" && pwd)
# Builds one out-of-tree project against the prefix, as its README comment says, into
# $work/build-NAME; a failure to build ends the test (nothing after it could run).
build_against_prefix() {
  local name=$1 source=$2 dir=$work/build-$1
  if ! cmake -S "$source" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >"$work/$name.log" 2>&1 ||
    ! cmake --build "$dir" >>"$work/$name.log" 2>&1; then
    cat "$work/$name.log" >&2
    echo "FAIL: $source did not build against the install" >&2
    exit 1
  fi
  local hes_dir
  hes_dir=$(sed -n 's/^HES_DIR:[A-Z]*=//p' "$dir/CMakeCache.txt")
  [[ $hes_dir == "$prefix/$libdir/cmake/HES" ]] ||
    fail "$name found HES in '$hes_dir', not in the prefix"
}

echo "-- example plugins built out of tree with find_package(HES)"
build_against_prefix reader-writer "$examples/reader-writer"
build_against_prefix stage "$examples/stage"
build_against_prefix device "$examples/device"
build_against_prefix checks "$here/checks"
rw=$work/build-reader-writer
stage=$work/build-stage
device=$work/build-device
checks=$work/build-checks
for plugin in "$rw/hesplugin_hesdemo" "$stage/hesplugin_dilate_stage" "$device/hesplugin_circle"; do
  [[ -f $plugin.so && -f $plugin.manifest ]] || fail "$plugin.so or its .manifest was not built"
done

echo "-- hes-conv lists every example plugin as loaded and refuses the wrong ABI"
formats=$(HES_PLUGIN_PATH=$rw:$stage:$device:$checks "$prefix/bin/hes-conv" --formats 2>&1) ||
  fail "hes-conv --formats with the example plugins exited non-zero"
for expected in "hesdemo (reader/writer)|$rw/hesplugin_hesdemo.so" \
  "dilate (stage)|$stage/hesplugin_dilate_stage.so" \
  "circle (device)|$device/hesplugin_circle.so"; do
  echo "$formats" | grep -A1 "^${expected%%|*}" | grep -qxF "  loaded from ${expected#*|}" ||
    fail "${expected%%|*} not listed as loaded from ${expected#*|}:"$'\n'"$formats"
done
echo "$formats" | grep -A2 '^hesdemo (reader/writer)' | grep -q '\.hesdemo .*reads scenes, writes scenes' ||
  fail "hesdemo does not list reading and writing .hesdemo:"$'\n'"$formats"
echo "$formats" | grep -F "refused: $checks/hesplugin_wrongabi.so" | grep -q "version 999" ||
  fail "wrong-ABI plugin not refused with its version 999:"$'\n'"$formats"
if echo "$formats" | grep -A1 '^wrongabi' | grep -q 'loaded from'; then
  fail "wrong-ABI plugin was loaded"
fi

echo "-- reader-writer: hes-conv reads and writes .hesdemo"
conv() { HES_PLUGIN_PATH=$rw "$prefix/bin/hes-conv" "$@"; }
cat >"$work/shape.hesdemo" <<'DEMO'
hesdemo 1
vertex 0 0 0
vertex 10 0 0
vertex 0 10 0
vertex 0 0 10
triangle 0 2 1
triangle 0 1 3
triangle 0 3 2
triangle 1 2 3
DEMO
printf 'hesdemo 1\nvertex 0 0 0\ntriangle 0 1 2\n' >"$work/bad.hesdemo"
status=0
err=$(conv "$work/bad.hesdemo" "$work/bad.stl" 2>&1) || status=$?
[[ $status -ne 0 ]] || fail "hes-conv accepted a .hesdemo file with an index out of range"
echo "$err" | grep -qF "$work/bad.hesdemo:3:" ||
  fail "error for the bad .hesdemo file does not name file and line 3: $err"
[[ ! -e $work/bad.stl ]] || fail "a failed conversion left $work/bad.stl behind"
# .hesdemo -> .hesdemo -> .stl -> .hesdemo: the writer's output reads back, through another
# format too, with the same 4 vertices and 4 triangles.
if conv "$work/shape.hesdemo" "$work/copy.hesdemo" >"$work/copy.log" 2>&1 &&
  conv "$work/copy.hesdemo" "$work/shape.stl" >"$work/stl.log" 2>&1 &&
  conv "$work/shape.stl" "$work/back.hesdemo" >"$work/back.log" 2>&1; then
  [[ $(head -n 1 "$work/copy.hesdemo") == "hesdemo 1" ]] ||
    fail "$work/copy.hesdemo does not start with 'hesdemo 1'"
  [[ $(grep -c '^vertex ' "$work/copy.hesdemo") -eq 4 &&
    $(grep -c '^triangle ' "$work/copy.hesdemo") -eq 4 ]] ||
    fail "$work/copy.hesdemo lacks the 4 vertices and 4 triangles: $(cat "$work/copy.hesdemo")"
  [[ $(grep -c '^triangle ' "$work/back.hesdemo") -eq 4 ]] ||
    fail "$work/back.hesdemo (through .stl) lacks the 4 triangles: $(cat "$work/back.hesdemo")"
  grep -qF "4 vertices, 4 triangles" "$work/copy.log" ||
    fail "conversion did not carry the 4 vertices and 4 triangles: $(cat "$work/copy.log")"
else
  fail "hes-conv between .hesdemo and .stl: $(cat "$work"/{copy,stl,back}.log 2>/dev/null)"
fi

if [[ $expect_osgt == 1 ]]; then
  echo "-- reader-writer: convert .hesdemo to .osgt with the installed hes-conv"
  if conv "$work/shape.hesdemo" "$work/shape.osgt" >"$work/convert.log" 2>&1; then
    head -n 1 "$work/shape.osgt" | grep -q '^#Ascii Scene' ||
      fail "$work/shape.osgt is not an .osgt file"
    grep -q 'osg::Geometry' "$work/shape.osgt" || fail "no osg::Geometry in $work/shape.osgt"
  else
    fail "hes-conv shape.hesdemo shape.osgt: $(cat "$work/convert.log")"
  fi
else
  echo "-- (no osgt plugin in this build: .hesdemo -> .osgt conversion not checked)"
fi

echo "-- stage: hes-pipeline lists dilate and runs it in a preset chain"
pipeline() { HES_PLUGIN_PATH=$stage "$prefix/bin/hes-pipeline" "$@"; }
stages=$(pipeline stages 2>&1) || fail "hes-pipeline stages exited non-zero: $stages"
echo "$stages" | grep -q '^dilate: example plugin' ||
  fail "hes-pipeline stages does not list dilate:"$'\n'"$stages"
echo "$stages" | grep -A2 '^dilate:' | grep -q "radius_mm .*default '2'" ||
  fail "hes-pipeline stages does not list dilate's radius_mm:"$'\n'"$stages"
# A 20^3 MetaImage, 2 mm voxels: a bright 10^3 cube (200) in the middle of a dark one (20).
{
  printf 'ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n'
  printf 'DimSize = 20 20 20\nElementSpacing = 2 2 2\nOffset = 0 0 0\nElementType = MET_UCHAR\n'
  printf 'ElementDataFile = LOCAL\n'
  for ((k = 0; k < 20; ++k)); do
    for ((j = 0; j < 20; ++j)); do
      row=
      for ((i = 0; i < 20; ++i)); do
        if ((i >= 5 && i < 15 && j >= 5 && j < 15 && k >= 5 && k < 15)); then
          row+='\xc8'
        else
          row+='\x14'
        fi
      done
      printf "$row"
    done
  done
} >"$work/cube.mha"
cat >"$work/chain.json" <<JSON
{"stages": [
  {"stage": "volume", "parameters": {"file": "$work/cube.mha"}},
  {"stage": "levelset",
   "parameters": {"seeds": [[9, 9, 9]], "lower": 100, "upper": 255, "refine_window": "off",
                  "opening_radius_mm": 2, "initial_radius_mm": 2, "smoothing_sigma_mm": 0.5},
   "save": "$work/cube_mask.mha"},
  {"stage": "dilate", "parameters": {"radius_mm": 4}, "save": "$work/grown.mha"}
]}
JSON
if pipeline run "$work/chain.json" --quiet --report "$work/run.json" >"$work/run.log" 2>&1; then
  [[ -f $work/grown.mha ]] || fail "hes-pipeline run did not save $work/grown.mha"
  # The report's counts, flattened to "name=value" pairs per stage, in order.
  counts=$(tr -d ' \n' <"$work/run.json" | grep -o '"counts":{[^}]*}' | tail -n 1)
  before=$(echo "$counts" | grep -o '"voxels_before":[0-9.e+]*' | cut -d: -f2)
  after=$(echo "$counts" | grep -o '"voxels":[0-9.e+]*' | cut -d: -f2)
  if [[ -z $before || -z $after ]]; then
    fail "no dilate counts in the run report: $(cat "$work/run.json")"
  else
    awk -v b="$before" -v a="$after" 'BEGIN { exit !(b > 0 && a > b) }' ||
      fail "dilate did not grow the mask ($before -> $after voxels): $(cat "$work/run.log")"
  fi
else
  fail "hes-pipeline run with the dilate stage: $(cat "$work/run.log")"
fi
sed 's/"radius_mm": 4/"radius_mm": 99/' "$work/chain.json" >"$work/bad-chain.json"
status=0
err=$(pipeline run "$work/bad-chain.json" --quiet 2>&1) || status=$?
[[ $status -ne 0 ]] || fail "hes-pipeline run accepted dilate radius_mm 99"
echo "$err" | grep -q "radius_mm must be a number from 0 to 50" ||
  fail "the error for radius_mm 99 does not say why: $err"

echo "-- device: hes-haptics lists circle and a servo loop drives it"
devices=$(HES_PLUGIN_PATH=$device "$prefix/bin/hes-haptics" devices 2>&1) ||
  fail "hes-haptics devices exited non-zero: $devices"
echo "$devices" | grep -qxF "circle ($device/hesplugin_circle.so): 1 device" ||
  fail "hes-haptics devices does not list the circle plugin:"$'\n'"$devices"
echo "$devices" | grep -q '^  circle  example device plugin' ||
  fail "hes-haptics devices does not list the circle device:"$'\n'"$devices"
if HES_PLUGIN_PATH=$device "$checks/hes-device-check" circle:20:1 500 >"$work/device.log" 2>&1
then
  grep -qxF "plugin circle from $device/hesplugin_circle.so" "$work/device.log" ||
    fail "hes-device-check did not open the circle plugin: $(cat "$work/device.log")"
  grep -qxF "ticks 500 valid 500" "$work/device.log" ||
    fail "the servo loop did not run 500 ticks with valid readings: $(cat "$work/device.log")"
  # Every tip printed lies on the 20 mm circle in the x-y plane.
  awk '/^tip / { n++; r = sqrt($2 * $2 + $3 * $3); if (r < 19.9 || r > 20.1 || $4 != 0) bad++ }
       END { exit !(n == 5 && bad == 0) }' "$work/device.log" ||
    fail "the circle device's tip is not on its 20 mm circle: $(cat "$work/device.log")"
else
  fail "hes-device-check circle:20:1: $(cat "$work/device.log")"
fi
status=0
err=$(HES_PLUGIN_PATH=$device "$checks/hes-device-check" circle:twenty:1 10 2>&1) || status=$?
[[ $status -ne 0 ]] && echo "$err" | grep -q "expected circle or circle:RADIUS_MM:PERIOD_S" ||
  fail "a bad circle URI was not refused with a reason: $err"

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "package install: all checks passed"
