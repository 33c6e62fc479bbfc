#!/usr/bin/env bash
# Non-square pixels through the command line (issue 15): franck frames 1-12 squeezed to 270
# of their 360 columns with PixelAspectRatio 1.333333 in the header (an anamorphic shot made
# here, never stored). `mien track` and `mien fit` state the aspect in their sidecars, and an
# identity edit (alpha 1) through `mien flow` and `mien blend` leaves every frame as it was;
# the square shot's sidecars say nothing of an aspect.
# Usage: pixel_aspect_cli_test.sh MIEN_BINARY
set -uo pipefail
mien=$1
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"
run() { "$mien" "$@" >"$scratch/log" 2>&1; }

mkdir -p "$scratch/square" "$scratch/wide"
for f in $(seq -f %04g 1 12); do
  cp "$cache/footage/franck/franck.$f.exr" "$scratch/square/"
  oiiotool "$scratch/square/franck.$f.exr" --resize 270x288 --attrib:type=float PixelAspectRatio 1.333333 \
    -d half --compression zip -o "$scratch/wide/franck.$f.exr" || { echo "FAIL: oiiotool"; exit 1; }
done
run seq info "$scratch/wide/franck.####.exr" 1-12
grep -q "pixel aspect 1.33333" "$scratch/log" || fail "the squeezed frames do not say 1.333333: $(cat "$scratch/log")"

for shot in square wide; do
  run track "$scratch/$shot/franck.####.exr" 1-12 -o "$scratch/$shot.landmarks.json" ||
    { echo "FAIL: track $shot: $(cat "$scratch/log")"; exit 1; }
  run fit --landmarks "$scratch/$shot.landmarks.json" --out "$scratch/$shot.fit.json" --quiet ||
    { echo "FAIL: fit $shot: $(cat "$scratch/log")"; exit 1; }
done
grep -q '"pixel_aspect": 1.333333' "$scratch/wide.landmarks.json" || fail "the track does not state the aspect"
grep -q '"pixel_aspect": 1.333333' "$scratch/wide.fit.json" || fail "the fit does not state the aspect"
grep -q "pixel aspect 1.33333" "$scratch/log" || fail "mien fit did not say it fitted in square units: $(cat "$scratch/log")"
grep -q pixel_aspect "$scratch/square.landmarks.json" "$scratch/square.fit.json" &&
  fail "a square shot's sidecar mentions a pixel aspect"

# The identity edit of the anamorphic shot: every frame comes out as it went in.
shot="$scratch/wide/franck.####.exr"
run retime --fit "$scratch/wide.fit.json" --alpha 1 -o "$scratch/id.retime.json" || fail "retime: $(cat "$scratch/log")"
mkdir -p "$scratch/flow" "$scratch/out"
run flow --fit "$scratch/wide.fit.json" --retime "$scratch/id.retime.json" "$shot" -o "$scratch/flow/f.####.exr" ||
  fail "flow: $(cat "$scratch/log")"
run blend "$shot" --retime "$scratch/id.retime.json" --flow "$scratch/flow/f.####.exr" -o "$scratch/out/e.####.exr" ||
  fail "blend: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/out/e.$f.exr" "$scratch/wide/franck.$f.exr" || fail "the identity edit changed frame $f"
done

if ((failures)); then echo "$failures failed"; exit 1; fi
echo "pixel aspect CLI: all checks passed"
