#!/usr/bin/env bash
# The Expression Flow and Boundary Blend nodes through the headless host, on franck frames
# 1-12, against the command line: the node graph's frames equal `mien flow`'s and `mien
# blend`'s value for value; Boundary Blend without a Flow input draws that flow itself, and
# in the filter context (Source alone, as melt gives it) renders an identity retime's edit
# value for value and a moved frame from frame t with a warning; a missing sidecar is a clear
# error naming the node and the frame.
# Usage: pixel_nodes_test.sh MIEN MIEN_RENDER PLUGIN_DIR
set -uo pipefail
mien=$1 render=$2 plugins=$3
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"

mkdir -p "$scratch/shot" "$scratch/retimed" "$scratch/cli_flow" "$scratch/cli_out"
for f in $(seq 1 12); do cp "$cache/footage/franck/franck.$(printf %04d "$f").exr" "$scratch/shot/"; done
shot="$scratch/shot/franck.####.exr"
step "$mien" track "$shot" 1-12 -o "$scratch/t.landmarks.json"
step "$mien" fit --landmarks "$scratch/t.landmarks.json" --model default --out "$scratch/t.fit.json" --quiet
# The paper's whole-frame DTW, so that a Read of copied frames can stand for Retime DTW's output
# (edit_graph_test.sh runs the smooth retime's positions between frames through the nodes).
step "$mien" retime --fit "$scratch/t.fit.json" --alpha 2.0 --neutral-frame 1 --retime paper -o "$scratch/t.retime.json"
step "$mien" flow --fit "$scratch/t.fit.json" --retime "$scratch/t.retime.json" "$shot" -o "$scratch/cli_flow/f.####.exr"
step "$mien" blend "$shot" --retime "$scratch/t.retime.json" --flow "$scratch/cli_flow/f.####.exr" -o "$scratch/cli_out/e.####.exr"
# Retime DTW's output for the blend graph: frame t holds source frame map(t).
awk '/"frame":/ { gsub(/[^0-9]/, "", $2); t = $2 } /"source_position":/ { sub(/\.0,?$/, "", $2); gsub(/[^0-9]/, "", $2); print t, $2 }' \
  "$scratch/t.retime.json" |
  while read -r t j; do
    cp "$scratch/shot/franck.$(printf %04d "$j").exr" "$scratch/retimed/franck.$(printf %04d "$t").exr"
  done

cat >"$scratch/flow.graph.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "$shot"},
  {"name": "flow", "plugin": "org.mien.ExpressionFlow", "inputs": {"Source": "plate"},
   "params": {"fit_file": "$scratch/t.fit.json", "retime_file": "$scratch/t.retime.json"}},
  {"name": "out", "write": "$scratch/node_flow/f.####.exr", "input": "flow"}
 ]}
JSON
cat >"$scratch/blend.graph.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "$shot"},
  {"name": "retimed", "read": "$scratch/retimed/franck.####.exr"},
  {"name": "flow", "read": "$scratch/cli_flow/f.####.exr"},
  {"name": "blend", "plugin": "org.mien.BoundaryBlend", "context": "general",
   "inputs": {"Source": "plate", "Retimed": "retimed", "Flow": "flow"},
   "params": {"fit_file": "$scratch/t.fit.json", "retime_file": "$scratch/t.retime.json"}},
  {"name": "out", "write": "$scratch/node_out/e.####.exr", "input": "blend", "pixel_type": "half"}
 ]}
JSON
"$render" --plugin-path "$plugins" "$scratch/flow.graph.json" --threads 2 >"$scratch/log" 2>&1 || fail "flow graph: $(cat "$scratch/log")"
"$render" --plugin-path "$plugins" "$scratch/blend.graph.json" --threads 2 >"$scratch/log" 2>&1 || fail "blend graph: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/node_flow/f.$f.exr" "$scratch/cli_flow/f.$f.exr" || fail "Expression Flow node frame $f differs from mien flow"
  same_pixels "$scratch/node_out/e.$f.exr" "$scratch/cli_out/e.$f.exr" || fail "Boundary Blend node frame $f differs from mien blend"
done

# A version 1 retime sidecar (whole source_frame numbers, as the previous release wrote) reads
# as the same map and renders the same frames through mien flow and mien blend.
mkdir -p "$scratch/v1_flow" "$scratch/v1_out"
sed -e 's/"version": 2/"version": 1/' -e 's/"source_position": \([0-9]*\)\.0/"source_frame": \1/' \
  "$scratch/t.retime.json" >"$scratch/v1.retime.json"
grep -q '"source_frame"' "$scratch/v1.retime.json" && ! grep -q source_position "$scratch/v1.retime.json" ||
  fail "the version 1 copy of the retime sidecar was not made"
step "$mien" flow --fit "$scratch/t.fit.json" --retime "$scratch/v1.retime.json" "$shot" -o "$scratch/v1_flow/f.####.exr"
step "$mien" blend "$shot" --retime "$scratch/v1.retime.json" --flow "$scratch/v1_flow/f.####.exr" -o "$scratch/v1_out/e.####.exr"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/v1_out/e.$f.exr" "$scratch/cli_out/e.$f.exr" || fail "frame $f from the version 1 sidecar differs"
done

