#!/usr/bin/env bash
# The nodes through the headless host on non-square pixels: franck frames 1-6 stretched to
# 480 x 288 with PixelAspectRatio 0.75 (as an anamorphic plate stores them).
#  - The Track Landmarks node's track equals `mien track`'s on the same files point for point
#    (both square the frame before the detector and state the points in the frame's own
#    pixels), states the aspect and takes the host clip's frame rate; with the overlay off the
#    node passes the plate through unchanged, aspect included.
#  - The demo graph (all five nodes) gives `mien edit`'s frames value for value, with the
#    plate's aspect, and the edit changed them.
# Usage: anamorphic_nodes_test.sh MIEN MIEN_RENDER PLUGIN_DIR
set -uo pipefail
mien=$1 render=$2 plugins=$3
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"

mkdir -p "$scratch/shot"
for f in $(seq -f %04g 1 6); do
  step oiiotool "$cache/footage/franck/franck.$f.exr" --resize 480x288 --attrib PixelAspectRatio 0.75 \
    -o "$scratch/shot/franck.$f.exr"
done
shot="$scratch/shot/franck.####.exr"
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
  same_pixels "$scratch/out/o.$f.exr" "$scratch/shot/franck.$f.exr" ||
    fail "frame $f: with the overlay off the node's output is not the plate"
  oiiotool --info -v "$scratch/out/o.$f.exr" | grep -q 'PixelAspectRatio: 0.75' ||
    fail "frame $f: the output does not keep the plate's pixel aspect 0.75"
done

# The whole edit: the demo graph on the plate against mien edit (paths relative to the plate's
# folder, as the demo graph's are to its own).
step "$mien" edit "$shot" 1-6 --alpha 2.0 -o "$scratch/cli/e.####.exr" --work "$scratch/cli_work" --threads 2
sed -e 's/"frames": "2376-2535"/"frames": "1-6"/' -e 's/"first_frame": 2376/"first_frame": 1/' \
  -e 's/"last_frame": 2535/"last_frame": 6/' -e 's/"alpha": 0.5/"alpha": 2.0/' \
  -e 's|source/franck|shot/franck|' "$(dirname "$0")/../../examples/franck_smile.graph.json" >"$scratch/edit.graph.json"
(cd "$scratch" && "$render" --plugin-path "$plugins" edit.graph.json --threads 2) >"$scratch/log" 2>&1 ||
  fail "the edit graph failed: $(cat "$scratch/log")"
changed=0
for f in $(seq -f %04g 1 6); do
  same_pixels "$scratch/edited/franck_edited.$f.exr" "$scratch/cli/e.$f.exr" ||
    fail "edited frame $f differs from mien edit's"
  same_pixels "$scratch/edited/franck_edited.$f.exr" "$scratch/shot/franck.$f.exr" || changed=$((changed + 1))
  oiiotool --info -v "$scratch/edited/franck_edited.$f.exr" | grep -q 'PixelAspectRatio: 0.75' ||
    fail "edited frame $f does not keep the plate's pixel aspect 0.75"
done
((changed > 0)) || fail "the α 2.0 edit changed no frame: the comparison above proved nothing"

[ "$failures" = 0 ] && echo "anamorphic_nodes_test: all checks passed"
exit "$failures"
