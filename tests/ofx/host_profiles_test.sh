#!/usr/bin/env bash
# The overlay nodes as other hosts drive them (issue 26), on franck frames 101-110 with a
# track and a fit made by the command line:
#  - regions of definition stated in pixels at the render scale (MLT's melt at a preview
#    scale, `--emulate rod-in-pixels`): Track Landmarks and Fit Face draw exactly where they
#    draw in a host that follows the specification;
#  - a host that numbers the clip from 0: without a frame offset the nodes say which frame is
#    missing from which sidecar and which offset fits; with it they draw as on the files' own
#    numbers, pixel for pixel;
#  - a frame larger than the sidecar's (a 720 x 576 profile over the 360 x 288 plate): the
#    overlay is scaled with it; another aspect is refused naming both sizes;
#  - a host without temporal clip access (`--emulate no-temporal-access`): Retime DTW does not
#    load, and says why; the other four do;
#  - an instance per frame (`--emulate instance-per-frame`, melt): the same frames, overlays
#    and the filter-context edit alike;
#  - a host that lists byte and short depths only: no node loads, each says why;
#  - a suite missing: without the property, image effect or parameter suite the render fails
#    cleanly (exit 1, no signal) naming the missing feature; without the others the nodes
#    render the same frames.
# Usage: host_profiles_test.sh MIEN MIEN_RENDER PLUGIN_DIR
set -uo pipefail
mien=$1 render=$2 plugins=$3
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"

first=101 last=110
pad() { printf %04d "$1"; }
first_file=$(pad $first)  # the files' own numbering (franck.0101.exr)
mkdir -p "$scratch/plate" "$scratch/zero" "$scratch/big" "$scratch/wide"
for f in $(seq $first $last); do
  file=franck.$(pad $f).exr
  cp "$cache/footage/franck/$file" "$scratch/plate/"
  # The same frames numbered from 0, as melt numbers a clip.
  ln -s "$scratch/plate/$file" "$scratch/zero/franck.$(pad $((f - first))).exr"
  oiiotool "$scratch/plate/$file" --resize 720x576 -o "$scratch/big/$file" || fail "oiiotool resize"
  oiiotool "$scratch/plate/$file" --resize 720x288 -o "$scratch/wide/$file" || fail "oiiotool resize"
done
step "$mien" track "$scratch/plate/franck.####.exr" $first-$last -o "$scratch/lm.json"
step "$mien" fit --landmarks "$scratch/lm.json" --out "$scratch/fit.json" --quiet

# graph NAME PLATE FRAMES [OFFSET]: Track Landmarks and Fit Face over PLATE, written to NAME.
graph() {
  local name=$1 plate=$2 frames=$3 offset=${4:-0}
  cat >"$scratch/$name.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "$frames", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "$plate"},
  {"name": "track", "plugin": "org.mien.TrackLandmarks", "inputs": {"Source": "plate"},
   "params": {"landmarks_file": "$scratch/lm.json", "frame_offset": $offset}},
  {"name": "fit", "plugin": "org.mien.FitFace", "inputs": {"Source": "plate"},
   "params": {"landmarks_file": "$scratch/lm.json", "fit_file": "$scratch/fit.json", "frame_offset": $offset}},
  {"name": "track_out", "write": "$scratch/$name/track.####.exr", "input": "track"},
  {"name": "fit_out", "write": "$scratch/$name/fit.####.exr", "input": "fit"}]}
JSON
}
frames_equal() { # A B FRAMES...: NAME's overlay frames equal, frame by frame (B numbered as A + shift)
  local a=$1 b=$2 shift=$3 f
  for f in $(seq $first $last); do
    for node in track fit; do
      same_pixels "$scratch/$a/$node.$(pad $f).exr" "$scratch/$b/$node.$(pad $((f + shift))).exr" ||
        fail "$b: $node frame $((f + shift)) differs from $a's frame $f"
    done
  done
}

# 1. Regions in pixels at render scale 0.5: the overlays land where they land in spec hosts.
graph spec "$scratch/plate/franck.####.exr" $first-$last
step "$render" --plugin-path "$plugins" "$scratch/spec.json" --proxy 0.5
mv "$scratch/spec" "$scratch/spec_half"
graph pixels "$scratch/plate/franck.####.exr" $first-$last
step "$render" --plugin-path "$plugins" "$scratch/pixels.json" --proxy 0.5 --emulate rod-in-pixels
frames_equal spec_half pixels 0
# ... and drawn at all: the overlay differs from the plate.
oiiotool "$scratch/plate/franck.$first_file.exr" --resize 180x144 -o "$scratch/plate_half.exr"
same_pixels "$scratch/pixels/fit.$first_file.exr" "$scratch/plate_half.exr" && fail "Fit Face drew nothing at scale 0.5"

