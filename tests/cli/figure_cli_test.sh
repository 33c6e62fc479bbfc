#!/usr/bin/env bash
# The figure commands on real footage (franck frames 1-6): the sizes of `mien shape render`'s and
# `mien overlay`'s pictures, an overlay of the whole frame at zoom 1 that leaves the footage
# untouched away from the face (the sRGB encoding of the EXR, 8-bit), `mien shape jaw`'s fit row,
# and refusals naming the file and the frame.
# Usage: figure_cli_test.sh MIEN_BINARY
set -uo pipefail
mien=$1
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"
run() { "$mien" "$@" >"$scratch/log" 2>&1; }
expect_refusal() { # FRAGMENT COMMAND...: non-zero exit and FRAGMENT in the message
  local fragment=$1
  shift
  if run "$@"; then fail "accepted: $* ($(cat "$scratch/log"))"; return; fi
  grep -qF -- "$fragment" "$scratch/log" || fail "'$fragment' missing from: $(cat "$scratch/log")"
}
size_of() { oiiotool --info "$1" | awk '{print $3 "x" $5}'; }  # e.g. "320x400,"

mkdir -p "$scratch/shot"
for f in $(seq 1 6); do cp "$cache/footage/franck/franck.$(printf %04d "$f").exr" "$scratch/shot/"; done
shot="$scratch/shot/franck.####.exr"
run track "$shot" 1-6 -o "$scratch/t.landmarks.json" || { echo "FAIL: track: $(cat "$scratch/log")"; exit 1; }
run fit --landmarks "$scratch/t.landmarks.json" --model default --out "$scratch/t.fit.json" --quiet ||
  { echo "FAIL: fit: $(cat "$scratch/log")"; exit 1; }

# shape render: the picture's size, and refusals.
run shape render --fit "$scratch/t.fit.json" --frame 3 -o "$scratch/s.png" --width 200 --height 250 ||
  fail "shape render: $(cat "$scratch/log")"
[[ "$(size_of "$scratch/s.png")" == 200x250* ]] || fail "shape render size: $(size_of "$scratch/s.png")"
expect_refusal "t.fit.json: frame 9: no such frame in the fit (frames 1-6)" \
  shape render --fit "$scratch/t.fit.json" --frame 9 -o "$scratch/s9.png"
[[ ! -e "$scratch/s9.png" ]] || fail "shape render wrote a refused frame"
expect_refusal "give one of --fit or --retime" shape render --frame 1 -o "$scratch/x.png"
run shape jaw --fit "$scratch/t.fit.json" || fail "shape jaw: $(cat "$scratch/log")"
grep -q '^fit ' "$scratch/log" || fail "shape jaw printed no fit row"

# overlay: region x zoom pixels; the region outside the frame is refused naming the frame.
run overlay --fit "$scratch/t.fit.json" "$shot" 2,5 --region 100,20,200,250 --zoom 3 -o "$scratch/o.####.png" ||
  fail "overlay: $(cat "$scratch/log")"
[[ "$(size_of "$scratch/o.0005.png")" == 600x750* ]] || fail "overlay size: $(size_of "$scratch/o.0005.png")"
expect_refusal "frame 2: --region" overlay --fit "$scratch/t.fit.json" "$shot" 2 --region 300,20,200,250 \
  -o "$scratch/bad.####.png"
expect_refusal "frame 7: no such frame in the fit" overlay --fit "$scratch/t.fit.json" "$shot" 7 -o "$scratch/bad.####.png"
# At zoom 1 over the whole frame, the overlay is the footage (sRGB, 8-bit) wherever the fit is
# not drawn: the corners of franck's frame are blue screen, far from the face.
run overlay --fit "$scratch/t.fit.json" "$shot" 1 -o "$scratch/z.####.png" || fail "overlay zoom 1: $(cat "$scratch/log")"
oiiotool "$scratch/shot/franck.0001.exr" --ch R,G,B --colorconvert linear sRGB -d uint8 -o "$scratch/ref.png" >/dev/null 2>&1
for corner in 0,0 359,0 0,287 359,287; do
  a=$(oiiotool "$scratch/z.0001.png" --cut "1x1+${corner/,/+}" --printstats 2>/dev/null | awk '/Stats Avg/ {print $3, $4, $5}')
  b=$(oiiotool "$scratch/ref.png" --cut "1x1+${corner/,/+}" --printstats 2>/dev/null | awk '/Stats Avg/ {print $3, $4, $5}')
  [[ -n "$a" && "$a" == "$b" ]] || fail "overlay changed the footage at $corner: '$a' vs '$b'"
done

((failures == 0)) && echo "figure_cli_test: all checks passed"
exit $((failures > 0))
