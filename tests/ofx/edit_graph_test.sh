#!/usr/bin/env bash
# The five nodes through the headless host, on franck frames 1-12:
#  - the demo graph's shape (Track Landmarks, Fit Face and Retime DTW pressed, then Expression
#    Flow and Boundary Blend rendered) gives the same edited frames as `mien edit`, value for
#    value, at 1 thread, at 4 and in tiles of 100 x 70 (each its own output image);
#  - `mien edit`'s one flow-and-blend pass gives the frames of `mien flow` then `mien blend`,
#    and with --keep-flow the flow frames `mien flow` writes;
#  - Retime DTW's output at t is Source at s(t), interpolated between frames;
#  - the overlay nodes render at render scale 0.5 (frames half the size), and in tiles as whole;
#  - Fit Face with Smoothing auto records its search in the fit file;
#  - a stale fit (its landmarks tracked again) and a fit used with another model are clear
#    errors naming the node, with exit status 1 and no output frame; the host does not crash;
#  - a node's button never writes over its inputs or a file of another kind;
#  - mien-render --list shows the five nodes.
# Usage: edit_graph_test.sh MIEN MIEN_RENDER PLUGIN_DIR
set -uo pipefail
mien=$1 render=$2 plugins=$3
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"

mkdir -p "$scratch/graph/source"
for f in $(seq 1 12); do cp "$cache/footage/franck/franck.$(printf %04d "$f").exr" "$scratch/graph/source/"; done
shot="$scratch/graph/source/franck.####.exr"

# The command line: the whole edit in one command.
# α 3 with a short flow reach, a quick acceleration and a free pace, so that in 12 frames the smooth
# retime takes positions between frames (asserted below) and the interpolation runs in both.
retime_flags=(--alpha 3.0 --reach-cm 0.2 --max-acceleration 25 --speed-cost 0)
step "$mien" edit "$shot" 1-12 "${retime_flags[@]}" -o "$scratch/cli/e.####.exr" --work "$scratch/cli_work" --threads 2 \
  --check
[[ -f "$scratch/cli_work/fastest.png" ]] || fail "mien edit wrote no sheet of the fastest frames"
# --check: the edited frames tracked and fitted, and the closed loop's plot.
[[ -f "$scratch/cli_work/check.png" ]] || fail "mien edit --check wrote no check.png"
grep -q '"frame": 12' "$scratch/cli_work/check.fit.json" || fail "mien edit --check did not fit the edited frames"
[[ -f "$scratch/cli_work/contact_sheet.png" ]] || fail "mien edit wrote no contact sheet"
# The flow and the blend in one pass, no flow files (#28 item 4): the frames the two stages
# give run one by one, and with --keep-flow (the same track, fitted again) `mien flow`'s files.
[[ ! -e "$scratch/cli_work/flow" ]] || fail "mien edit wrote flow frames without --keep-flow"
mkdir -p "$scratch/cli_stages/flow"
step "$mien" flow --fit "$scratch/cli_work/fit.json" --retime "$scratch/cli_work/retime.json" "$shot" 1-12 \
  -o "$scratch/cli_stages/flow/f.####.exr"
step "$mien" blend "$shot" 1-12 --retime "$scratch/cli_work/retime.json" --flow "$scratch/cli_stages/flow/f.####.exr" \
  -o "$scratch/cli_stages/e.####.exr"
step "$mien" edit "$shot" 1-12 "${retime_flags[@]}" --landmarks "$scratch/cli_work/landmarks.json" --keep-flow \
  -o "$scratch/cli_keep/e.####.exr" --work "$scratch/cli_keep_work"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/cli_stages/e.$f.exr" "$scratch/cli/e.$f.exr" ||
    fail "mien edit's frame $f differs from mien flow then mien blend's"
  same_pixels "$scratch/cli_keep/e.$f.exr" "$scratch/cli/e.$f.exr" || fail "mien edit --keep-flow's frame $f differs"
  same_pixels "$scratch/cli_keep_work/flow/flow.$f.exr" "$scratch/cli_stages/flow/f.$f.exr" ||
    fail "mien edit --keep-flow's flow frame $f differs from mien flow's"
done

# The same edit as a node graph (paths relative to the graph's working folder).
sed -e 's/"frames": "2376-2535"/"frames": "1-12"/' -e 's/"first_frame": 2376/"first_frame": 1/' \
  -e 's/"last_frame": 2535/"last_frame": 12/' -e 's/"alpha": 0.5/"alpha": 3.0, "reach_cm": 0.2, "max_acceleration": 25, "speed_cost": 0/' \
  "$(dirname "$0")/../../examples/franck_smile.graph.json" >"$scratch/graph/edit.graph.json"
