#!/usr/bin/env bash
# Whole-process conversion times, HES's hes-conv against OpenSceneGraph's osgconv, on the real
# liver surface; the segmentation pipeline's Dice, stage times and memory on the real cases; then
# the smoothing micro benchmark (sg_bench). Prints figures; asserts nothing
# about speed, but fails when a conversion fails.
#
#   scripts/run-benchmark.sh BUILD_DIR        (HES_BENCH_RUNS=N runs per figure, default 5)
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${HES_BENCH_RUNS:-5}
if ! [[ $runs =~ ^[0-9]+$ ]] || [[ $runs -eq 0 ]]; then
  echo "$0: HES_BENCH_RUNS must be a positive whole number, not '$runs'" >&2
  exit 2
fi
shared=${HES_SHARED_DATA:-$source_dir/../shared/data}
stl=$shared/liver-surface-msml/LiverSurface.stl
hes_conv=$build_dir/bin/hes-conv

for need in "$hes_conv" "$stl"; do
  if [[ ! -e $need ]]; then
    echo "$0: missing $need" >&2
    exit 1
  fi
done
if ! command -v osgconv >/dev/null; then
  echo "$0: osgconv not found (apt-get install openscenegraph)" >&2
  exit 1
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/hes-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

# One run's wall time in microseconds.
wall_us() {
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null 2>&1
  end=$(date +%s%N)
  echo $(((end - start) / 1000))
}
median_ms() {
  sort -n | awk '{ t[NR] = $1 }
    END { m = (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2; printf "%.1f", m / 1000 }'
}
# An untimed run that must succeed; it also brings the input into the page cache.
warm_up() {
  if ! "$@" >"$work/last.log" 2>&1; then
    echo "$0: failed: $*" >&2
    cat "$work/last.log" >&2
    exit 1
  fi
}

# osgconv runs osgUtil::Optimizer on what it read unless OSG_OPTIMIZER=OFF; HES optimizes
# nothing, so the fair comparison turns it off. The last row shows its default for reference.
osg_off() { env OSG_OPTIMIZER=OFF osgconv "$@"; }
osg_default() { env -u OSG_OPTIMIZER osgconv "$@"; }

rows=()
# compare NAME: times the commands in the arrays hes_cmd and osg_cmd, $runs times each, taking
# turns so that both see the same load on a shared machine, and adds a row of medians.
compare() {
  warm_up "${hes_cmd[@]}"
  warm_up "${osg_cmd[@]}"
  local hes=() osg=()
  for ((i = 0; i < runs; i++)); do
    hes+=("$(wall_us "${hes_cmd[@]}")")
    osg+=("$(wall_us "${osg_cmd[@]}")")
  done
  hes_ms=$(printf '%s\n' "${hes[@]}" | median_ms)
  osg_ms=$(printf '%s\n' "${osg[@]}" | median_ms)
  rows+=("$(awk -v n="$1" -v h="$hes_ms" -v o="$osg_ms" \
    'BEGIN { printf "%-40s %10.1f %12.1f %8.2f", n, h, o, o / h }')")
}

warm_up osg_off "$stl" "$work/liver.osgt"

hes_cmd=("$hes_conv" "$stl" "$work/hes-from-stl.osgt")
osg_cmd=(osg_off "$stl" "$work/osg-from-stl.osgt")
compare "LiverSurface.stl -> .osgt"

hes_cmd=("$hes_conv" "$work/liver.osgt" "$work/hes-from-osgt.osgt")
osg_cmd=(osg_off "$work/liver.osgt" "$work/osg-from-osgt.osgt")
compare ".osgt -> .osgt"
ratio=$(awk -v h="$hes_ms" -v o="$osg_ms" 'BEGIN { printf "%.2f", o / h }')
met=$(awk -v r="$ratio" 'BEGIN { print (r >= 3) ? "met" : "NOT met" }')

osg_cmd=(osg_default "$work/liver.osgt" "$work/osg-opt-from-osgt.osgt")
compare ".osgt -> .osgt (osgconv optimizer on)"

# The cost of loading every plugin (the image plugin pulls in OpenImageIO's ~260 libraries).
warm_up "$hes_conv" --formats
startup=()
for ((i = 0; i < runs; i++)); do
  startup+=("$(wall_us "$hes_conv" --formats)")
done
startup_ms=$(printf '%s\n' "${startup[@]}" | median_ms)

echo
echo "Whole-process wall time, median of $runs runs, in ms. Inputs: $(basename "$stl")" \
  "($(stat -c %s "$stl") bytes) and the .osgt osgconv made from it ($(stat -c %s \
  "$work/liver.osgt") bytes)."
echo "osgconv runs with OSG_OPTIMIZER=OFF (HES optimizes nothing) except in the last row."
printf '%-40s %10s %12s %8s\n' "case" "HES ms" "osgconv ms" "ratio"
printf '%s\n' "${rows[@]}"
plugins=("$build_dir"/lib*/hes/plugins/hesplugin_*.so)
echo "hes-conv --formats, which loads all ${#plugins[@]} plugins: $startup_ms ms (a conversion" \
  "that loads them all pays this too)"
echo "target: HES >= 3x faster than osgconv on .osgt -> .osgt: ratio $ratio, $met"
echo "(load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); figures from a busy machine vary)"

# The segmentation pipeline on the shared cases and the phantom: Dice against the expert mask and
# the levelset and surface stage times (median of $runs), and peak resident memory of the whole
# `hes-pipeline segment` process. Issue 3's targets are printed beside them.
hes_pipeline=$build_dir/bin/hes-pipeline
if [[ -x $hes_pipeline ]]; then
  "$hes_pipeline" phantom "$work/phantom" >/dev/null
  echo
  echo "Segmentation (hes-pipeline segment --case, default parameters; stage times median of $runs):"
  printf '%-20s %7s %12s %12s %14s\n' "case" "Dice" "levelset ms" "surface ms" "peak RSS MB"
  for case_dir in "$shared/chaos-mr-t2spir-1" "$shared/ircadb-ct-1.17" "$work/phantom"; do
    [[ -f $case_dir/case.json ]] || continue
    levelset=() surface=() dice="" rss=""
    for ((i = 0; i < runs; i++)); do
      log=$work/segment.log
      if [[ -x /usr/bin/time ]]; then
        /usr/bin/time -f "rss_kb %M" -o "$work/time.txt" "$hes_pipeline" segment --case "$case_dir" \
          --out "$work/mask.mha" --mesh "$work/liver.stl" >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
        rss=$(awk '/rss_kb/ { printf "%.0f", $2 / 1024 }' "$work/time.txt")
      else
        "$hes_pipeline" segment --case "$case_dir" --out "$work/mask.mha" \
          --mesh "$work/liver.stl" >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
        rss="n/a"
      fi
      levelset+=("$(awk '/levelset done in/ { print $(NF - 1) * 1000 }' "$log")")
      surface+=("$(awk '/surface done in/ { print $(NF - 1) * 1000 }' "$log")")
      dice=$(awk '/^Dice/ { print $2 }' "$log")
    done
    printf '%-20s %7s %12s %12s %14s\n' "$(basename "$case_dir")" "$dice" \
      "$(printf '%s\n' "${levelset[@]}" | median_ms)" "$(printf '%s\n' "${surface[@]}" | median_ms)" "$rss"
  done
  echo "targets: Dice >= 0.90 (MRI, CT), >= 0.95 (phantom); levelset < 1000 ms (MRI), < 6000 ms (CT);"
  echo "surface < 300 ms; peak RSS on ircadb-ct-1.17 < 1024 MB. Peers (ITK, VTK): scripts/run-peer-benchmark.sh"
fi

# The paper's whole pipeline (issue 4): hes-pipeline liver on each case, wall time of the whole
# process (DICOM reading and writing the scene, textures and PLY included; no comparison) with its
# peak memory, median of $runs; then one run with the comparison against the case's expert mask.
if [[ -x $hes_pipeline ]]; then
  echo
  echo "Liver pipeline (hes-pipeline liver --case, preset paper; wall time of the whole process, median of $runs):"
  printf '%-20s %9s %10s %9s %10s %11s %9s %9s %11s\n' "case" "wall ms" "stages ms" "RSS MB" \
    "dist mm" "volume %" "degen." "stretch95" "seam edges"
  for case_dir in "$shared/chaos-mr-t2spir-1" "$shared/ircadb-ct-1.17" "$work/phantom"; do
    [[ -f $case_dir/case.json ]] || continue
    walls=() stages=() rss=""
    for ((i = 0; i < runs; i++)); do
      log=$work/liver.log
      start=$(date +%s%N)
      if [[ -x /usr/bin/time ]]; then
        /usr/bin/time -f "rss_kb %M" -o "$work/time.txt" "$hes_pipeline" liver --case "$case_dir" \
          --out "$work/liver" --no-truth --quiet >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
        rss=$(awk '/rss_kb/ { printf "%.0f", $2 / 1024 }' "$work/time.txt")
      else
        "$hes_pipeline" liver --case "$case_dir" --out "$work/liver" --no-truth --quiet \
          >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
        rss="n/a"
      fi
      end=$(date +%s%N)
      walls+=("$(((end - start) / 1000))")
      stages+=("$(awk '/^Wrote/ { print $(NF - 1) * 1000 }' "$log")")
    done
    "$hes_pipeline" liver --case "$case_dir" --out "$work/liver" --quiet >"$log" 2>&1 ||
      { cat "$log" >&2; exit 1; }
    # "Against ...: mean distance D mm (95% within P mm), volume V ml (+C%)"
    dist=$(awk '/^Against/ { for (i = 1; i <= NF; ++i) if ($i == "distance") print $(i + 1) }' "$log")
    change=$(awk '/^Against/ { gsub(/[()%+]/, "", $NF); print $NF }' "$log")
    report=$work/liver/report.json
    field() { grep -o "\"$1\": [-0-9.e+]*" "$report" | head -1 | awk '{ print $2 }'; }
    printf '%-20s %9s %10s %9s %10s %11s %9s %9.2f %11s\n' "$(basename "$case_dir")" \
      "$(printf '%s\n' "${walls[@]}" | median_ms)" "$(printf '%s\n' "${stages[@]}" | median_ms)" \
      "$rss" "$dist" "$change" "$(field degenerate_uv_triangles)" "$(field stretch_p95)" \
      "$(field seam_discontinuities)"
  done
  echo "targets: chaos-mr-t2spir-1 < 3000 ms, ircadb-ct-1.17 < 15000 ms with peak RSS < 1024 MB;"
  echo "mean distance to the expert surface < 3 mm and volume within 5% on chaos-mr-t2spir-1;"
  echo "no degenerate texture triangles; 95th percentile stretch < 2."
fi

# The viewer (issue 5): hes-view's frame time against hes-gl-baseline (the same mesh and shader
# in plain GL) and side-by-side stereo against mono, offscreen at 1280x720 on llvmpipe, on the
# liver hes-pipeline makes from the CHAOS case (the phantom where that case is missing). Each
# figure is the median over $runs runs of each program's frame_ms_median (30 frames), the three
# taking turns so that they see the same load.
hes_view=$build_dir/bin/hes-view
gl_baseline=$build_dir/bin/hes-gl-baseline
if [[ -x $hes_pipeline && -x $hes_view && -x $gl_baseline ]]; then
  viewer_case=$shared/chaos-mr-t2spir-1
  [[ -f $viewer_case/case.json ]] || viewer_case=$work/phantom
  warm_up "$hes_pipeline" liver --case "$viewer_case" --out "$work/viewer-liver" --no-truth --quiet
  scene=$work/viewer-liver/liver.osgt
  frame_ms() { "$@" 2>/dev/null | awk '/^frame_ms_median:/ { print $2 }'; }
  warm_up "$hes_view" "$scene" --offscreen 1280x720 --frames 2
  warm_up "$gl_baseline" "$scene" 1280x720 2
  mono=() base=() sbs=() own=() fwd=() fwdsbs=()
  for ((i = 0; i < runs; i++)); do
    mono+=("$(frame_ms "$hes_view" "$scene" --offscreen 1280x720 --frames 30)")
    base+=("$(frame_ms "$gl_baseline" "$scene" 1280x720 30)")
    sbs+=("$(frame_ms "$hes_view" "$scene" --offscreen 1280x720 --frames 30 --stereo side-by-side)")
    fwd+=("$(frame_ms "$hes_view" "$scene" --offscreen 1280x720 --frames 30 --shading forward)")
    fwdsbs+=("$(frame_ms "$hes_view" "$scene" --offscreen 1280x720 --frames 30 --shading forward \
      --stereo side-by-side)")
    own+=("$(frame_ms "$hes_view" "$scene" --offscreen 1280x720 --frames 30 --stereo side-by-side \
      --split-eye-aspect)")
  done
  median() { printf '%s\n' "$@" | sort -n | awk '{ t[NR] = $1 }
    END { printf "%.2f", (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2 }'; }
  mono_ms=$(median "${mono[@]}")
  base_ms=$(median "${base[@]}")
  sbs_ms=$(median "${sbs[@]}")
  fwd_ms=$(median "${fwd[@]}")
  fwdsbs_ms=$(median "${fwdsbs[@]}")
  own_ms=$(median "${own[@]}")
  shading=$("$hes_view" "$scene" --offscreen 64x64 --frames 1 2>/dev/null | awk '/^shading:/ { print $2 }')
  triangles=$("$hes_view" "$scene" --offscreen 64x64 --frames 1 2>/dev/null | awk '/^triangles:/ { print $2 }')
  # Loading (load_ms: reading the scene and its textures) and peak resident memory of a whole
  # hes-view run with the liver at 1280x720.
  loads=() rss="n/a"
  for ((i = 0; i < runs; i++)); do
    loads+=("$("$hes_view" "$scene" --offscreen 1280x720 --frames 2 2>/dev/null |
      awk '/^load_ms:/ { print $2 }')")
  done
  load_ms=$(median "${loads[@]}")
  # The stereo ratio frame by frame in turn (hes-stereo-bench: mono and side by side drawn one
  # after the other in one process), the median of $runs runs of 40 rounds: separate runs
  # compare two moments of a machine whose speed wanders as much as two modes.
  stereo_bench=$build_dir/bin/hes-stereo-bench
  turn_ratio="n/a" turn_ratio_fwd="n/a"
  if [[ -x $stereo_bench ]]; then
    ratios=() ratios_fwd=()
    for ((i = 0; i < runs; i++)); do
      "$stereo_bench" "$scene" 1280x720 40 >"$work/stereo-bench.txt" 2>/dev/null || true
      ratios+=("$(awk '/^side_by_side_ratio:/ { print $2 }' "$work/stereo-bench.txt")")
      ratios_fwd+=("$(awk '/^side_by_side_ratio_forward:/ { print $2 }' "$work/stereo-bench.txt")")
    done
    turn_ratio=$(median "${ratios[@]}")
    turn_ratio_fwd=$(median "${ratios_fwd[@]}")
  fi
  if [[ -x /usr/bin/time ]]; then
    /usr/bin/time -f "rss_kb %M" -o "$work/view-time.txt" "$hes_view" "$scene" --offscreen \
      1280x720 --frames 30 >/dev/null 2>&1
    rss=$(awk '/rss_kb/ { printf "%.0f", $2 / 1024 }' "$work/view-time.txt")
  fi
  echo
  echo "Viewer (offscreen 1280x720, $(basename "$viewer_case") liver, $triangles triangles, the" \
    "full shader; frame_ms_median of 30 frames, median of $runs runs):"
  printf '%-36s %10s %8s\n' "program" "ms/frame" "fps"
  for row in "hes-view (mono, $shading):$mono_ms" "hes-view --shading forward:$fwd_ms" \
    "hes-gl-baseline (forward):$base_ms" "hes-view --stereo side-by-side:$sbs_ms" \
    "  the same, --shading forward:$fwdsbs_ms" "  the same, --split-eye-aspect:$own_ms"; do
    awk -v n="${row%%:*}" -v t="${row##*:}" 'BEGIN { printf "%-36s %10.2f %8.1f\n", n, t, 1000 / t }'
  done
  awk -v m="$mono_ms" -v b="$base_ms" -v s="$sbs_ms" -v f="$fwd_ms" -v t="$turn_ratio" \
    -v tf="$turn_ratio_fwd" -v fs="$fwdsbs_ms" 'BEGIN {
    r = f / b; q = m / s;
    printf "target: hes-view within 1.15x of hes-gl-baseline (both forward: the scene graph'"'"'s cost): %.2fx, %s\n", r, (r <= 1.15) ? "met" : "NOT met";
    printf "        hes-view as it draws by default against the same: %.2fx\n", m / b;
    printf "target: at least 20 fps mono: %.1f fps, %s\n", 1000 / m, (1000 / m >= 20) ? "met" : "NOT met";
    if (t == "n/a") printf "target: side-by-side at least 0.8x the mono rate: %.2fx, %s\n", q, (q >= 0.8) ? "met" : "NOT met";
    else {
      printf "target: side-by-side at least 0.8x the mono rate, frame by frame in turn: %.2fx, %s\n", t, (t >= 0.8) ? "met" : "NOT met";
      printf "        forward: %.2fx; from the separate runs above: %.2fx (forward %.2fx)\n", tf, q, f / fs } }'
  awk -v l="$load_ms" -v r="$rss" 'BEGIN {
    printf "target: loading under 200 ms: %.1f ms, %s\n", l, (l < 200) ? "met" : "NOT met";
    if (r == "n/a") print "target: resident memory under 300 MB: not measured (no /usr/bin/time)";
    else printf "target: resident memory under 300 MB: %d MB, %s\n", r, (r < 300) ? "met" : "NOT met" }'
  echo "(deferred: the triangles first, then the shader once per covered pixel; llvmpipe shades"
  echo " 4x4 blocks, so forward wastes most lanes on small triangles, the more so in a squeezed half)"
  echo "(side-by-side squeezes each eye's full view into its half, OSG's default; with"
  echo " --split-eye-aspect each half is a view of its own, the model filling it: more pixels to shade)"
  echo "(load average: $(cut -d' ' -f1-3 /proc/loadavg); figures from a busy machine vary)"
else
  echo "(no hes-pipeline, hes-view or hes-gl-baseline in $build_dir: no viewer figures)"
fi

if [[ -x $build_dir/bin/sg_bench ]]; then
  echo
  echo "Smoothing micro benchmark (sg::smooth on the liver, crease angle pi and pi/2):"
  HES_BENCH_MESH=$stl "$build_dir/bin/sg_bench" --benchmark_counters_tabular=true
else
  echo "(no $build_dir/bin/sg_bench: build the sg_bench target for the smoothing figures)"
fi
