#!/usr/bin/env bash
# run-package-test.sh BUILD_DIR LIBDIR CXX_COMPILER EXPECT_OSGT
#
# 1. `cmake --install` BUILD_DIR into a temporary prefix and check the layout.
# 2. The installed hes-conv loads its plugins from the prefix ($ORIGIN-relative to libsg), not
#    from the build tree (whose path libsg also knows, as a later fallback).
# 3. example-plugin/ builds against the prefix with find_package(HES) and hes_add_plugin(), the
#    installed hes-conv loads it through HES_PLUGIN_PATH and refuses its wrong-ABI twin, naming
#    the version; with the osgt plugin, a .hesdemo file converts to .osgt.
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

echo "-- out-of-tree plugin built with find_package(HES)"
example=$work/example-build
if ! cmake -S "$here/example-plugin" -B "$example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >"$work/example.log" 2>&1 ||
  ! cmake --build "$example" >>"$work/example.log" 2>&1; then
  cat "$work/example.log" >&2
  echo "FAIL: the example plugin did not build against the install" >&2
  exit 1
fi
hes_dir=$(sed -n 's/^HES_DIR:[A-Z]*=//p' "$example/CMakeCache.txt")
[[ $hes_dir == "$prefix/$libdir/cmake/HES" ]] ||
  fail "example found HES in '$hes_dir', not in the prefix"

formats=$(HES_PLUGIN_PATH=$example "$prefix/bin/hes-conv" --formats 2>&1) ||
  fail "hes-conv --formats with the example plugin exited non-zero"
echo "$formats" | grep -A1 '^hesdemo (reader/writer)' |
  grep -qxF "  loaded from $example/hesplugin_hesdemo.so" ||
  fail "example plugin hesdemo not listed as loaded from $example:"$'\n'"$formats"
echo "$formats" | grep -F "refused: $example/hesplugin_wrongabi.so" | grep -q "version 999" ||
  fail "wrong-ABI plugin not refused with its version 999:"$'\n'"$formats"
if echo "$formats" | grep -A1 '^wrongabi' | grep -q 'loaded from'; then
  fail "wrong-ABI plugin was loaded"
fi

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
err=$(HES_PLUGIN_PATH=$example "$prefix/bin/hes-conv" "$work/bad.hesdemo" "$work/bad.osgt" 2>&1) ||
  status=$?
[[ $status -ne 0 ]] || fail "hes-conv accepted a .hesdemo file with an index out of range"
echo "$err" | grep -qF "$work/bad.hesdemo:3:" ||
  fail "error for the bad .hesdemo file does not name file and line 3: $err"
[[ ! -e $work/bad.osgt ]] || fail "a failed conversion left $work/bad.osgt behind"

if [[ $expect_osgt == 1 ]]; then
  echo "-- convert .hesdemo to .osgt with the installed hes-conv"
  if HES_PLUGIN_PATH=$example "$prefix/bin/hes-conv" "$work/shape.hesdemo" "$work/shape.osgt" \
    >"$work/convert.log" 2>&1; then
    head -n 1 "$work/shape.osgt" | grep -q '^#Ascii Scene' ||
      fail "$work/shape.osgt is not an .osgt file"
    grep -q 'osg::Geometry' "$work/shape.osgt" || fail "no osg::Geometry in $work/shape.osgt"
    grep -qF "4 vertices, 4 triangles" "$work/convert.log" ||
      fail "conversion did not carry the 4 vertices and 4 triangles: $(cat "$work/convert.log")"
  else
    fail "hes-conv shape.hesdemo shape.osgt: $(cat "$work/convert.log")"
  fi
else
  echo "-- (no osgt plugin in this build: .hesdemo -> .osgt conversion not checked)"
fi

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "package install: all checks passed"