grep -q '"last_frame": 12' "$scratch/graph/edit.graph.json" || fail "the demo graph's track range was not set to 1-12"
(cd "$scratch/graph" && "$render" --plugin-path "$plugins" edit.graph.json --threads 1) >"$scratch/log" 2>&1 ||
  fail "the edit graph failed: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/graph/edited/franck_edited.$f.exr" "$scratch/cli/e.$f.exr" ||
    fail "graph frame $f differs from mien edit's"
done
# The sidecars the nodes wrote hold what the command line's hold.
cmp -s <(grep -o '"source_position": *[0-9.]*' "$scratch/graph/franck.retime.json") \
  <(grep -o '"source_position": *[0-9.]*' "$scratch/cli_work/retime.json") || fail "the node's map differs from mien retime's"
grep -q '"source_position"' "$scratch/graph/franck.retime.json" || fail "the retime sidecar holds no source positions"
# The map keeps its limits: steps of 0.25 to 3 frames, changing by at most 1 per frame (the
# acceleration asked for, 25 /s at 25 fps), positions on quarter frames.
limits=$(grep -o '"source_position": *[0-9.]*' "$scratch/graph/franck.retime.json" | grep -o '[0-9.]*$' | awk '
  { s = $1 + 0; if (s * 4 != int(s * 4)) bad = bad " off-grid " s
    if (NR > 1) { step = s - last; if (step < 0.25 || step > 3) bad = bad " step " step
                  if (NR > 2 && (step - before > 1 || before - step > 1)) bad = bad " acceleration " step - before
                  before = step }
    last = s }
  END { print bad }')
[[ -z "$limits" ]] || fail "the map breaks its limits:$limits"

# Four threads give the frames one thread gave.
mv "$scratch/graph/edited" "$scratch/graph/edited_1"
(cd "$scratch/graph" && "$render" --plugin-path "$plugins" edit.graph.json --threads 4) >"$scratch/log" 2>&1 ||
  fail "the edit graph at 4 threads failed: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/graph/edited/franck_edited.$f.exr" "$scratch/graph/edited_1/franck_edited.$f.exr" ||
    fail "frame $f at 4 threads differs from 1 thread"
done

# In tiles of 100 x 70, each its own output image as tiling hosts hand them (all five nodes
# say they support tiles): the frames one window gave.
mv "$scratch/graph/edited" "$scratch/graph/edited_4"
(cd "$scratch/graph" && "$render" --plugin-path "$plugins" edit.graph.json --threads 2 --skip-press --tile 100x70) \
  >"$scratch/log" 2>&1 || fail "the edit graph in tiles failed: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/graph/edited/franck_edited.$f.exr" "$scratch/graph/edited_1/franck_edited.$f.exr" ||
    fail "frame $f in tiles differs from the whole frame"
done

# Retime DTW alone: frame t is Source at s(t); between two frames, neither of them (both
# interpolated, which the edit graph above compared with mien blend's pixel for pixel).
cat >"$scratch/graph/retime.graph.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "source/franck.####.exr"},
  {"name": "retime", "plugin": "org.mien.RetimeDTW", "inputs": {"Source": "plate"},
   "params": {"fit_file": "franck.fit.json", "retime_file": "franck.retime.json", "alpha": 3.0, "reach_cm": 0.2,
              "max_acceleration": 25, "speed_cost": 0}},
  {"name": "out", "write": "retimed/r.####.exr", "input": "retime"}
 ]}
JSON
(cd "$scratch/graph" && "$render" --plugin-path "$plugins" retime.graph.json) >"$scratch/log" 2>&1 ||
  fail "the retime graph failed: $(cat "$scratch/log")"
moved=0 between=0
while read -r t s; do
  j=${s%.*}
  [[ "$s" == "$t" ]] || moved=$((moved + 1))
  if [[ "$s" == "$j" ]]; then
    same_pixels "$scratch/graph/retimed/r.$(printf %04d "$t").exr" "$scratch/graph/source/franck.$(printf %04d "$j").exr" ||
      fail "Retime DTW frame $t is not source frame $j"
  else
    between=$((between + 1))
    for k in "$j" $((j + 1)); do
      same_pixels "$scratch/graph/retimed/r.$(printf %04d "$t").exr" "$scratch/graph/source/franck.$(printf %04d "$k").exr" &&
        fail "Retime DTW frame $t at source position $s is source frame $k as it is, not interpolated"
    done
  fi
