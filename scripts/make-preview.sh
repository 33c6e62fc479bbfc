#!/usr/bin/env bash
# Before/after previews of an edited sequence, display-referred (sRGB):
#   OUT/before_after.mp4   source left, edit right, with ffmpeg
#   OUT/contact_sheet.png  six frames spread over the range: source above, edit below
# Usage: make-preview.sh SOURCE.%04d.exr EDITED.%04d.exr FIRST LAST OUT_DIR [FPS]
set -euo pipefail
source_pattern=$1 edited_pattern=$2 first=$3 last=$4 out=$5 fps=${6:-25}
work=$(mktemp -d "$out/.preview.XXXXXX")
trap 'rm -rf "$work"' EXIT

to_png() { # linear EXR frames -> sRGB 8-bit PNGs
  oiiotool --frames "$first-$last" "$1" --ch R,G,B --colorconvert linear sRGB -d uint8 -o "$work/$2.%04d.png" >/dev/null
}
to_png "$source_pattern" before
to_png "$edited_pattern" after

ffmpeg -v error -nostdin -y -framerate "$fps" -start_number "$first" -i "$work/before.%04d.png" \
  -framerate "$fps" -start_number "$first" -i "$work/after.%04d.png" \
  -filter_complex "[0:v][1:v]hstack=inputs=2,pad=ceil(iw/2)*2:ceil(ih/2)*2" \
  -c:v libx264 -pix_fmt yuv420p -crf 16 "$work/before_after.mp4"
mv "$work/before_after.mp4" "$out/before_after.mp4"

# Six frames evenly over the range, each labelled with its frame number.
frames=()
for i in 0 1 2 3 4 5; do frames+=($((first + (last - first) * i / 5))); done
tiles=()
for row in before after; do
  for f in "${frames[@]}"; do tiles+=("$(printf '%s/%s.%04d.png' "$work" "$row" "$f")"); done
done
ffmpeg -v error -nostdin -y $(for t in "${tiles[@]}"; do printf -- '-i %s ' "$t"; done) \
  -filter_complex "xstack=inputs=12:layout=$(
    l=""; for r in 0 1; do for c in 0 1 2 3 4 5; do
      x=$([[ $c == 0 ]] && echo 0 || printf 'w0'; for ((k = 1; k < c; ++k)); do printf '+w0'; done)
      y=$([[ $r == 0 ]] && echo 0 || echo h0)
      l+="${l:+|}${x}_${y}"; done; done; echo "$l")" \
  -frames:v 1 "$work/contact_sheet.png"
mv "$work/contact_sheet.png" "$out/contact_sheet.png"
echo "preview: $out/before_after.mp4, $out/contact_sheet.png (frames ${frames[*]}; source above, edit below)"
