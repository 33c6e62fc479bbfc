#!/usr/bin/env bash
# Tracks the demo footage (franck, cap12_edit) with `mien track` into
#   $MIEN_CACHE/tracks/<clip>.landmarks.json
# Re-tracks only when the frames asked for, the tracker's sources or the predictor change.
# Usage: track-footage.sh [--frames FIRST-LAST] [--clip NAME]
#   --frames  default: every converted frame
#   --clip    franck or cap12_edit (default: both)
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
mien="${MIEN_BUILD_DIR:-$repo_root/build}/tools/mien"
frames=""
clips=(franck cap12_edit)
while (($#)); do
  case "$1" in
    --frames) frames=$2; shift 2 ;;
    --clip) clips=("$2"); shift 2 ;;
    *) echo "track-footage: error: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ -x "$mien" ]] || { echo "track-footage: error: $mien not built (run scripts/build.sh)" >&2; exit 1; }
mkdir -p "$cache/tracks"

sources=(core/src/track/landmark_tracker.cpp core/include/mien/track/landmark_tracker.hpp tools/mien/track_command.cpp
  core/src/sidecar/landmark_track.cpp)
for clip in "${clips[@]}"; do
  pattern="$cache/footage/$clip/$clip.####.exr"
  track="$cache/tracks/$clip.landmarks.json"
  stamp="$cache/tracks/$clip.stamp"
  inputs=$( (cd "$repo_root" && cat "${sources[@]}"; echo "$frames"; sha256sum /usr/share/dlib/shape_predictor_68_face_landmarks.dat) |
    sha256sum | cut -d' ' -f1)
  if [[ -f "$track" && -f "$stamp" && "$(cat "$stamp")" == "$inputs" ]]; then
    echo "track-footage: $clip track up to date: $track"
    continue
  fi
  "$mien" track "$pattern" $frames -o "$track"
  echo "$inputs" >"$stamp"
done
