#!/usr/bin/env bash
# Cost of rendering in tiles: the edit graph (Retime DTW -> Expression Flow -> Boundary Blend)
# over one frame, whole and in tiles of 64, 16, 4 and 1 px, each tile its own output image as
# tiling hosts hand them. Reports each run's process CPU time (all threads, getrusage), its
# ratio to the whole frame's in the same run, and the cost per tile and node beyond it; checks
# every tiling gives the whole frame's pixels (issue 27: the plan is per frame, so a tile
# should cost little beyond its pixels).
# Usage: host_tile_bench.sh MIEN_RENDER PLUGIN_DIR PLATE_PATTERN FIT RETIME FRAME [TILES...]
#   e.g. host_tile_bench.sh build/tools/mien-render/mien-render build/ofx-plugins \
#          ~/.cache/mien/footage/franck/franck.####.exr work/fit.json work/retime.json 2400
set -euo pipefail
render=$(realpath "$1") plugins=$(realpath "$2") plate=$3 fit=$(realpath "$4") retime=$(realpath "$5")
frame=$6
shift 6
tiles=("$@")
[ ${#tiles[@]} -gt 0 ] || tiles=(64x64 16x16 4x4 1x1)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/edit.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "$frame", "nodes": [
 {"name": "plate", "read": "$plate"},
 {"name": "retime", "plugin": "org.mien.RetimeDTW", "inputs": {"Source": "plate"},
  "params": {"fit_file": "$fit", "retime_file": "$retime"}},
 {"name": "flow", "plugin": "org.mien.ExpressionFlow", "inputs": {"Source": "retime"},
  "params": {"fit_file": "$fit", "retime_file": "$retime"}},
 {"name": "blend", "plugin": "org.mien.BoundaryBlend", "context": "general",
  "inputs": {"Source": "plate", "Retimed": "retime", "Flow": "flow"},
  "params": {"fit_file": "$fit", "retime_file": "$retime"}},
 {"name": "out", "write": "$work/out/e.####.exr", "input": "blend"}]}
JSON
# Process CPU seconds (user + system, all threads) of one run.
cpu_seconds() {
  python3 - "$@" <<'PY'
import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print("%.2f" % (r.ru_utime + r.ru_stime))
PY
}
size=$(oiiotool "${plate//####/$(printf %04d "$frame")}" --echo "{TOP.width} {TOP.height}" | tail -1)
run() { OFX_PLUGIN_PATH= cpu_seconds "$render" --plugin-path "$plugins" "$work/edit.json" --skip-press "$@"; }
run >/dev/null  # warms the page cache (model, plug-ins, frames) for every run alike
whole=$(run)
cp "$work/out/e.$(printf %04d "$frame").exr" "$work/whole.exr"
printf '%-8s %8s %8s %8s %14s\n' tiles count "CPU s" ratio "µs/tile/node"
printf '%-8s %8s %8s %8s %14s\n' whole 1 "$whole" 1.00x -
for tile in "${tiles[@]}"; do
  seconds=$(run --tile "$tile")
  oiiotool --diff "$work/whole.exr" "$work/out/e.$(printf %04d "$frame").exr" >/dev/null ||
    { echo "tiles $tile: not the whole frame's pixels" >&2; exit 1; }
  python3 - "$tile" "$size" "$seconds" "$whole" <<'PY'
import math, sys
tile, size, seconds, whole = sys.argv[1], sys.argv[2].split(), float(sys.argv[3]), float(sys.argv[4])
tw, th = map(int, tile.split("x"))
count = math.ceil(int(size[0]) / tw) * math.ceil(int(size[1]) / th)
per = (seconds - whole) / count / 3 * 1e6  # three tiled nodes
print("%-8s %8d %8.2f %7.2fx %14.0f" % (tile, count, seconds, seconds / whole, per))
PY
done
