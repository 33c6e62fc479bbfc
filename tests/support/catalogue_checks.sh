# Sourced by the bad-input catalogues of the host and the nodes (tests/ofx/*_catalogue.sh),
# run in their scratch folder. After it:
#   expect NAME STATUS FRAGMENT COMMAND...  runs COMMAND (not a shell function: timeout runs
#       it): exit STATUS, FRAGMENT in its output (parts split at " ... ", in order), and every
#       file outside fresh/ unchanged (big/ only by size and kind); prints "ok - NAME" or "not ok - NAME: why". The output
#       stays in $last_output.
#   fail NAME WHY   counts a failure;  $passed, $failures   the counts so far
#   catalogue_host RENDER PLUGINS   makes `host` a command (in $bin, on PATH): mien-render
#       with the bundles under PLUGINS only. The caller removes $bin.
failures=0 passed=0 last_output=""

# Everything under the folder but fresh/ (where renders that may succeed write) and big/ (files
# too large to checksum twice a case, made sparse and never written): kinds, link
# targets, and checksums of regular files (a lock file's content excepted: it records who last
# held it, mien/base/run_lock.hpp).
snapshot() {
  find . -mindepth 1 -path ./fresh -prune -o -printf '%y %p -> %l\n' | sort
  find . \( -path ./fresh -o -path ./big \) -prune -o -type f ! -name '*.mien-lock' -print0 | sort -z |
    xargs -0 -r sha256sum
}
fail() {
  echo "not ok - $1: $2"
  failures=$((failures + 1))
}
# Whether the text holds each part of FRAGMENT split at " ... ", in that order.
holds() {
  local text=$1 rest=$2 part
  while [[ -n $rest ]]; do
    part=${rest%% ... *}
    [[ $text == *"$part"* ]] || return 1
    text=${text#*"$part"}
    [[ $rest == *" ... "* ]] && rest=${rest#*" ... "} || rest=""
  done
}
expect() {
  local name=$1 status=$2 fragment=$3
  shift 3
  local before after output code
  before=$(snapshot)
  # A guard against hangs, not a time limit: under ASan at -O1 on 2 loaded cores, tracking 3
  # frames without a face (each searched upright and turned ±30°, ±60°) took over a minute.
  output=$(timeout 600 "$@" 2>&1)
  code=$?
  last_output=$output
  after=$(snapshot)
  if [[ $code != "$status" ]]; then
    fail "$name" "exit status $code, expected $status; output: ${output:0:2000}"
  elif ! holds "$output" "$fragment"; then
    fail "$name" "the message lacks '$fragment': ${output:0:2000}"
  elif [[ $before != "$after" ]]; then
    fail "$name" "files changed: $(diff <(echo "$before") <(echo "$after") | head -5)"
  else
    echo "ok - $name"
    passed=$((passed + 1))
  fi
}

catalogue_host() {
  bin=$(mktemp -d "${TMPDIR:-/tmp}/mien-catalogue-bin-XXXXXX")  # outside the compared files
  printf '#!/bin/sh\nOFX_PLUGIN_PATH= exec "%s" --plugin-path "%s" "$@"\n' "$1" "$2" >"$bin/host"
  chmod +x "$bin/host"
  PATH=$bin:$PATH
}
