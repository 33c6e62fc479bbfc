#!/usr/bin/env bash
# `mien flow` and `mien blend` on real footage (franck frames 1-12): the same frames at 1 and
# 2 threads, value for value; an identity edit gives frame t itself; and the bad inputs the
# blend must refuse before writing anything, naming the file and the frame: a retime from
# another fit, a flow from another retime, a missing source frame, frames of another size.
# Usage: pixel_stages_cli_test.sh MIEN_BINARY
set -uo pipefail
mien=$1
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"
# Pixels, channels and windows equal, value for value (the files' DateTime may differ).
run() { "$mien" "$@" >"$scratch/log" 2>&1; }
# expect_refusal FRAGMENT DIR COMMAND...: non-zero exit, FRAGMENT in the message, DIR left empty.
expect_refusal() {
  local fragment=$1 dir=$2
  shift 2
  if run "$@"; then fail "accepted: $* ($(cat "$scratch/log"))"; return; fi
  grep -qF -- "$fragment" "$scratch/log" || fail "'$fragment' missing from: $(cat "$scratch/log")"
  [[ -z "$(ls -A "$dir" 2>/dev/null)" ]] || fail "wrote output despite the error: $(ls "$dir")"
}

frames=1-12
mkdir -p "$scratch/shot"
for f in $(seq 1 12); do cp "$cache/footage/franck/franck.$(printf %04d "$f").exr" "$scratch/shot/"; done
shot="$scratch/shot/franck.####.exr"
run track "$shot" $frames -o "$scratch/t.landmarks.json" || { echo "FAIL: track: $(cat "$scratch/log")"; exit 1; }
run fit --landmarks "$scratch/t.landmarks.json" --model default --out "$scratch/t.fit.json" --quiet || { echo "FAIL: fit: $(cat "$scratch/log")"; exit 1; }
# An exaggeration, with the smooth retime's flow reach short, its acceleration quick and its pace free so
# that in 12 frames positions between frames appear (checked), interpolated at any thread count.
run retime --fit "$scratch/t.fit.json" --alpha 3.0 --reach-cm 0.2 --max-acceleration 25 --speed-cost 0 \
  -o "$scratch/t.retime.json" || fail "retime: $(cat "$scratch/log")"
grep -Eq '"source_position": *[0-9]+\.[0-9]*[1-9]' "$scratch/t.retime.json" ||
  fail "the α 3.0 retime has no position between frames: the interpolation went untested"

for threads in 1 2; do
  mkdir -p "$scratch/flow$threads" "$scratch/out$threads"
  run flow --fit "$scratch/t.fit.json" --retime "$scratch/t.retime.json" "$shot" -o "$scratch/flow$threads/f.####.exr" \
    --threads $threads || fail "flow --threads $threads: $(cat "$scratch/log")"
  run blend "$shot" --retime "$scratch/t.retime.json" --flow "$scratch/flow$threads/f.####.exr" \
    -o "$scratch/out$threads/e.####.exr" --threads $threads || fail "blend --threads $threads: $(cat "$scratch/log")"
done
# The seam measure of docs/blend.md on real footage: at most 1.1 x the source's.
seam=$(sed -n 's/^seam: gradient energy along the blend.s seams at most \([0-9.]*\) x.*/\1/p' "$scratch/log")
[[ -n "$seam" ]] || fail "blend printed no seam measure: $(cat "$scratch/log")"
awk -v s="$seam" 'BEGIN { exit !(s <= 1.1) }' || fail "seam gradient energy $seam x the source's (limit 1.1)"
changed=0
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/flow1/f.$f.exr" "$scratch/flow2/f.$f.exr" || fail "flow frame $f differs between 1 and 2 threads"
  same_pixels "$scratch/out1/e.$f.exr" "$scratch/out2/e.$f.exr" || fail "edited frame $f differs between 1 and 2 threads"
  same_pixels "$scratch/out1/e.$f.exr" "$scratch/shot/franck.$f.exr" || changed=$((changed + 1))
done
((changed >= 6)) || fail "the exaggeration changed only $changed of 12 frames"

# An identity edit (alpha 1, no retime) writes frame t itself, byte for byte.
run retime --fit "$scratch/t.fit.json" --alpha 1 -o "$scratch/id.retime.json" || fail "retime alpha 1: $(cat "$scratch/log")"
mkdir -p "$scratch/idflow" "$scratch/idout"
run flow --fit "$scratch/t.fit.json" --retime "$scratch/id.retime.json" "$shot" -o "$scratch/idflow/f.####.exr" || fail "identity flow"
run blend "$shot" --retime "$scratch/id.retime.json" --flow "$scratch/idflow/f.####.exr" -o "$scratch/idout/e.####.exr" ||
  fail "identity blend: $(cat "$scratch/log")"
grep -q "12 left alone" "$scratch/log" || fail "the identity edit did not short-circuit: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  same_pixels "$scratch/idout/e.$f.exr" "$scratch/shot/franck.$f.exr" || fail "identity edit changed frame $f"
done

# Bad input, refused before anything is written.
mkdir -p "$scratch/empty"
run fit --landmarks "$scratch/t.landmarks.json" --model default --out "$scratch/other.fit.json" --quiet --iterations 3 ||
  fail "another fit: $(cat "$scratch/log")"
expect_refusal "made from a fit with checksum" "$scratch/empty" \
  flow --fit "$scratch/other.fit.json" --retime "$scratch/t.retime.json" "$shot" -o "$scratch/empty/f.####.exr"
expect_refusal "made from another retime sidecar" "$scratch/empty" \
  blend "$shot" --retime "$scratch/id.retime.json" --flow "$scratch/flow1/f.####.exr" -o "$scratch/empty/e.####.exr"
# A source frame the retime needs is missing.
mkdir -p "$scratch/gappy"
cp "$scratch"/shot/*.exr "$scratch/gappy/"
needed=$(grep -o '"source_position": *[0-9]*' "$scratch/t.retime.json" | awk '{print $NF}' | sort -n | uniq | sed -n 3p)
rm "$scratch/gappy/franck.$(printf %04d "$needed").exr"
expect_refusal "franck.$(printf %04d "$needed").exr" "$scratch/empty" \
  blend "$scratch/gappy/franck.####.exr" --retime "$scratch/t.retime.json" --flow "$scratch/flow1/f.####.exr" -o "$scratch/empty/e.####.exr"
# A frame of another size.
mkdir -p "$scratch/sized"
cp "$scratch"/shot/*.exr "$scratch/sized/"
oiiotool "$scratch/shot/franck.0005.exr" --resize 180x144 -o "$scratch/sized/franck.0005.exr"
expect_refusal "frame 5" "$scratch/empty" \
  flow --fit "$scratch/t.fit.json" --retime "$scratch/t.retime.json" "$scratch/sized/franck.####.exr" -o "$scratch/empty/f.####.exr"

if ((failures)); then echo "$failures failed"; exit 1; fi
echo "pixel stages CLI: all checks passed"
