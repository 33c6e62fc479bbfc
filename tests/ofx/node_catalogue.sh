#!/usr/bin/env bash
# The bad-input catalogue of the nodes and the tracker (issue 27), on franck frames 1-12: the
# tracker's extreme frame sizes through `mien track` and the Track Landmarks node; the nodes'
# file parameters over their inputs; paths inside sidecars that lead to files the user did
# not name; a retime sidecar replaced while the host renders with it. Each case asserts the
# exit status, a fragment of the message and that no file outside fresh/ changed
# (tests/support/catalogue_checks.sh).
# Usage: node_catalogue.sh MIEN MIEN_RENDER PLUGIN_DIR
set -uo pipefail
mien=$(realpath "$1") render=$(realpath "$2") plugins=$(realpath "$3")
here=$(dirname "$(realpath "$0")")
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
work=$(mktemp -d "${TMPDIR:-/tmp}/mien-node-catalogue-XXXXXX")
cd "$work" || exit 1
source "$here/../support/catalogue_checks.sh"
catalogue_host "$render" "$plugins"
trap 'rm -rf "$work" "$bin"' EXIT
setup() { "$@" >setup.log 2>&1 || { echo "not ok - setup: $*: $(cat setup.log)"; exit 1; }; rm -f setup.log; }

mkdir -p shot odd fresh
for f in $(seq 1 12); do cp "$cache/footage/franck/franck.$(printf %04d "$f").exr" shot/; done
setup "$mien" track shot/franck.####.exr 1-12 -o t.landmarks.json
setup "$mien" fit --landmarks t.landmarks.json --model default --out t.fit.json --quiet
setup "$mien" retime --fit t.fit.json --alpha 2.0 --neutral-frame 1 --retime paper -o t.retime.json

# --- The tracker's frame sizes (item 7): refused naming the file, the frame and the sizes ----
for size in 16384x16 4096x16 16x4096 4096x64; do
  oiiotool --create "$size" 3 -d float -o "odd/s$size.0001.exr" || exit 1
done
expect "mien track on 16384x16" 1 "odd/s16384x16.0001.exr: frame 1: a 16384x16 frame is too small to track: the tracker takes frames whose shorter side is at least 32 px" \
  "$mien" track odd/s16384x16.####.exr 1 -o fresh/a.json
expect "mien track on 4096x16" 1 "a 4096x16 frame is too small to track" "$mien" track odd/s4096x16.####.exr 1 -o fresh/b.json
expect "mien track on 16x4096" 1 "a 16x4096 frame is too small to track" "$mien" track odd/s16x4096.####.exr 1 -o fresh/c.json
expect "mien track on 4096x64" 1 "a 4096x64 frame is too long to track: with a shorter side of 64 px (upsampled x8 to find faces) the tracker takes a longer side of at most 2048 px" \
  "$mien" track odd/s4096x64.####.exr 1 -o fresh/d.json
track_graph() {  # NAME PATTERN: Track Landmarks over frame 1, its button pressed
  cat >"$1" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1", "nodes": [
 {"name": "plate", "read": "$2"},
 {"name": "track", "plugin": "org.mien.TrackLandmarks", "inputs": {"Source": "plate"},
  "params": {"landmarks_file": "fresh/$1.landmarks.json", "whole_clip": false, "first_frame": 1, "last_frame": 1},
  "press": ["track"]},
 {"name": "out", "write": "fresh/$1.####.exr", "input": "track"}]}
JSON
}
track_graph thin.json odd/s16384x16.####.exr
expect "Track Landmarks node on 16384x16" 1 "node 'track' ... a 16384x16 frame is too small to track" host thin.json
track_graph long.json odd/s4096x64.####.exr
expect "Track Landmarks node on 4096x64" 1 "node 'track' ... a 4096x64 frame is too long to track" host long.json

# --- The nodes' file parameters over their inputs (item 2) ---------------------------------
press_graph() {  # NAME PLUGIN PARAMS_JSON BUTTON
  cat >"$1" <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-2", "nodes": [
 {"name": "plate", "read": "shot/franck.####.exr"},
 {"name": "node", "plugin": "$2", "inputs": {"Source": "plate"}, "params": $3, "press": ["$4"]},
 {"name": "out", "write": "fresh/$1.####.exr", "input": "node"}]}
JSON
}
press_graph fit_over_track.json org.mien.FitFace '{"landmarks_file": "t.landmarks.json", "fit_file": "./t.landmarks.json"}' fit
expect "Fit Face writing its fit over its track" 1 "node 'node' ... is the same file as the landmarks_file parameter's" host fit_over_track.json --press-only
press_graph retime_over_fit.json org.mien.RetimeDTW '{"fit_file": "t.fit.json", "retime_file": "t.fit.json", "alpha": 0.5}' retime
expect "Retime DTW writing its retime over its fit" 1 "node 'node' ... is the same file as the fit_file parameter's" host retime_over_fit.json --press-only
press_graph track_over_plate.json org.mien.TrackLandmarks '{"landmarks_file": "shot/franck.0001.exr", "whole_clip": false, "first_frame": 1, "last_frame": 2}' track
expect "Track Landmarks writing its track over a plate frame" 1 "node 'node' ... exists and is not a mien.landmarks file" host track_over_plate.json --press-only

