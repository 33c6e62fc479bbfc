#!/usr/bin/env bash
# The shot's frame rate through the command line (issue 15): `mien seq convert` writes the
# stream's rate into each EXR (framesPerSecond 50/1, 30000/1001), and a 50 fps copy of franck
# 2376-2415 (the same frames, the header saying 50) carries it through track and fit into the
# retime, which runs with twice the 25 fps frame limits. Copies that state no rate get
# today's limits with a warning naming the assumption; --fps overrides; a rate that changes
# inside the range and a negative frame_rate in a sidecar are refused naming the frame, or the
# file and the field.
# Usage: frame_rate_cli_test.sh MIEN_BINARY
set -uo pipefail
mien=$1
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"
run() { "$mien" "$@" >"$scratch/log" 2>"$scratch/err"; }
must() { run "$@" || { echo "FAIL: mien $*: $(cat "$scratch/log" "$scratch/err")"; exit 1; }; }
has() { grep -qF -- "$2" "$1" || fail "$1 lacks '$2': $(head -c 600 "$1")"; }

# 1. seq convert: the stream's rate, exact, in every frame's header.
for rate in 50 30000/1001; do
  name=${rate//\//_}
  ffmpeg -v error -nostdin -f lavfi -i "testsrc=s=64x48:r=$rate:d=0.2" -frames:v 4 -c:v ffv1 \
    "$scratch/$name.mkv" || { echo "FAIL: ffmpeg"; exit 1; }
  mkdir -p "$scratch/$name"
  must seq convert "$scratch/$name.mkv" -o "$scratch/$name/c.####.exr"
  expected=$rate; [[ $rate == */* ]] || expected=$rate/1
  has "$scratch/log" "framesPerSecond $expected"
  for f in 1 4; do
    oiiotool --info -v "$scratch/$name/c.000$f.exr" | grep -q "framesPerSecond: $expected" ||
      fail "frame $f of the $rate fps clip does not state framesPerSecond $expected"
  done
  must seq info "$scratch/$name/c.####.exr"
done
has "$scratch/log" "frame rate   29.97 fps (framesPerSecond 30000/1001)"

# 2. franck 2376-2415 at 50 fps, and with no rate stated (25 assumed). The data script's
# frames state 25/1 (as mien seq convert's do); the copies without a rate have it erased.
range=2376-2415
mkdir -p "$scratch/f25" "$scratch/f50"
oiiotool --info -v "$cache/footage/franck/franck.2376.exr" | grep -q "framesPerSecond: 25/1" ||
  fail "the data script's frames do not state framesPerSecond 25/1"
for f in $(seq 2376 2415); do
  oiiotool "$cache/footage/franck/franck.$f.exr" --eraseattrib framesPerSecond -d half \
    --compression zip -o "$scratch/f25/franck.$f.exr" || { echo "FAIL: oiiotool"; exit 1; }
  oiiotool "$scratch/f25/franck.$f.exr" --attrib:type=rational framesPerSecond 50/1 -d half \
    --compression zip -o "$scratch/f50/franck.$f.exr" || { echo "FAIL: oiiotool"; exit 1; }
done
for shot in f25 f50; do
  must track "$scratch/$shot/franck.####.exr" $range -o "$scratch/$shot.landmarks.json"
  cp "$scratch/log" "$scratch/$shot.track.log"
  must fit --landmarks "$scratch/$shot.landmarks.json" --out "$scratch/$shot.fit.json" --quiet
  must retime --fit "$scratch/$shot.fit.json" --alpha 0.5 --neutral-frame 2376 --retime paper -o "$scratch/$shot.retime.json"
  cp "$scratch/log" "$scratch/$shot.retime.log"
  cp "$scratch/err" "$scratch/$shot.retime.err"
done
has "$scratch/f50.track.log" "frame rate 50 fps (the frames' framesPerSecond)"
has "$scratch/f50.landmarks.json" '"frame_rate": 50.0'
has "$scratch/f50.fit.json" '"frame_rate": 50.0'
has "$scratch/f50.retime.log" "paper's DTW at 50 fps (the fit's): band 100, max step 12, max hold 23 frames"
has "$scratch/f50.retime.json" '"frame_rate": 50.0'
has "$scratch/f50.retime.json" '"frame_rate_from": "fit"'
has "$scratch/f50.retime.json" '"max_hold": 23'
grep -q warning "$scratch/f50.retime.err" && fail "the 50 fps retime warned: $(cat "$scratch/f50.retime.err")"
# The longest hold of the 50 fps map: at most 24 output frames (0.48 s).
longest=$(grep -o '"source_position": *[0-9.]*' "$scratch/f50.retime.json" | grep -o '[0-9.]*$' |
  awk 'NR > 1 && $1 == last { run++ } NR == 1 || $1 != last { run = 1 } { if (run > best) best = run; last = $1 } END { print best }')
echo "50 fps: longest hold $longest frames"
((longest >= 1 && longest <= 24)) || fail "the 50 fps map holds a frame $longest times"

# The 25 fps shot: nothing states a rate; today's limits, said to be assumed.
grep -q frame_rate "$scratch/f25.landmarks.json" "$scratch/f25.fit.json" &&
  fail "a shot without a rate got one in its sidecars"
has "$scratch/f25.track.log" "frame rate unknown"
has "$scratch/f25.retime.err" "assume 25 fps"
has "$scratch/f25.retime.err" "--fps"
has "$scratch/f25.retime.log" "paper's DTW at 25 fps (assumed): band 50, max step 6, max hold 11 frames"
has "$scratch/f25.retime.json" '"frame_rate_from": "assumed"'
# ... and the same map the frame limits give (the defaults before they were in seconds).
must retime --fit "$scratch/f25.fit.json" --alpha 0.5 --neutral-frame 2376 --retime paper --band 50 --max-step 6 --max-hold 11 \
  -o "$scratch/frames.retime.json"
cmp -s <(grep -o '"source_position": *[0-9.]*' "$scratch/f25.retime.json") \
  <(grep -o '"source_position": *[0-9.]*' "$scratch/frames.retime.json") || fail "the 25 fps map moved"

# --fps overrides or supplies; explicit frames win; a limit in frames and seconds is refused.
must retime --fit "$scratch/f25.fit.json" --alpha 0.5 --neutral-frame 2376 --retime paper --fps 50 --max-hold 4 \
  -o "$scratch/option.retime.json"
has "$scratch/log" "paper's DTW at 50 fps (--fps): band 100, max step 12, max hold 4 frames"
has "$scratch/option.retime.json" '"frame_rate_from": "option"'
run retime --fit "$scratch/f25.fit.json" --alpha 0.5 --retime paper --max-hold 4 --max-hold-seconds 1 -o "$scratch/x.json" &&
  fail "--max-hold with --max-hold-seconds was accepted"
has "$scratch/err" "--max-hold"
run retime --fit "$scratch/f25.fit.json" --alpha 0.5 --fps -25 -o "$scratch/x.json" && fail "--fps -25 was accepted"
must track "$scratch/f25/franck.####.exr" 2376-2380 -o "$scratch/given.landmarks.json" --fps 29.97
has "$scratch/given.landmarks.json" '"frame_rate": 29.97'
must fit --landmarks "$scratch/f50.landmarks.json" --out "$scratch/given.fit.json" --quiet --fps 60
has "$scratch/given.fit.json" '"frame_rate": 60.0'

# A rate that changes inside the range is refused naming the frame.
oiiotool "$scratch/f25/franck.2380.exr" --attrib:type=rational framesPerSecond 30/1 -d half --compression zip \
  -o "$scratch/f50/franck.2380.exr" || { echo "FAIL: oiiotool"; exit 1; }
run track "$scratch/f50/franck.####.exr" 2376-2385 -o "$scratch/mixed.landmarks.json" &&
  fail "a track of 50 and 30 fps frames was made"
has "$scratch/err" "franck.2380.exr: frame 2380: FramesPerSecond"
[[ -e "$scratch/mixed.landmarks.json" ]] && fail "the refused track was written"

# A negative frame_rate in a sidecar is refused naming the file and the field.
sed 's/"frame_rate": 50.0/"frame_rate": -50.0/' "$scratch/f50.fit.json" >"$scratch/bad.fit.json"
run retime --fit "$scratch/bad.fit.json" --alpha 0.5 -o "$scratch/x.json" && fail "a fit at -50 fps was accepted"
has "$scratch/err" "bad.fit.json: frame_rate: is -50"

if ((failures)); then echo "$failures failed"; exit 1; fi
echo "frame rate CLI: all checks passed"
