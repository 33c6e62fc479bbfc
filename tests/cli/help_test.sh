#!/usr/bin/env bash
# `mien <command> --help` and `mien <command> <sub-command> --help` answer for every command
# `mien help` lists and every sub-command its usage names: exit 0, the command's usage on
# stdout, nothing on stderr. `-h` is the same, also after other options; an unknown option is
# still refused (exit 1, naming it).
#
#   help_test.sh MIEN
set -uo pipefail
mien=${1:?usage: help_test.sh MIEN}
source "$(dirname "$0")/../support/shell_checks.sh"

commands=$("$mien" help | sed -n 's/^  \([a-z]*\) .*/\1/p')
[[ $(wc -w <<<"$commands") -ge 14 ]] || fail "mien help lists $(wc -w <<<"$commands") commands: $commands"

answers_help() {  # words...: the command line before --help
  local out err status
  out=$("$mien" "$@" 2>"$scratch/err"); status=$?
  err=$(cat "$scratch/err")
  [[ $status == 0 ]] || fail "mien $* exits $status: $err"
  [[ -z $err ]] || fail "mien $* writes to stderr: $err"
  grep -q "mien $1" <<<"$out" || fail "mien $* does not print the usage of mien $1: $out"
}

checked=0
for command in $commands; do
  answers_help "$command" --help
  answers_help "$command" -h
  checked=$((checked + 2))
  # Sub-commands: the words after `mien COMMAND` in its usage lines that are not placeholders.
  subs=$("$mien" "$command" --help | sed -n "s/^\(usage:\)\? *mien $command \([a-z][a-z-]*\)\b.*/\2/p" | sort -u)
  for sub in $subs; do
    answers_help "$command" "$sub" --help
    checked=$((checked + 1))
  done
done
# After other options, as a user adds it to a line that failed.
answers_help fit --landmarks nothing.json --help
answers_help seq convert clip.mov -h

# Help is not a catch-all: an unknown option is still refused naming it.
"$mien" fit --landmarks x.json --hepl >/dev/null 2>"$scratch/err" && fail "--hepl accepted"
grep -q -- "--hepl" "$scratch/err" || fail "the refusal does not name --hepl: $(cat "$scratch/err")"

((failures == 0)) && echo "help_test: $checked help requests answered"
exit $((failures > 0))
