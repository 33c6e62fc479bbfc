#!/usr/bin/env bash
# Steadiness of retimed edits (docs/retime.md, issue 24): for each retime method and α, retime,
# flow and blend a fitted shot, then measure
#   - temporal stability: the frame-to-frame difference inside the face matte, mean and 99th
#     percentile over frame pairs, each as a ratio to the source's (bench/temporal_stability);
#   - the map: its largest step s(t) − s(t−1) and the frames that show another source position;
#   - the closed loop: the edited frames re-tracked and re-fitted, the edited components'
#     strength against the target and the source, and the gain (bench/closed_loop);
# and writes `mien preview`'s sheets (fastest.png: twelve frames where the map moves fastest).
# Prints one Markdown table row per run.
#   retime_stability.sh SOURCE.####.exr FIRST-LAST FIT.json OUT COMPONENTS NEUTRAL ALPHA...
# COMPONENTS: a+b, or "all" (whole β, strength measured on the smile); NEUTRAL: a frame number,
# or "shot" (the shot's rule). MIEN_METHODS (default "paper smooth") chooses the methods;
# the method "flow" is the expression flow alone (--band 0: s(t) = t everywhere), the baseline
# of what the edit's own motion adds. MIEN_RETIME_FLAGS adds flags to every retime;
# MIEN_SKIP_LOOP=1 skips the closed loop (re-track, re-fit).
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${MIEN_BUILD_DIR:-$repo_root/build}
mien=$build/tools/mien
cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
# The two benchmarks this measures with (the main job builds only what it runs).
cmake --build "$build" --target closed_loop temporal_stability >/dev/null ||
  { echo "$(basename "$0"): error: cannot build the benchmarks; install their packages (bash scripts/setup-deps.sh, as root) and configure with bash scripts/build.sh -DMIEN_BUILD_TESTS=ON -DMIEN_BUILD_BENCH=ON" >&2; exit 1; }
source_frames=$1 frames=$2 fit=$3 out=$4 components=$5 neutral=$6
shift 6
edit_flags=()
[[ "$components" != all ]] && edit_flags+=(--components "$components")
[[ "$neutral" != shot ]] && edit_flags+=(--neutral-frame "$neutral")
names=$components
[[ "$components" == all ]] && names=mouthSmile_L+mouthSmile_R

echo "| method | α | moved | largest step | mean ratio | p99 ratio | re-fit RMS to target / to source | gain target / re-fit |"
echo "|---|---|---|---|---|---|---|---|"
for method in ${MIEN_METHODS:-paper smooth}; do
  for alpha in "$@"; do
    dir=$out/$method/alpha_$alpha
    rm -rf "$dir" && mkdir -p "$dir/flow" "$dir/edited" "$dir/preview"
    method_flags=(--retime "$method")
    [[ "$method" == flow ]] && method_flags=(--band 0)
    "$mien" retime --fit "$fit" "${method_flags[@]}" --alpha "$alpha" "${edit_flags[@]}" ${MIEN_RETIME_FLAGS:-} \
      -o "$dir/retime.json" \
      --plot "$dir/retime.png" >"$dir/retime.log" 2>&1
    "$mien" flow --fit "$fit" --retime "$dir/retime.json" "$source_frames" "$frames" -o "$dir/flow/flow.####.exr" \
      >"$dir/flow.log"
    "$mien" blend "$source_frames" "$frames" --retime "$dir/retime.json" --flow "$dir/flow/flow.####.exr" \
      -o "$dir/edited/edited.####.exr" >"$dir/blend.log"
    "$build/bench/temporal_stability" "$source_frames" "$dir/edited/edited.####.exr" "$dir/flow/flow.####.exr" \
      "$frames" >"$dir/stability.log"
    if [[ -z "${MIEN_SKIP_LOOP:-}" ]]; then  # MIEN_SKIP_LOOP=1: the stability alone, quicker
      "$mien" track "$dir/edited/edited.####.exr" "$frames" -o "$dir/refit.landmarks.json" >"$dir/track.log" 2>&1
      "$mien" fit --landmarks "$dir/refit.landmarks.json" --model default --out "$dir/refit.fit.json" --quiet \
        >"$dir/fit.log" 2>&1
      "$build/bench/closed_loop" "$cache/models/default.mienmodel" "$fit" "$dir/retime.json" "$dir/refit.fit.json" \
        "$names" >"$dir/closed_loop.log"
    else
      : >"$dir/closed_loop.log"
    fi
    "$mien" preview "$source_frames" "$dir/edited/edited.####.exr" --fit "$fit" --retime "$dir/retime.json" \
      --flow "$dir/flow/flow.####.exr" -o "$dir/preview" >"$dir/preview.log"
    moved=$(grep -o 'retimed frames [^:]*: [0-9]* of [0-9]*' "$dir/retime.log" | awk '{print $4 "/" $6}')
    step=$(grep -o 'largest step [0-9.]*' "$dir/retime.log" | awk '{print $3}')
    mean=$(grep -o 'face matte: .*(ratio [0-9.]*)' "$dir/stability.log" | grep -o 'ratio [0-9.]*' | awk '{print $2}')
    p99=$(grep -o '99th percentile .*(ratio [0-9.]*)' "$dir/stability.log" | grep -o 'ratio [0-9.]*' | awk '{print $2}')
    rms_t=$(awk '/re-fit vs target/ {print $5}' "$dir/closed_loop.log" | tr -d ,)
    rms_s=$(awk '/re-fit vs source/ {print $5}' "$dir/closed_loop.log" | tr -d ,)
    gains=$(awk '/gain about/ {print $7 " / " $9}' "$dir/closed_loop.log" | tr -d ,)
    echo "| $method | $alpha | $moved | $step | $mean | $p99 | $rms_t / $rms_s | $gains |"
  done
done
