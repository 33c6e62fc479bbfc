#!/usr/bin/env bash
# The paper's figures reproduced on our footage (issue 18): writes docs/figures/*.png, which
# docs/paper-figures.md shows beside the paper's captions. Run after the README's setup
# (`bash examples/franck_smile.sh`: build/, the models, franck 2376-2535 and its track).
# It converts and tracks cap12_edit 1-300 itself, installs the plotting packages it needs
# (Debian: python3-matplotlib, python3-numpy, python3-openimageio) and keeps its working
# files in out/paper_figures/ ($MIEN_OUT).
#
# Drawing: the plots of Fig. 3, 5 and 7 are the CLI's own (`mien fit --plot`, `mien retime
# --plot`), the 3D shapes `mien shape render`, the fit overlays `mien overlay`; the
# contact sheets and the flow panels are laid out with matplotlib (examples/figures/*.py).
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${MIEN_BUILD_DIR:-$repo_root/build}
mien=$build/tools/mien
cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
out=${MIEN_OUT:-$repo_root/out/paper_figures}
figures=$repo_root/docs/figures
python=/usr/bin/python3  # Debian's, where apt installs matplotlib (not a pyenv or venv python)
figure_tools=$repo_root/examples/figures
start=$SECONDS

[[ -x "$mien" ]] || { echo "paper_figures: error: $mien not built (run examples/franck_smile.sh)" >&2; exit 1; }
[[ -f "$cache/models/default.mienmodel" ]] ||
  { echo "paper_figures: error: no default model in $cache/models (run examples/franck_smile.sh)" >&2; exit 1; }