# 2. A clip numbered from 0.
graph spec "$scratch/plate/franck.####.exr" $first-$last
step "$render" --plugin-path "$plugins" "$scratch/spec.json"
graph zero "$scratch/zero/franck.####.exr" 0-$((last - first))
"$render" --plugin-path "$plugins" "$scratch/zero.json" >"$scratch/zero.log" 2>&1 || fail "frames from 0 failed: $(cat "$scratch/zero.log")"
grep -q "Frame 0 is not in the landmark file $scratch/lm.json (frames $first-$last): Source is shown as it is. The host numbers this clip from 0: set Frame offset to $first" \
  "$scratch/zero.log" || fail "Track Landmarks did not say which offset fits: $(head -c 600 "$scratch/zero.log")"
grep -q "Frame 0 is not in the fit file $scratch/fit.json (frames $first-$last)" "$scratch/zero.log" ||
  fail "Fit Face did not name the missing frame: $(head -c 600 "$scratch/zero.log")"
same_pixels "$scratch/zero/fit.0000.exr" "$scratch/plate/franck.$first_file.exr" || fail "frame 0 without an offset is not Source"
rm -rf "$scratch/zero_out"
graph zero "$scratch/zero/franck.####.exr" 0-$((last - first)) $first
step "$render" --plugin-path "$plugins" "$scratch/zero.json"
grep -q "not in the" "$scratch/log" && fail "with the offset a node still warns: $(cat "$scratch/log")"
frames_equal spec zero $((-first))

# 3. The plate at twice the size: the overlay scales with it; at another aspect, refused.
graph big "$scratch/big/franck.####.exr" $first-$last
step "$render" --plugin-path "$plugins" "$scratch/big.json" --frames $first
# The overlay's extent: where the drawn frame differs from the plate, twice the 360 one's.
extent() { oiiotool "$1" "$2" --absdiff --chsum --trim --echo "{TOP.x} {TOP.y} {TOP.width} {TOP.height}" 2>/dev/null | tail -n 1; }
read -r x1 y1 w1 h1 <<<"$(extent "$scratch/spec/fit.$first_file.exr" "$scratch/plate/franck.$first_file.exr")"
read -r x2 y2 w2 h2 <<<"$(extent "$scratch/big/fit.$first_file.exr" "$scratch/big/franck.$first_file.exr")"
echo "overlay extent: 360 x 288 plate ($x1, $y1) ${w1}x$h1; 720 x 576 plate ($x2, $y2) ${w2}x$h2"
for pair in "$x1 $x2" "$y1 $y2" "$w1 $w2" "$h1 $h2"; do
  read -r a b <<<"$pair"
  ((b >= 2 * a - 6 && b <= 2 * a + 6)) || fail "the overlay on the 720 x 576 plate is not the 360 one scaled by 2 ($pair)"
done
graph wide "$scratch/wide/franck.####.exr" $first-$last
if "$render" --plugin-path "$plugins" "$scratch/wide.json" --frames $first >"$scratch/wide.log" 2>&1; then
  fail "a 720 x 288 frame took a 360 x 288 fit"
fi
grep -q "made on 360 x 288 frames, but the host's frame is 720 x 288" "$scratch/wide.log" ||
  fail "the other aspect's refusal does not name both sizes: $(cat "$scratch/wide.log")"

# 4. No temporal clip access: Retime DTW refuses to load, saying why; the others load.
"$render" --plugin-path "$plugins" --list --emulate no-temporal-access >"$scratch/list" 2>&1
grep -q "needs temporal clip access" "$scratch/list" || fail "Retime DTW did not say why it is not loaded: $(cat "$scratch/list")"
for label in "Track Landmarks" "Fit Face" "Expression Flow" "Boundary Blend"; do
  grep -q "label: $label" "$scratch/list" || fail "$label is not described without temporal access"
done
grep -q "label: Retime DTW" "$scratch/list" && fail "Retime DTW is described though the host offers no temporal access"

# 5. An instance per frame: the overlays, the whole retimed edit (Retime DTW moving frames,
# Expression Flow, Boundary Blend) and the filter-context edit (an identity retime's, the one
# melt can run) as with one instance for the whole range; no fresh instance rewrites the
# retime file.
step "$mien" retime --fit "$scratch/fit.json" --alpha 2.0 --neutral-frame $first --band-seconds 0 -o "$scratch/id.retime.json"
moving=(--alpha 3.0 --reach-cm 0.2 --max-acceleration 25 --speed-cost 0)
step "$mien" retime --fit "$scratch/fit.json" "${moving[@]}" -o "$scratch/moving.retime.json"
grep -o '"source_position": *[0-9.]*' "$scratch/moving.retime.json" |
  awk -v f=$first '{ if ($2 + 0 != f + NR - 1) moved = 1 } END { exit !moved }' ||
  fail "the α 3.0 retime moves no frame: Retime DTW's part of the check proves nothing"
