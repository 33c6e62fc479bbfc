#!/usr/bin/env bash
# The closed loop of the main job's edit (docs/blend.md): for alpha 0.4 and 1.6 about the smile
# of franck 2376-2535, edit (retime, flow, blend), re-track the edited frames, re-fit them, and
# compare the re-fitted smile strength with the target's and with the source's; also the
# temporal stability inside the face matte. Run after examples/franck_smile.sh.
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${MIEN_BUILD_DIR:-$repo_root/build}
mien=$build/tools/mien
cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
# The two benchmarks this measures with (the main job builds only what it runs).
cmake --build "$build" --target closed_loop temporal_stability >/dev/null ||
  { echo "$(basename "$0"): error: cannot build the benchmarks; install their packages (bash scripts/setup-deps.sh, as root) and configure with bash scripts/build.sh -DMIEN_BUILD_TESTS=ON -DMIEN_BUILD_BENCH=ON" >&2; exit 1; }
frames=${MIEN_FRAMES:-2376-2535}
out=${MIEN_OUT:-$repo_root/out/franck_smile}
fit=$out/franck.fit.json
[[ -f "$fit" ]] || { echo "closed_loop: run examples/franck_smile.sh first ($fit missing)" >&2; exit 1; }
source_frames="$cache/footage/franck/franck.####.exr"

for alpha in ${MIEN_ALPHAS:-0.4 1.6}; do
  dir=$out/alpha_$alpha
  mkdir -p "$dir/flow" "$dir/edited"
  "$mien" retime --fit "$fit" --alpha "$alpha" --neutral-frame "${frames%-*}" -o "$dir/retime.json"
  "$mien" flow --fit "$fit" --retime "$dir/retime.json" "$source_frames" -o "$dir/flow/flow.####.exr"
  "$mien" blend "$source_frames" --retime "$dir/retime.json" --flow "$dir/flow/flow.####.exr" -o "$dir/edited/edited.####.exr"
  "$mien" track "$dir/edited/edited.####.exr" "$frames" -o "$dir/refit.landmarks.json"
  "$mien" fit --landmarks "$dir/refit.landmarks.json" --model default --out "$dir/refit.fit.json" --quiet
  echo "== alpha $alpha"
  "$build/bench/closed_loop" "$cache/models/default.mienmodel" "$fit" "$dir/retime.json" "$dir/refit.fit.json"
  "$build/bench/temporal_stability" "$cache/footage/franck/franck.####.exr" "$dir/edited/edited.####.exr" \
    "$dir/flow/flow.####.exr" "$frames"
  bash "$repo_root/scripts/make-preview.sh" "$cache/footage/franck/franck.%04d.exr" "$dir/edited/edited.%04d.exr" \
    "${frames%-*}" "${frames#*-}" "$dir"
done