# --- Paths inside sidecars (item 17): followed only to compare a checksum ------------------
# A sidecar's copy with one reference replaced: KIND FIELD PATH OUT.
with_reference() {
  python3 - "$@" <<'PY'
import json, sys
source, field, path, out = sys.argv[1:]
document = json.load(open(source))
document[field]["file"] = path
json.dump(document, open(out, "w"), indent=1)
PY
}
mkdir -p big && truncate -s 2G big/track.json  # sparse: no disk, but 2 GB to read
secret_crc=$(python3 -c 'import zlib; print("%08x" % (zlib.crc32(open("/etc/passwd", "rb").read()) & 0xffffffff))')
with_reference t.fit.json landmarks /etc/passwd fit_passwd.json
with_reference t.fit.json landmarks ../../../../../../../../etc/passwd fit_dotdot.json
with_reference t.fit.json landmarks /proc/self/environ fit_environ.json
with_reference t.fit.json landmarks "$work/big/track.json" fit_big.json
with_reference t.retime.json fit /etc/passwd retime_passwd.json
says_nothing_of_passwd() {  # NAME: the last output echoes neither /etc/passwd's bytes nor its CRC
  [[ $last_output != *root:* && $last_output != *"$secret_crc"* ]] || fail "$1" "it echoes /etc/passwd: $last_output"
}
expect "mien overlay: the fit's track is /etc/passwd" 1 "fit_passwd.json: landmarks.checksum: the track it was fitted to (/etc/passwd) has changed since; give it with --landmarks" \
  "$mien" overlay --fit fit_passwd.json shot/franck.####.exr 1 -o fresh/o.####.png
says_nothing_of_passwd "mien overlay: /etc/passwd"
expect "mien overlay: the fit's track is ../../etc/passwd" 1 "etc/passwd) has changed since; give it with --landmarks" \
  "$mien" overlay --fit fit_dotdot.json shot/franck.####.exr 1 -o fresh/o.####.png
says_nothing_of_passwd "mien overlay: ../../etc/passwd"
expect "mien overlay: the fit's track is /proc/self/environ" 1 "the track it was fitted to (/proc/self/environ) is not found" \
  "$mien" overlay --fit fit_environ.json shot/franck.####.exr 1 -o fresh/o.####.png
expect "mien overlay: the fit's track is a 2 GB file" 1 "big/track.json) has changed since" \
  "$mien" overlay --fit fit_big.json shot/franck.####.exr 1 -o fresh/o.####.png
expect "mien retime: the fit's track is /etc/passwd" 1 "fit_passwd.json: landmarks.checksum: stale: made from /etc/passwd with checksum ... and that file has changed since" \
  "$mien" retime --fit fit_passwd.json --alpha 2.0 --neutral-frame 1 -o fresh/r.json
says_nothing_of_passwd "mien retime: /etc/passwd"
expect "mien flow: the fit's track is /etc/passwd" 1 "fit_passwd.json: landmarks.checksum: stale: made from /etc/passwd" \
  "$mien" flow --fit fit_passwd.json --retime t.retime.json shot/franck.####.exr -o fresh/f.####.exr
says_nothing_of_passwd "mien flow: /etc/passwd"
mkdir -p fresh/flow
setup "$mien" flow --fit t.fit.json --retime t.retime.json shot/franck.####.exr -o fresh/flow/f.####.exr
expect "mien blend: the retime's fit is /etc/passwd" 1 "retime_passwd.json: fit.checksum: stale: made from /etc/passwd ... and that file has changed since" \
  "$mien" blend shot/franck.####.exr --retime retime_passwd.json --flow fresh/flow/f.####.exr -o fresh/e.####.exr
says_nothing_of_passwd "mien flow: /etc/passwd"
expect "mien track --refine-with: the fit's track is /etc/passwd" 1 "the track it was fitted to (/etc/passwd) has changed since" \
  "$mien" track shot/franck.####.exr 1-12 --refine-with fit_passwd.json -o fresh/refined.json
says_nothing_of_passwd "mien track --refine-with: /etc/passwd"

# --- A retime sidecar replaced while the host renders with it (item 4) -----------------------
# The render is paused once frame 2 is written, the sidecar replaced by another edit's, and
# the render resumed: a later frame fails naming the file, rather than rendering the new edit.
cp t.retime.json live.retime.json
setup "$mien" retime --fit t.fit.json --alpha 0.5 --neutral-frame 1 --retime paper -o other.retime.json
cat >replaced.json <<JSON
{"schema": "mien-render-graph", "version": 1, "frames": "1-12", "nodes": [
 {"name": "plate", "read": "shot/franck.####.exr"},
 {"name": "flow", "plugin": "org.mien.ExpressionFlow", "inputs": {"Source": "plate"},
  "params": {"fit_file": "t.fit.json", "retime_file": "fresh/live.retime.json"}},
 {"name": "out", "write": "fresh/replaced/f.####.exr", "input": "flow"}]}
JSON
mv live.retime.json fresh/
printf '#!/bin/bash\nhost "$@" & render=$!\nuntil [[ -e fresh/replaced/f.0002.exr ]] || ! kill -0 $render 2>/dev/null; do sleep 0.005; done\nkill -STOP $render 2>/dev/null\ncp other.retime.json fresh/live.tmp && mv fresh/live.tmp fresh/live.retime.json\nkill -CONT $render 2>/dev/null\nwait $render\n' >"$bin/replace_mid_render"
chmod +x "$bin/replace_mid_render"
expect "a retime sidecar replaced mid-render" 1 "node 'flow' ... fresh/live.retime.json: changed while the host rendered a sequence with it" \
  replace_mid_render replaced.json --threads 1
[[ ! -e fresh/replaced/f.0012.exr ]] || fail "a retime sidecar replaced mid-render" "the last frame was rendered from the new edit"

echo "$passed passed, $failures failed"
[[ $failures == 0 ]]