# Rendered in tiles of 100 x 70 (not dividing the 360 x 288 frame), each tile its own output
# image as tiling hosts hand them (both nodes say they support tiles): the same frames.
for g in flow blend; do
  sed -e 's|/node_flow/|/tiled_flow/|' -e 's|/node_out/|/tiled_out/|' "$scratch/$g.graph.json" >"$scratch/$g.tiled.graph.json"
  "$render" --plugin-path "$plugins" "$scratch/$g.tiled.graph.json" --threads 2 --tile 100x70 >"$scratch/log" 2>&1 ||
    fail "$g graph in tiles: $(cat "$scratch/log")"
done
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/tiled_flow/f.$f.exr" "$scratch/node_flow/f.$f.exr" || fail "Expression Flow node frame $f differs in tiles"
  same_pixels "$scratch/tiled_out/e.$f.exr" "$scratch/node_out/e.$f.exr" || fail "Boundary Blend node frame $f differs in tiles"
done

# At render scale 0.5 the flow node's frames are half the size and so are the displacements.
"$render" --plugin-path "$plugins" "$scratch/flow.graph.json" --proxy 0.5 --frames 6 >"$scratch/log" 2>&1 ||
  fail "flow graph at proxy 0.5: $(cat "$scratch/log")"
oiiotool "$scratch/cli_flow/f.0006.exr" --resize 180x144 --mulc 0.5,0.5,1,1 -o "$scratch/half_cli.exr"
# The full-size flow box-filtered to half size and halved, against the flow drawn at half
# size. Where the box filter's four pixels all lie inside the face (its matte is 1), they
# must agree within 0.1 px on all but 0.1 % of those pixels. On the silhouette a box filter
# mixes the face's flow with the zero outside while the half-size drawing covers the pixel
# by its own sub-samples, so there the two differ by design: over the whole frame, within
# 0.35 px on all but 1 % (measured with the ICT-identity default model: 1.1 % of the pixels
# over 0.1 px, 0.36 % over 0.35 px, all on the silhouette).
oiiotool "$scratch/half_cli.exr" --ch A --subc 0.9999 --mulc 10000 --clamp:min=0:max=1 --ch 0,0,0,0 -o "$scratch/inside.exr"
oiiotool "$scratch/node_flow/f.0006.exr" "$scratch/inside.exr" --mul -o "$scratch/node_inside.exr"
oiiotool "$scratch/half_cli.exr" "$scratch/inside.exr" --mul -o "$scratch/half_inside.exr"
idiff -q -fail 0.1 -failpercent 0.1 -warn 0.1 -warnpercent 0.1 "$scratch/node_inside.exr" "$scratch/half_inside.exr" \
  >"$scratch/log" 2>&1 ||
  fail "inside the face, the flow at proxy 0.5 disagrees with the full-size flow halved: $(cat "$scratch/log")"
idiff -q -fail 0.35 -failpercent 1 -warn 0.35 -warnpercent 1 "$scratch/node_flow/f.0006.exr" "$scratch/half_cli.exr" \
  >"$scratch/log" 2>&1 ||
  fail "the flow at proxy 0.5 disagrees with the full-size flow halved: $(cat "$scratch/log")"

# mien blend into a pattern another run is writing (its lock held, here by flock(1)): refused
# once the inputs are checked, naming the pattern; the frames there stay as they are.
before=$(sha256sum "$scratch"/cli_out/e.*.exr)
if flock "$scratch/cli_out/.e.####.exr.mien-lock" "$mien" blend "$shot" --retime "$scratch/t.retime.json" \
  --flow "$scratch/cli_flow/f.####.exr" -o "$scratch/cli_out/e.####.exr" >"$scratch/log" 2>&1; then
  fail "mien blend wrote into a pattern another run holds"
else
  grep -q "cli_out/e.####.exr: is in use by another run" "$scratch/log" || fail "the refusal does not name the pattern: $(cat "$scratch/log")"
fi
[[ "$(sha256sum "$scratch"/cli_out/e.*.exr)" == "$before" ]] || fail "a refused mien blend changed the frames"

# Boundary Blend without a Flow input draws the flow itself: the same frames as with it.
sed -e 's|, "Flow": "flow"||' -e 's|/node_out/|/drawn_out/|' "$scratch/blend.graph.json" >"$scratch/drawn.graph.json"
grep -q '"Flow"' "$scratch/drawn.graph.json" && fail "the drawn-flow graph still connects Flow"
"$render" --plugin-path "$plugins" "$scratch/drawn.graph.json" --threads 2 --tile 100x70 >"$scratch/log" 2>&1 ||
  fail "blend graph without Flow: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/drawn_out/e.$f.exr" "$scratch/cli_out/e.$f.exr" || fail "Boundary Blend drawing its flow: frame $f differs from mien blend"
