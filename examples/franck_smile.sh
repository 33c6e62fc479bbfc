#!/usr/bin/env bash
# The main job: the whole expression edit on real footage with the default model.
# Suppresses the smile of the FGNet Talking Face subject (franck) and writes the edited EXR
# frames and a before/after preview to out/franck_smile/.
#
# Pipeline (DESIGN.md): track -> fit -> retime (edit + DTW) -> flow -> blend.
# Stages that are not built yet are reported as such; the job runs every stage that exists.
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
frames=${MIEN_FRAMES:-2376-2535}  # the smile of the FGNet talking face (mien expressions finds it)
out=${MIEN_OUT:-$repo_root/out/franck_smile}
start=$SECONDS

bash "$repo_root/scripts/setup-deps.sh"
bash "$repo_root/scripts/fetch-data.sh" --frames "$frames"
bash "$repo_root/scripts/build.sh"
bash "$repo_root/scripts/build-model.sh"
bash "$repo_root/scripts/track-footage.sh" --frames "$frames" --clip franck

cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
mien="${MIEN_BUILD_DIR:-$repo_root/build}/tools/mien"
source_frames="$cache/footage/franck/franck.####.exr"
mkdir -p "$out"

has_stage() { "$mien" help | awk '{print $1}' | grep -qx "$1"; }

built=() missing=()
for stage in track fit retime flow blend; do
  if has_stage "$stage"; then built+=("$stage"); else missing+=("$stage"); fi
done

# The stages that exist, in pipeline order.
if has_stage fit; then
  "$mien" fit --landmarks "$cache/tracks/franck.landmarks.json" --model default --out "$out/franck.fit.json" --quiet
fi

if has_stage retime && [[ -f "$out/franck.fit.json" ]]; then
  # Suppress the smile by half (Eq. 25) about the first frame's expression.
  "$mien" retime --fit "$out/franck.fit.json" --alpha 0.5 --neutral-frame "${frames%-*}" \
    -o "$out/franck.retime.json" --plot "$out/franck.retime.png"
fi

# Preview of the source: linear EXR -> sRGB, so that the before/after can be watched.
first=${frames%-*} last=${frames#*-}
oiiotool --frames "$first-$last" "$cache/footage/franck/franck.%04d.exr" --ch R,G,B \
  --colorconvert linear sRGB -d uint8 -o "$out/.before.%04d.png" >/dev/null
ffmpeg -v error -nostdin -y -framerate 25 -start_number "$first" -i "$out/.before.%04d.png" \
  -c:v libx264 -pix_fmt yuv420p -crf 18 "$out/before.mp4"
rm -f "$out"/.before.*.png

echo
echo "franck_smile: report ($((SECONDS - start)) s)"
echo "  source:      $source_frames, frames $frames (360x288, linear half-float RGBA)"
echo "  model:       $cache/models/default.mienmodel ($("$mien" model info "$cache/models/default.mienmodel" | awk '/^modes/ {$1=""; print substr($0, 2)}'))"
echo "  landmarks:   $cache/tracks/franck.landmarks.json ($(grep -c '"frame"' "$cache/tracks/franck.landmarks.json") frames, dlib 68 points)"
[[ -f "$out/franck.fit.json" ]] && echo "  fit:         $out/franck.fit.json (identity, per-frame expression and pose)"
[[ -f "$out/franck.retime.json" ]] && echo "  retime:      $out/franck.retime.json (alpha 0.5, DTW map; plot $out/franck.retime.png)"
echo "  preview:     $out/before.mp4 (source, sRGB)"
echo "  stages run:  ${built[*]:-none}"
if ((${#missing[@]})); then
  echo "  not built yet: ${missing[*]} -- so no edited frames and no 'after' preview yet"
fi