done < <(awk '/"frame":/ { gsub(/[^0-9]/, "", $2); t = $2 }
              /"source_position":/ { gsub(/[^0-9.]/, "", $2); sub(/\.0$/, "", $2); print t, $2 }' \
  "$scratch/graph/franck.retime.json")
((moved > 0)) || fail "the α 3.0 retime moved no frame: the check above proved nothing"
((between > 0)) || fail "the α 3.0 retime has no position between frames: the interpolation went untested"

# The overlay nodes at render scale 0.5: half-size frames that differ from the plate (drawn).
cat >"$scratch/graph/overlay.graph.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "source/franck.####.exr"},
  {"name": "track", "plugin": "org.mien.TrackLandmarks", "inputs": {"Source": "plate"},
   "params": {"landmarks_file": "franck.landmarks.json"}},
  {"name": "fit", "plugin": "org.mien.FitFace", "inputs": {"Source": "track"},
   "params": {"landmarks_file": "franck.landmarks.json", "fit_file": "franck.fit.json"}},
  {"name": "out", "write": "overlay/o.####.exr", "input": "fit"}
 ]}
JSON
(cd "$scratch/graph" && "$render" --plugin-path "$plugins" overlay.graph.json --proxy 0.5 --frames 3-4) >"$scratch/log" 2>&1 ||
  fail "the overlay graph at proxy 0.5 failed: $(cat "$scratch/log")"
[[ "$(oiiotool --info "$scratch/graph/overlay/o.0003.exr" 2>/dev/null)" == *" 180 x  144"* ]] ||
  fail "the proxy overlay is not 180x144: $(oiiotool --info "$scratch/graph/overlay/o.0003.exr" 2>&1)"
oiiotool "$scratch/graph/source/franck.0003.exr" --resize 180x144 -o "$scratch/half_plate.exr"
same_pixels "$scratch/graph/overlay/o.0003.exr" "$scratch/half_plate.exr" && fail "the overlay drew nothing"
# The overlays at full size, whole and in tiles: the same pixels.
for how in whole tiled; do
  sed "s|overlay/o|overlay_$how/o|" "$scratch/graph/overlay.graph.json" >"$scratch/graph/overlay_$how.graph.json"
  tiles=(); [ "$how" = tiled ] && tiles=(--tile 100x70)
  (cd "$scratch/graph" && "$render" --plugin-path "$plugins" "overlay_$how.graph.json" --frames 3-4 "${tiles[@]}") \
    >"$scratch/log" 2>&1 || fail "the overlay graph ($how) failed: $(cat "$scratch/log")"
done
for f in 0003 0004; do
  same_pixels "$scratch/graph/overlay_tiled/o.$f.exr" "$scratch/graph/overlay_whole/o.$f.exr" ||
    fail "overlay frame $f in tiles differs from the whole frame"
done

# Fit Face with Smoothing auto: the search runs in the node, its choice is in the fit file.
cat >"$scratch/graph/auto.graph.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "source/franck.####.exr"},
  {"name": "fit", "plugin": "org.mien.FitFace", "inputs": {"Source": "plate"},
   "params": {"landmarks_file": "franck.landmarks.json", "fit_file": "auto.fit.json", "smoothing": "auto"},
   "press": ["fit"]},
  {"name": "out", "write": "auto/a.####.exr", "input": "fit"}
 ]}
JSON
(cd "$scratch/graph" && "$render" --plugin-path "$plugins" auto.graph.json --frames 1-1) >"$scratch/log" 2>&1 ||
  fail "the auto-smoothing graph failed: $(cat "$scratch/log")"
grep -q '"mode": *"auto"' "$scratch/graph/auto.fit.json" 2>/dev/null ||
  fail "Fit Face with smoothing auto wrote no search record: $(head -c 600 "$scratch/graph/auto.fit.json" 2>&1)"

# Stale: the landmarks tracked again (other bytes) after the fit. The render fails naming
# the node and the file; nothing is written.
printf ' ' >>"$scratch/graph/franck.landmarks.json"
sed 's|"write": "edited/|"write": "stale_out/|' "$scratch/graph/edit.graph.json" |
  sed 's/"press": \["[a-z]*"\]/"press": []/' >"$scratch/graph/stale.graph.json"
grep -q '"press": \["' "$scratch/graph/stale.graph.json" && fail "the stale graph still presses an analysis"
if (cd "$scratch/graph" && "$render" --plugin-path "$plugins" stale.graph.json) >"$scratch/log" 2>&1; then
  fail "a stale fit was used"
