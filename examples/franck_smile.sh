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
mkdir -p "$out" "$out/flow" "$out/edited"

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

if has_stage flow && [[ -f "$out/franck.retime.json" ]]; then
  # Expression flow (Eq. 24) of every retimed frame: backward map + face matte.
  "$mien" flow --fit "$out/franck.fit.json" --retime "$out/franck.retime.json" "$source_frames" \
    -o "$out/flow/franck_flow.####.exr"
fi
if has_stage blend && [[ -f "$out/franck.retime.json" ]]; then
  "$mien" blend "$source_frames" --retime "$out/franck.retime.json" --flow "$out/flow/franck_flow.####.exr" \
    -o "$out/edited/franck_edited.####.exr"
fi

first=${frames%-*} last=${frames#*-}
if [[ -f "$(printf '%s/edited/franck_edited.%04d.exr' "$out" "$last")" ]]; then
  bash "$repo_root/scripts/make-preview.sh" "$cache/footage/franck/franck.%04d.exr" \
    "$out/edited/franck_edited.%04d.exr" "$first" "$last" "$out"
fi

echo
echo "franck_smile: report ($((SECONDS - start)) s)"
echo "  source:      $source_frames, frames $frames (360x288, linear half-float RGBA)"
echo "  model:       $cache/models/default.mienmodel ($("$mien" model info "$cache/models/default.mienmodel" | awk '/^modes/ {$1=""; print substr($0, 2)}'))"
echo "  landmarks:   $cache/tracks/franck.landmarks.json ($(grep -c '"frame"' "$cache/tracks/franck.landmarks.json") frames, dlib 68 points)"
[[ -f "$out/franck.fit.json" ]] && echo "  fit:         $out/franck.fit.json (identity, per-frame expression and pose)"
[[ -f "$out/franck.retime.json" ]] && echo "  retime:      $out/franck.retime.json (alpha 0.5, DTW map; plot $out/franck.retime.png)"
[[ -f "$out/before_after.mp4" ]] && echo "  flow:        $out/flow/franck_flow.####.exr (backward displacement in R, G; face matte in A)"
[[ -f "$out/before_after.mp4" ]] && echo "  edited:      $out/edited/franck_edited.####.exr (frames $frames, the smile suppressed by half)"
[[ -f "$out/before_after.mp4" ]] && echo "  preview:     $out/before_after.mp4 (source | edit, sRGB) and $out/contact_sheet.png"
echo "  stages run:  ${built[*]:-none}"
if ((${#missing[@]})); then
  echo "  not built yet: ${missing[*]}"
fi
