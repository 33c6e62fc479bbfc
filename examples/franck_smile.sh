#!/usr/bin/env bash
# The main job: the whole expression edit on real footage with the default model, rendered
# as a graph of the five OpenFX nodes by the headless host (examples/franck_smile.graph.json).
# Suppresses the smile of the FGNet Talking Face subject (franck) by half and writes the edited
# EXR frames and a before/after preview to out/franck_smile/.
#
# Pipeline (DESIGN.md): Track Landmarks -> Fit Face -> Retime DTW -> Expression Flow ->
# Boundary Blend. The graph presses the three analyses (Track, Fit, Retime) before rendering,
# as a compositor presses their buttons; then every frame is pulled through the graph.
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
frames=${MIEN_FRAMES:-2376-2535}  # the smile of the FGNet talking face (mien expressions finds it)
out=${MIEN_OUT:-$repo_root/out/franck_smile}
build=${MIEN_BUILD_DIR:-$repo_root/build}
start=$SECONDS

bash "$repo_root/scripts/setup-deps.sh" --main-job  # what this job builds and runs, no test tools
bash "$repo_root/scripts/fetch-data.sh" --frames "$frames" --clip franck  # this job's clip alone
# Only what this job runs (target main_job: mien, mien-render, the bundle of the five nodes); the tests and
# benchmarks are not even configured (the test command turns them on, with their packages).
MIEN_BUILD_TARGET=main_job bash "$repo_root/scripts/build.sh" -DMIEN_BUILD_TESTS=OFF -DMIEN_BUILD_BENCH=OFF
bash "$repo_root/scripts/build-model.sh" --default-only  # the tests' models are the test command's
setup_seconds=$((SECONDS - start))

cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
mien="$build/tools/mien"
first=${frames%-*} last=${frames#*-}

# The graph's paths are relative to its working folder: the footage appears there as source/.
mkdir -p "$out"
rm -rf "$out/edited"
ln -sfn "$cache/footage/franck" "$out/source"
# The shot's frames: the graph's range and the frames Track Landmarks tracks.
sed -e "s/\"frames\": \"2376-2535\"/\"frames\": \"$frames\"/" -e "s/\"first_frame\": 2376/\"first_frame\": $first/" \
  -e "s/\"last_frame\": 2535/\"last_frame\": $last/" "$repo_root/examples/franck_smile.graph.json" >"$out/franck_smile.graph.json"
render_start=$SECONDS
(cd "$out" && "$build/tools/mien-render/mien-render" --plugin-path "$build/ofx-plugins" franck_smile.graph.json \
  --threads "$(nproc)")
render_seconds=$((SECONDS - render_start))

bash "$repo_root/scripts/make-preview.sh" "$cache/footage/franck/franck.%04d.exr" \
  "$out/edited/franck_edited.%04d.exr" "$first" "$last" "$out"
"$mien" retime --fit "$out/franck.fit.json" --alpha 0.5 -o "$out/.plot.retime.json" --plot "$out/franck.retime.png" \
  >/dev/null && rm -f "$out/.plot.retime.json"

echo
echo "franck_smile: report ($((SECONDS - start)) s: setup $setup_seconds s, node graph $render_seconds s)"
echo "  graph:       $out/franck_smile.graph.json (examples/franck_smile.graph.json, frames $frames)"
echo "  source:      $cache/footage/franck/franck.####.exr (360x288, linear half-float RGBA)"
echo "  model:       $cache/models/default.mienmodel ($("$mien" model info "$cache/models/default.mienmodel" | awk '/^modes/ {$1=""; print substr($0, 2)}'))"
echo "  landmarks:   $out/franck.landmarks.json (Track Landmarks, dlib 68 points)"
echo "  fit:         $out/franck.fit.json (Fit Face: identity, per-frame expression and pose)"
echo "  retime:      $out/franck.retime.json (Retime DTW: alpha 0.5, the source position per frame; plot $out/franck.retime.png)"
echo "  edited:      $out/edited/franck_edited.####.exr (Expression Flow + Boundary Blend, the smile suppressed by half)"
echo "  preview:     $out/before_after.mp4 (source | edit, sRGB) and $out/contact_sheet.png"