else
  grep -q "stale" "$scratch/log" && grep -q "franck.landmarks.json" "$scratch/log" && grep -q "node '" "$scratch/log" ||
    fail "the stale error names neither the node nor the file: $(cat "$scratch/log")"
  [[ -z "$(ls -A "$scratch/graph/stale_out" 2>/dev/null)" ]] || fail "frames written from a stale fit"
fi
truncate -s -1 "$scratch/graph/franck.landmarks.json"

# Another model's fit: the flow node refuses it by name.
cat >"$scratch/graph/model.graph.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "source/franck.####.exr"},
  {"name": "flow", "plugin": "org.mien.ExpressionFlow", "inputs": {"Source": "plate"},
   "params": {"fit_file": "franck.fit.json", "retime_file": "franck.retime.json", "model_file": "additive"}},
  {"name": "out", "write": "model_out/f.####.exr", "input": "flow"}
 ]}
JSON
if (cd "$scratch/graph" && "$render" --plugin-path "$plugins" model.graph.json --frames 5) >"$scratch/log" 2>&1; then
  fail "a fit was used with another model"
else
  grep -q "made with model" "$scratch/log" && grep -q "node 'flow'" "$scratch/log" ||
    fail "the model mismatch is not named: $(cat "$scratch/log")"
  [[ -z "$(ls -A "$scratch/graph/model_out" 2>/dev/null)" ]] || fail "frames written with another model's fit"
fi

# A button never writes over its node's inputs or over a file of another kind (#27, item 2):
# Fit Face's fit file set to its landmark file (spelt ./), Retime DTW's retime file set to its
# fit file, Track Landmarks' landmark file set to a plate frame. Each press fails naming both
# parameters (or the kind), exit 1, and every file stays byte for byte; a fit file in a folder
# that does not exist is refused as such, not as an input.
press_graph() {  # NAME PLUGIN PARAMS_JSON BUTTON
  cat >"$scratch/graph/$1.graph.json" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-2", "frame_rate": 25,
 "nodes": [
  {"name": "plate", "read": "source/franck.####.exr"},
  {"name": "node", "plugin": "$2", "inputs": {"Source": "plate"}, "params": $3, "press": ["$4"]},
  {"name": "out", "write": "press_out/p.####.exr", "input": "node"}
 ]}
JSON
}
press_graph fit_over_track org.mien.FitFace '{"landmarks_file": "franck.landmarks.json", "fit_file": "./franck.landmarks.json"}' fit
press_graph retime_over_fit org.mien.RetimeDTW '{"fit_file": "franck.fit.json", "retime_file": "franck.fit.json", "alpha": 0.5}' retime
press_graph fit_into_no_folder org.mien.FitFace '{"landmarks_file": "franck.landmarks.json", "fit_file": "no/such/f.json"}' fit
press_graph track_over_plate org.mien.TrackLandmarks '{"landmarks_file": "source/franck.0001.exr", "whole_clip": false, "first_frame": 1, "last_frame": 2}' track
snapshot_inputs() { cksum "$scratch"/graph/franck.*.json "$scratch"/graph/source/franck.000[12].exr; }
before=$(snapshot_inputs)
for case in "fit_over_track:is the same file as the landmarks_file parameter's" \
            "retime_over_fit:is the same file as the fit_file parameter's" \
            "fit_into_no_folder:the folder 'no/such' does not exist" \
            "track_over_plate:exists and is not a mien.landmarks file"; do
  name=${case%%:*} message=${case#*:}
  if (cd "$scratch/graph" && "$render" --plugin-path "$plugins" "$name.graph.json" --press-only) >"$scratch/log" 2>&1; then
    fail "$name: the press was not refused"
  else
    grep -qF "$message" "$scratch/log" && grep -q "node 'node'" "$scratch/log" ||
      fail "$name: the refusal does not say '$message': $(cat "$scratch/log")"
  fi
done
[[ "$(snapshot_inputs)" == "$before" ]] || fail "a refused press changed a file"

# The five nodes are listed.
"$render" --list --plugin-path "$plugins" >"$scratch/list" 2>&1 || fail "--list failed: $(cat "$scratch/list")"
for id in org.mien.TrackLandmarks org.mien.FitFace org.mien.RetimeDTW org.mien.ExpressionFlow org.mien.BoundaryBlend; do
  grep -q "$id" "$scratch/list" || fail "--list does not show $id"
done

if ((failures)); then echo "$failures failed"; exit 1; fi
echo "edit graph: all checks passed"