# The plotting packages, from Debian.
packages=(python3-matplotlib python3-numpy python3-openimageio python3-pil)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if ((${#missing[@]})); then
  echo "paper_figures: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Footage and tracks: franck's smile (the main job's) and cap12 1-300.
bash "$repo_root/scripts/fetch-data.sh" --frames 1-300
bash "$repo_root/scripts/track-footage.sh" --frames 2376-2535 --clip franck
mkdir -p "$out" "$figures"
franck="$cache/footage/franck/franck.####.exr"
cap12="$cache/footage/cap12_edit/cap12_edit.####.exr"
franck_track=$cache/tracks/franck.landmarks.json
cap12_track=$out/cap12.landmarks.json
[[ -f "$cap12_track" ]] || "$mien" track "$cap12" 1-300 -o "$cap12_track"

sheet() { "$python" "$figure_tools/contact_sheet.py" "$@"; }
# Faces in the frames: franck's head stays inside this box over the smile, cap12's over 1-300.
franck_crop=100,20,200,250
cap12_crop=130,75,150,195

# An edit rendered: retime (from an edit file or flags), expression flow and boundary blend
# of the given output frames into $out/NAME/.
edit() { # NAME FIT SOURCE FRAMES retime-arguments...
  local name=$1 fit=$2 source=$3 frames=$4
  shift 4
  mkdir -p "$out/$name"
  "$mien" retime --fit "$fit" -o "$out/$name/retime.json" "$@" >"$out/$name/retime.log"
  "$mien" flow --fit "$fit" --retime "$out/$name/retime.json" "$source" "$frames" -o "$out/$name/flow.####.exr" >/dev/null
  "$mien" blend "$source" --retime "$out/$name/retime.json" --flow "$out/$name/flow.####.exr" "$frames" \
    -o "$out/$name/edited.####.exr" >/dev/null
}

# Each frame's fit residual (RMS px over its weighted landmarks) as tile labels: "frame N: R px".
residual_labels() { # FIT FRAMES
  "$python" -c 'import json, sys
fit = json.load(open(sys.argv[1]))
rms = {f["frame"]: f["residual_px"] for f in fit["frames"]}
print(";".join(f"frame {t}: {rms[t]:.2f} px" for t in map(int, sys.argv[2].split(","))))' "$1" "$2"
}

echo "== Fig. 3: the expression trajectory and the energies (franck 2376-2535, joint fit)"
fit=$out/franck.fit.json
"$mien" fit --landmarks "$franck_track" --model default --out "$fit" --plot "$figures/fig3-franck-fit.png" --quiet
cap12_fit=$out/cap12.fit.json
"$mien" fit --landmarks "$cap12_track" --model default --out "$cap12_fit" --plot "$figures/fig3-cap12-fit.png" --quiet

echo "== Fig. 5: alpha 0.5 and the source positions, retime defaults (the smooth retime)"
"$mien" retime --fit "$fit" --alpha 0.5 --neutral-frame 2376 -o "$out/fig5.retime.json" \
  --plot "$figures/fig5-franck-retime.png"
# The paper's own picture needs DTW free to hold and skip (docs/retime.md): for comparison.
"$mien" retime --fit "$fit" --alpha 0.5 --neutral-frame 2376 --retime paper --band 100 --max-step 100 --max-hold 100 \
  --bias 0.05 -o "$out/fig5-wide.retime.json" --plot "$figures/fig5-franck-retime-wide.png"

echo "== Fig. 6: exaggerating the smile by the expression flow alone (alpha 2, no retiming)"
f6=2440  # the smile half-way up (strength 0.05 against 2376's -0.57)
# No retiming: --band 0 is the identity map (docs/retime.md), the expression flow alone.
edit fig6 "$fit" "$franck" "$f6" --alpha 2 --neutral-frame 2376 --band 0
grep -q ": 0 of 160 show another source position" "$out/fig6/retime.log" ||
  { echo "paper_figures: error: the Fig. 6 retime moved frames ($out/fig6/retime.log)" >&2; exit 1; }
"$mien" shape render --fit "$fit" --frame "$f6" -o "$out/fig6/shape-original.png" --yaw 15 --width 240 --height 300
"$mien" shape render --retime "$out/fig6/retime.json" --frame "$f6" -o "$out/fig6/shape-edited.png" --yaw 15 \
  --width 240 --height 300
"$python" "$figure_tools/flow_figure.py" -o "$figures/fig6-franck-flow.png" --frame "$f6" \
  --original "$(printf '%s/footage/franck/franck.%04d.exr' "$cache" "$f6")" \
  --edited "$(printf '%s/fig6/edited.%04d.exr' "$out" "$f6")" --flow "$(printf '%s/fig6/flow.%04d.exr' "$out" "$f6")" \
  --shape-original "$out/fig6/shape-original.png" --shape-edited "$out/fig6/shape-edited.png" --crop "$franck_crop"

echo "== Fig. 7: replacing the smile through a chosen key frame"
# The whole smile (strength above -0.4 from 2410 to 2520) marked; key frame 2392, a resting face.
mkdir -p "$out/fig7"
cat >"$out/fig7/edit.json" <<'JSON'
{"schema": "mien.edit", "version": 1,
 "edits": [{"type": "replace", "frames": "2410-2525", "key_frame": 2392}]}
JSON
f7=2392,2420,2445,2468,2495,2520
# The defaults (band 50, 6-frame steps) cannot leave a 115-frame section: the map is dragged
# across the smile (docs/paper-figures.md). A band and steps as long as the section let DTW
# hold the resting frames before it and cut once past the smile, as the paper's map does.
edit fig7 "$fit" "$franck" "$f7" --edit "$out/fig7/edit.json" --retime paper --band 120 --max-step 100 \
  --plot "$figures/fig7-franck-replace-curves.png"
sheet -o "$figures/fig7-franck-replace.png" --frames "$f7" --crop "$franck_crop" --width 8 \
  --row "original=$franck" --row "replaced=$out/fig7/edited.####.exr" \
  --title "franck 2410-2525 replaced through key frame 2392 (first column, outside the range)"

echo "== Fig. 8: the identity toward a training identity's chin"
# By the chin-to-face width ratio (mien shape jaw) franck's fitted identity already has a wider
# chin than every training identity, so the paper's recipe toward the widest narrows it; the
# second edit goes the other way, away from the narrowest (alpha -0.5), which widens it.
"$mien" shape jaw --fit "$fit" >"$out/jaw.txt"
widest=$(awk '$1 ~ /^[0-9]+$/ && (best == "" || $4 > best) {best = $4; id = $1} END {print id}' "$out/jaw.txt")
narrowest=$(awk '$1 ~ /^[0-9]+$/ && (best == "" || $4 < best) {best = $4; id = $1} END {print id}' "$out/jaw.txt")
f8=2376,2449,2490,2535
identity_edit() { # NAME ALPHA IDENTITY
  mkdir -p "$out/$1"
  printf '{"schema": "mien.edit", "version": 1, "edits": [{"type": "identity", "alpha": %s, "training_identity": %s}]}\n' \
    "$2" "$3" >"$out/$1/edit.json"
  edit "$1" "$fit" "$franck" "$f8" --edit "$out/$1/edit.json"
  for f in ${f8//,/ }; do
    "$mien" shape render --retime "$out/$1/retime.json" --frame "$f" -o "$(printf '%s/%s/shape.%04d.png' "$out" "$1" "$f")" \
      --width 200 --height 250
  done
  "$mien" shape jaw --fit "$fit" --retime "$out/$1/retime.json" | awk -v n="$1" '$1 == "edit" {print n ": chin/face " $4}'
}
mkdir -p "$out/fig8"
for f in ${f8//,/ }; do
  "$mien" shape render --fit "$fit" --frame "$f" -o "$(printf '%s/fig8/shape.%04d.png' "$out" "$f")" --width 200 --height 250
done
awk '$1 == "fit" {print "fit: chin/face " $4}' "$out/jaw.txt"
identity_edit fig8-toward "0.5" "$widest"
identity_edit fig8-away "-0.5" "$narrowest"
sheet -o "$figures/fig8-franck-identity.png" --frames "$f8" --crop "$franck_crop" --width 6.5 \
  --row "fitted shape=$out/fig8/shape.####.png" --row "original=$franck" \
  --row "toward $widest=$out/fig8-toward/edited.####.exr" --row "shape=$out/fig8-toward/shape.####.png" \
  --row "away from $narrowest=$out/fig8-away/edited.####.exr" --row "shape=$out/fig8-away/shape.####.png" \
  --title "identity: 0.5 toward training identity $widest (widest chin) / 0.5 away from $narrowest (narrowest)"

echo "== Fig. 10 / Fig. 1: the smile suppressed (alpha 0.4) and magnified (alpha 1.6)"
f10=2376,2410,2430,2449,2470,2500
edit fig10-down "$fit" "$franck" "$f10" --alpha 0.4 --neutral-frame 2376
edit fig10-up "$fit" "$franck" "$f10" --alpha 1.6 --neutral-frame 2376
sheet -o "$figures/fig10-franck-smile.png" --frames "$f10" --crop "$franck_crop" --width 8 \
  --row "alpha 0.4=$out/fig10-down/edited.####.exr" --row "original=$franck" \
  --row "alpha 1.6=$out/fig10-up/edited.####.exr" --title "franck's smile suppressed and magnified (Eq. 25 about frame 2376)"

echo "== Fig. 10, another expression: cap12's open mouth (jawOpen) suppressed and magnified"
# mien expressions finds it: jawOpen peaks at frame 294, above half-way over 285-300.
f10b=276,282,288,292,296,300
edit fig10-cap12-down "$cap12_fit" "$cap12" "$f10b" --alpha 0.4 --components jawOpen --frames 260-300
edit fig10-cap12-up "$cap12_fit" "$cap12" "$f10b" --alpha 1.8 --components jawOpen --frames 260-300
sheet -o "$figures/fig10-cap12-mouth.png" --frames "$f10b" --crop "$cap12_crop" --width 7.5 \
  --row "alpha 0.4=$out/fig10-cap12-down/edited.####.exr" --row "original=$cap12" \
  --row "alpha 1.8=$out/fig10-cap12-up/edited.####.exr" \
  --title "cap12's open mouth (jawOpen, frames 260-300) suppressed and magnified"

echo "== Fig. 9: the three fits on frames 10, 20, 30, 40 of the smile's 46 frames (2420-2465)"
f9=2429,2439,2449,2459
rows=()
for method in per_frame first_frame_identity joint; do
  method_fit=$fit
  if [[ $method != joint ]]; then
    method_fit=$out/franck.$method.fit.json
    "$mien" fit --landmarks "$franck_track" --model default --method "$method" --out "$method_fit" --quiet >/dev/null
  fi
  mkdir -p "$out/fig9"
  "$mien" overlay --fit "$method_fit" "$franck" "$f9" --region "$franck_crop" --zoom 3 \
    -o "$out/fig9/$method.####.png" >/dev/null
  rows+=(--row "${method//_/ }=$out/fig9/$method.####.png=$(residual_labels "$method_fit" "$f9")")
done
sheet -o "$figures/fig9-franck-fits.png" --frames "$f9" --width 6.5 "${rows[@]}" \
  --title "three fits of franck 2376-2535; under each frame its RMS landmark residual"

echo "== Fig. 2: contour correspondences on a frontal and a turned frame"
# The least and the most turned frames of the smile by the joint fit's yaw: 2513 (3°), 2530 (11°).
f2=2513,2530
mkdir -p "$out/fig2"
"$mien" overlay --fit "$fit" "$franck" "$f2" --region "$franck_crop" --zoom 3 -o "$out/fig2/contours.####.png" >/dev/null
sheet -o "$figures/fig2-franck-contours.png" --frames "$f2" --width 6 \
  --row "joint fit=$out/fig2/contours.####.png=$(residual_labels "$fit" "$f2")" \
  --title "joint fit: residuals (red), vertices (blue), contour matches (orange)"

echo
echo "paper_figures: wrote $(ls "$figures"/*.png | wc -l) figures to $figures in $((SECONDS - start)) s"
du -ch "$figures"/*.png | tail -1
