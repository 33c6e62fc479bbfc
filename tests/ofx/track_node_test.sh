#!/usr/bin/env bash
# The Track Landmarks node through the headless host on non-square pixels: franck frames 1-6
# stretched to 480 x 288 with PixelAspectRatio 0.75 (as an anamorphic plate stores them). The
# node's track must equal `mien track`'s on the same files point for point (both square the
# frame before the detector, and state the points in the frame's own pixels), state the
# aspect, and take the host clip's frame rate; with the overlay off the node passes the plate
# through unchanged, aspect included.
# Usage: track_node_test.sh MIEN MIEN_RENDER PLUGIN_DIR
set -uo pipefail
mien=$1 render=$2 plugins=$3
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../shell_checks.sh"

mkdir -p "$scratch/shot"
for f in $(seq -f %04g 1 6); do
  step oiiotool "$cache/footage/franck/franck.$f.exr" --resize 480x288 --attrib PixelAspectRatio 0.75 \
    -o "$scratch/shot/a.$f.exr"
done
shot="$scratch/shot/a.####.exr"
step "$mien" track "$shot" 1-6 -o "$scratch/cli.landmarks.json"

graph() {  # graph FILE OVERLAY
  cat >"$1" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-6", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "$shot"},
  {"name": "track", "plugin": "org.mien.TrackLandmarks", "inputs": {"Source": "plate"},
   "params": {"landmarks_file": "$scratch/node.landmarks.json", "show_overlay": $2}, "press": ["track"]},
  {"name": "out", "write": "$scratch/out/o.####.exr", "input": "track"}
 ]}
JSON
}
graph "$scratch/track.graph.json" false
"$render" --plugin-path "$plugins" "$scratch/track.graph.json" >"$scratch/log" 2>&1 ||
  fail "track graph: $(cat "$scratch/log")"

# The same track but for who made it and the rate: the frames state none, the host says 25.
without_provenance() { grep -v -e '"source"' -e '"frame_rate"' "$1"; }
if ! diff <(without_provenance "$scratch/cli.landmarks.json") \
          <(without_provenance "$scratch/node.landmarks.json") >"$scratch/diff"; then
  fail "the node's track differs from mien track's: $(head -n 20 "$scratch/diff")"
fi
grep -q '"pixel_aspect": 0.75' "$scratch/node.landmarks.json" || fail "the node's track does not state the aspect 0.75"
grep -q '"frame_rate": 25' "$scratch/node.landmarks.json" || fail "the node's track does not state the host's 25 fps"
[ "$(grep -c '"frame":' "$scratch/node.landmarks.json")" = 6 ] || fail "the node's track does not hold frames 1-6"

for f in $(seq -f %04g 1 6); do
  idiff -q -fail 0 -failpercent 0 -warn 0 "$scratch/out/o.$f.exr" "$scratch/shot/a.$f.exr" >/dev/null 2>&1 ||
    fail "frame $f: with the overlay off the node's output is not the plate"
  oiiotool --info -v "$scratch/out/o.$f.exr" | grep -q 'PixelAspectRatio: 0.75' ||
    fail "frame $f: the output does not keep the plate's pixel aspect 0.75"
done

[ "$failures" = 0 ] && echo "track_node_test: all checks passed"
exit "$failures"