cp "$scratch/moving.retime.json" "$scratch/moving.before.json"
edit_graph() {  # NAME
  cat >"$scratch/$1.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "$first-$last", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "$scratch/plate/franck.####.exr"},
  {"name": "flow", "plugin": "org.mien.ExpressionFlow", "inputs": {"Source": "plate"},
   "params": {"fit_file": "$scratch/fit.json", "retime_file": "$scratch/id.retime.json"}},
  {"name": "blend", "plugin": "org.mien.BoundaryBlend", "context": "filter", "inputs": {"Source": "plate"},
   "params": {"fit_file": "$scratch/fit.json", "retime_file": "$scratch/id.retime.json"}},
  {"name": "retime", "plugin": "org.mien.RetimeDTW", "inputs": {"Source": "plate"},
   "params": {"fit_file": "$scratch/fit.json", "retime_file": "$scratch/moving.retime.json", "alpha": 3.0,
              "reach_cm": 0.2, "max_acceleration": 25, "speed_cost": 0}},
  {"name": "retimed_flow", "plugin": "org.mien.ExpressionFlow", "inputs": {"Source": "retime"},
   "params": {"fit_file": "$scratch/fit.json", "retime_file": "$scratch/moving.retime.json"}},
  {"name": "retimed_blend", "plugin": "org.mien.BoundaryBlend", "context": "general",
   "inputs": {"Source": "plate", "Retimed": "retime", "Flow": "retimed_flow"},
   "params": {"fit_file": "$scratch/fit.json", "retime_file": "$scratch/moving.retime.json"}},
  {"name": "flow_out", "write": "$scratch/$1/flow.####.exr", "input": "flow"},
  {"name": "blend_out", "write": "$scratch/$1/blend.####.exr", "input": "blend"},
  {"name": "retimed_out", "write": "$scratch/$1/retimed.####.exr", "input": "retimed_blend"}]}
JSON
}
edit_graph edit
step "$render" --plugin-path "$plugins" "$scratch/edit.json" --threads 2
graph per_frame "$scratch/plate/franck.####.exr" $first-$last
step "$render" --plugin-path "$plugins" "$scratch/per_frame.json" --emulate instance-per-frame
frames_equal spec per_frame 0
edit_graph edit_per_frame
step "$render" --plugin-path "$plugins" "$scratch/edit_per_frame.json" --emulate instance-per-frame
for f in $(seq $first $last); do
  for node in flow blend retimed; do
    same_pixels "$scratch/edit_per_frame/$node.$(pad $f).exr" "$scratch/edit/$node.$(pad $f).exr" ||
      fail "instance per frame: $node frame $f differs"
  done
done
cmp -s "$scratch/moving.retime.json" "$scratch/moving.before.json" || fail "a fresh Retime DTW instance rewrote the retime file"
changed=0
for f in $(seq $first $last); do
  same_pixels "$scratch/edit/blend.$(pad $f).exr" "$scratch/plate/franck.$(pad $f).exr" || changed=$((changed + 1))
done
((changed >= 5)) || fail "the filter-context edit changed only $changed of the 10 frames"

# 6. A host whose images are bytes and shorts: no node loads, and each says why.
"$render" --plugin-path "$plugins" --list --emulate depths=OfxBitDepthByte,OfxBitDepthShort >"$scratch/list" 2>&1
for label in "Track Landmarks" "Fit Face" "Retime DTW" "Expression Flow" "Boundary Blend"; do
  grep -q "label: $label" "$scratch/list" && fail "$label is described by a host without float images"
  grep -q "$label works on float images" "$scratch/list" || fail "$label did not say why it is not loaded: $(cat "$scratch/list")"
done

# 7. Suites missing. Without the property, image effect or parameter suite nothing can work:
# the render fails, exit 1 (no crash), naming the missing feature. Without the others the
# nodes render the same frames (messages and progress are then unseen).
for suite in OfxPropertySuite OfxImageEffectSuite OfxParameterSuite; do
  "$render" --plugin-path "$plugins" "$scratch/spec.json" --frames $first --emulate no-suite=$suite >"$scratch/suite.log" 2>&1
  status=$?
  ((status == 1)) || fail "without $suite the render exited $status: $(tail -c 400 "$scratch/suite.log")"
  grep -q "MissingHostFeature\|has no parameter suite" "$scratch/suite.log" ||
    fail "without $suite the error does not name the missing feature: $(tail -c 400 "$scratch/suite.log")"
done
for suite in OfxMessageSuite OfxMultiThreadSuite OfxMemorySuite OfxProgressSuite OfxTimeLineSuite; do
  graph "no_$suite" "$scratch/plate/franck.####.exr" $first-$last
  step "$render" --plugin-path "$plugins" "$scratch/no_$suite.json" --frames $first-$((first + 1)) --emulate no-suite=$suite
  edit_graph "edit_no_$suite"
  step "$render" --plugin-path "$plugins" "$scratch/edit_no_$suite.json" --frames $first-$((first + 1)) --emulate no-suite=$suite
  for f in $first $((first + 1)); do
    for node in track fit; do
      same_pixels "$scratch/no_$suite/$node.$(pad $f).exr" "$scratch/spec/$node.$(pad $f).exr" ||
        fail "without $suite: $node frame $f differs"
    done
    for node in flow blend; do
      same_pixels "$scratch/edit_no_$suite/$node.$(pad $f).exr" "$scratch/edit/$node.$(pad $f).exr" ||
        fail "without $suite: $node frame $f differs"
    done
  done
done

exit $((failures > 0))
