#!/usr/bin/env bash
# Builds the face models from the prepared ICT-FaceKit into $MIEN_CACHE/models/:
#   default.mienmodel   the bilinear model (expressions transferred onto ICT identities, in ICT's
#                       own identity coordinates; docs/model.md), used by default
#   additive.mienmodel  the exact additive embedding of ICT's linear model (a check)
#   additive50.mienmodel  the same with 50 identity modes (the fitting tests)
# Each is rebuilt only when its inputs change: the ICT-FaceKit manifest, the builder's
# source files, or the build options (recorded in a stamp beside the model).
# Needs the `mien` binary (scripts/build.sh) and the data (scripts/fetch-data.sh).
# --default-only builds the default model alone (the main job's; the others are the tests').
set -euo pipefail
default_only=false
case "${1:-}" in
  "") ;;
  --default-only) default_only=true ;;
  *) echo "usage: build-model.sh [--default-only]" >&2; exit 2 ;;
esac
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
mien="${MIEN_BUILD_DIR:-$repo_root/build}/tools/mien"
facekit="$cache/ict-facekit/FaceXModel"
models="$cache/models"
mkdir -p "$models"
[[ -x "$mien" ]] || { echo "build-model: error: $mien not built (run scripts/build.sh)" >&2; exit 1; }
[[ -f "$facekit/.verified" ]] || { echo "build-model: error: no verified ICT-FaceKit in $facekit (run scripts/fetch-data.sh)" >&2; exit 1; }

builder_sources=(core/src/model/builder.cpp core/src/model/ict_identity_model.cpp
  core/src/model/build_parts.hpp core/src/model/deformation_transfer.cpp core/src/model/hosvd.cpp core/src/model/ict_facekit.cpp core/src/model/obj.cpp core/src/model/model_file.cpp core/src/model/face_model.cpp
  core/include/mien/model/builder.hpp tools/mien/model_command.cpp)

build_model() { # name, then the options of `mien model build`
  local name=$1; shift
  local file="$models/$name.mienmodel" stamp="$models/$name.stamp" inputs
  inputs=$( (cat "$repo_root/data/FaceXModel.sha256"; (cd "$repo_root" && cat "${builder_sources[@]}"); echo "$*") |
    sha256sum | cut -d' ' -f1)
  if [[ -f "$file" && -f "$stamp" && "$(cat "$stamp")" == "$inputs" ]]; then
    echo "build-model: $name model up to date: $file"
    return
  fi
  echo "build-model: building the $name model ($*)"
  "$mien" model build --facekit "$facekit" -o "$file" "$@"
  echo "$inputs" >"$stamp"
}

# ICT's first 50 identity modes, fitted from 70 identities (docs/model.md, "The identity floor").
build_model default --layout bilinear --identity-space ict --identity-modes 51 --training-identities 70
$default_only && exit 0
build_model additive --layout additive --identity-modes 100
# The exact model of the fitting tests: ICT with its first 50 identity modes.
build_model additive50 --layout additive --identity-modes 50
