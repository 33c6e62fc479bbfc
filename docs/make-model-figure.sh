#!/usr/bin/env bash
# Renders docs/model-faces.png: rows are the mean identity and two training identities of
# the default model; columns the neutral and three expressions. Needs scripts/build.sh and
# scripts/build-model.sh to have run.
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
mien="${MIEN_BUILD_DIR:-$repo_root/build}/tools/mien"
model=${1:-$cache/models/default.mienmodel}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

expressions=(
  ""
  "--expression mouthSmile_L=1 --expression mouthSmile_R=1"
  "--expression jawOpen=1"
  "--expression browInnerUp_L=1 --expression browInnerUp_R=1 --expression eyeWide_L=1 --expression eyeWide_R=1"
)
tiles=()
for identity in mean 3 7; do
  for e in "${!expressions[@]}"; do
    tile="$work/$identity-$e.png"
    # shellcheck disable=SC2086  # the expression options are meant to split
    "$mien" model render "$model" -o "$tile" --identity "$identity" ${expressions[$e]} --yaw 15 --width 240 --height 300
    tiles+=("$tile")
  done
done
oiiotool "${tiles[@]}" --mosaic:pad=4 4x3 -o "$work/mosaic.png"
# Over a white background (the tiles are transparent where there is no face).
oiiotool "$work/mosaic.png" --pattern constant:color=1,1,1,1 "{TOP.width}x{TOP.height}" 4 --over --ch R,G,B \
  -o "$repo_root/docs/model-faces.png"
echo "wrote docs/model-faces.png"