done

# The filter context (Source alone): an identity retime's edit (band 0), value for value as
# the command line makes it, and an edit (the frames differ from the plate).
mkdir -p "$scratch/id_flow" "$scratch/id_out"
step "$mien" retime --fit "$scratch/t.fit.json" --alpha 2.0 --neutral-frame 1 --band-seconds 0 -o "$scratch/id.retime.json"
step "$mien" flow --fit "$scratch/t.fit.json" --retime "$scratch/id.retime.json" "$shot" -o "$scratch/id_flow/f.####.exr"
step "$mien" blend "$shot" --retime "$scratch/id.retime.json" --flow "$scratch/id_flow/f.####.exr" -o "$scratch/id_out/e.####.exr"
filter_graph() {  # RETIME OUT
  cat <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "$shot"},
  {"name": "blend", "plugin": "org.mien.BoundaryBlend", "context": "filter", "inputs": {"Source": "plate"},
   "params": {"fit_file": "$scratch/t.fit.json", "retime_file": "$1"}},
  {"name": "out", "write": "$2/e.####.exr", "input": "blend", "pixel_type": "half"}
 ]}
JSON
}
filter_graph "$scratch/id.retime.json" "$scratch/filter_id" >"$scratch/filter_id.graph.json"
"$render" --plugin-path "$plugins" "$scratch/filter_id.graph.json" --threads 2 >"$scratch/log" 2>&1 ||
  fail "the filter-context blend: $(cat "$scratch/log")"
grep -q "draws it from" "$scratch/log" && fail "an identity retime was warned about: $(cat "$scratch/log")"
edited=0
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/filter_id/e.$f.exr" "$scratch/id_out/e.$f.exr" || fail "filter context, identity retime: frame $f differs from mien blend"
  same_pixels "$scratch/filter_id/e.$f.exr" "$scratch/shot/franck.$f.exr" || edited=$((edited + 1))
done
((edited >= 8)) || fail "the filter-context edit changed only $edited of 12 frames"

# The filter context with the paper's DTW: frames it keeps in place are mien blend's; a moved
# frame is rendered from frame t (the flow alone) with a warning naming it and the remedy.
filter_graph "$scratch/t.retime.json" "$scratch/filter_dtw" >"$scratch/filter_dtw.graph.json"
"$render" --plugin-path "$plugins" "$scratch/filter_dtw.graph.json" --threads 2 >"$scratch/log" 2>&1 ||
  fail "the filter-context blend over the DTW retime: $(cat "$scratch/log")"
moved=0
while read -r t j; do
  f=$(printf %04d "$t")
  if [[ "$t" == "$j" ]]; then
    same_pixels "$scratch/filter_dtw/e.$f.exr" "$scratch/cli_out/e.$f.exr" || fail "filter context: frame $t, kept in place, differs from mien blend"
  else
    moved=$((moved + 1))
    grep -q "Frame $t: .*draws it from source position $j.*band of 0" "$scratch/log" ||
      fail "filter context: moved frame $t ($j) rendered without the warning: $(cat "$scratch/log")"
    same_pixels "$scratch/filter_dtw/e.$f.exr" "$scratch/shot/franck.$f.exr" && fail "filter context: moved frame $t is the plate as it is"
  fi
done < <(awk '/"frame":/ { gsub(/[^0-9]/, "", $2); t = $2 } /"source_position":/ { sub(/\.0,?$/, "", $2); gsub(/[^0-9]/, "", $2); print t, $2 }' \
  "$scratch/t.retime.json")
((moved > 0)) || fail "the DTW retime moved no frame: the warning went untested"

# A Flow input without Retimed over a moved frame moves the wrong face: refused, naming both.
sed -e 's|"Retimed": "retimed", ||' -e 's|/node_out/|/flow_only_out/|' "$scratch/blend.graph.json" >"$scratch/flow_only.graph.json"
if "$render" --plugin-path "$plugins" "$scratch/flow_only.graph.json" >"$scratch/log" 2>&1; then
  fail "a Flow input without Retimed over a moved frame was used"
else
  grep -q "Retimed is not connected" "$scratch/log" || fail "the refusal does not say why: $(cat "$scratch/log")"
fi

# A missing sidecar: an error naming the node and the frame, no output frame.
sed 's/t\.fit\.json/missing.fit.json/; s|node_flow|missing_out|' "$scratch/flow.graph.json" >"$scratch/missing.graph.json"
if "$render" --plugin-path "$plugins" "$scratch/missing.graph.json" >"$scratch/log" 2>&1; then
  fail "a missing fit sidecar was accepted"
else
  grep -q "node 'flow'" "$scratch/log" && grep -q "missing.fit.json" "$scratch/log" ||
    fail "the error names neither the node nor the file: $(cat "$scratch/log")"
  [[ -z "$(ls -A "$scratch/missing_out" 2>/dev/null)" ]] || fail "frames written despite the error"
fi

if ((failures)); then echo "$failures failed"; exit 1; fi
echo "pixel nodes: all checks passed"
