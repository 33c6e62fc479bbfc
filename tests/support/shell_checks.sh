# Sourced by the shell tests (tests/*.sh, tests/ofx/*.sh): a scratch folder removed when the
# test exits, and the checks they share. After it:
#   $scratch             the folder;  $failures  how many checks failed so far
#   fail MESSAGE         prints "FAIL: MESSAGE" and counts it; the test goes on
#   step COMMAND...      runs a command that must succeed: else prints its output and stops
#   same_pixels A B      true when the two images hold the same values (idiff, no tolerance)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
step() { "$@" >"$scratch/log" 2>&1 || { echo "FAIL: $*: $(cat "$scratch/log")"; exit 1; }; }
same_pixels() { idiff -q -fail 0 -failpercent 0 -warn 0 "$1" "$2" >/dev/null 2>&1; }
