#!/usr/bin/env bash
# The tree keeps its layers (docs/architecture.md): each area of core includes only the areas
# below it, core includes no OFX header and nothing of tools/ or plugins/ and starts no
# process, every public header sits in an area, and plugins/ never includes tools/. A failure names the file, the line and
# the rule it breaks.
#
#   layering_test.sh REPO
set -uo pipefail
repo=${1:?usage: layering_test.sh REPO}
cd "$repo" || exit 2

# area: the areas it may include (besides itself). The order is the architecture's.
declare -A allowed=(
  [base]=""
  [image]="base"
  [model]="base"
  [sidecar]="base image model"
  [track]="base image model sidecar"
  [fit]="base image model sidecar"
  [edit]="base image model sidecar"
  [pixels]="base image model sidecar"
  [stage]="base image model sidecar track fit edit pixels"
  [review]="base image model sidecar track fit edit pixels"
)

failures=0
fail() { echo "layering_test: $1" >&2; failures=$((failures + 1)); }

# Every public header and source sits in a known area.
while IFS= read -r file; do
  area=${file#core/include/mien/}
  area=${area#core/src/}
  [[ $area == */* ]] || { fail "$file: not in an area folder"; continue; }
  area=${area%%/*}
  [[ -v allowed[$area] ]] || fail "$file: '$area' is not an area (add it to docs/architecture.md and here)"
done < <(find core/include/mien core/src -type f -name '*.[ch]pp' | sort)

# Includes between areas: public (mien/AREA/...) and private (AREA/... inside core/src).
while IFS=: read -r file line text; do
  area=${file#core/include/mien/}
  area=${area#core/src/}
  area=${area%%/*}
  included=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*["<](mien\/)?([a-z_0-9]+)\/.*/\2/' <<<"$text")
  [[ $included == "$area" ]] && continue
  case " ${allowed[$area]:-} " in
    *" $included "*) ;;
    *) fail "$file:$line: area '$area' may not include '$included' ($text)" ;;
  esac
done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*["<](mien/)?[a-z_0-9]+/' core/include core/src |
  grep -vE '["<](mien/)?(Eigen|opencv2|OpenImageIO|nlohmann|ceres|dlib|gtest|gmock|sys|glog|unsupported)/')

while IFS= read -r hit; do fail "$hit: core includes an OFX header"; done \
  < <(grep -rnE '^#include ["<](ofx|mien/ofx/)' core)
# Core starts no process (converting a clip with ffmpeg is the command line's: tools/mien).
while IFS= read -r hit; do fail "$hit: core starts a process"; done \
  < <(grep -rnE '\b(posix_spawnp?|popen|v?fork|exec(l|lp|le|v|vp|vpe|ve)|system)\s*\(' core)
# Core never reaches into the front ends, and the plug-ins never into the command line.
while IFS= read -r hit; do fail "$hit: core includes a front end's header"; done \
  < <(grep -rnE '^#include "(arguments|command|progress|frame_pool|model_path|node_setup)\.hpp"' core)
while IFS= read -r hit; do fail "$hit: a plug-in includes the command line's code"; done \
  < <(grep -rnE '^#include ".*tools/' plugins)

if ((failures > 0)); then
  echo "layering_test: $failures rule(s) broken" >&2
  exit 1
fi
echo "layering_test: $(find core/src core/include/mien -type f -name '*.[ch]pp' | wc -l) files of core keep their layers"
