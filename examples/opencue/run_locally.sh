#!/usr/bin/env bash
# Runs an OpenCue job file on this machine the way a farm would (docs/farm.md): layers in
# the order their LAYER_ON_LAYER dependencies allow, one task per chunk of each layer's
# range, each task's command with cuebot's tokens filled in as cuebot fills them
# (DispatchSupportService.prepareRqdRunFrame), run through /bin/sh from a scratch folder
# (RQD runs a task from its temporary folder) with the job's <env> set. Stops at the first
# task that fails. For trying a job without a farm, and for tests/cli/farm_test.sh.
# Usage: run_locally.sh JOB.xml [--reverse]   (--reverse: each layer's tasks last first,
#        since a farm runs them in any order)
set -euo pipefail
job_file=${1:?usage: run_locally.sh JOB.xml [--reverse]}
order=${2:-}
command -v xmllint >/dev/null || { echo "run_locally: needs xmllint (Debian: libxml2-utils)" >&2; exit 1; }
xpath() { xmllint --nonet --xpath "$1" "$job_file" 2>/dev/null || true; }

job=$(xpath 'string(/spec/job/@name)')
[[ -n "$job" ]] || { echo "run_locally: $job_file: no job in it" >&2; exit 1; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for ((k = 1; k <= $(xpath 'count(/spec/job/env/key)'); k++)); do
  export "$(xpath "string(/spec/job/env/key[$k]/@name)")=$(xpath "string(/spec/job/env/key[$k])")"
done

# An OpenCue frame set of the forms mien farm writes: "7", "1-12", and lists of them.
expand_range() {
  local part
  for part in ${1//,/ }; do
    if [[ $part =~ ^([0-9]+)-([0-9]+)$ ]]; then seq "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}"
    elif [[ $part =~ ^[0-9]+$ ]]; then echo "$part"
    else echo "run_locally: range part '$part': only N and N-M are supported here" >&2; return 1
    fi
  done
}

# Frames as cuebot's FrameSet.framesToFrameRanges writes consecutive runs: "1-5", "7", "1-3,9".
frames_text() {
  local text="" first="" last="" f
  for f in "$@"; do
    if [[ -n "$last" && $f -eq $((last + 1)) ]]; then last=$f; continue; fi
    [[ -n "$first" ]] && text+="${text:+,}$([[ $first == "$last" ]] && echo "$first" || echo "$first-$last")"
    first=$f last=$f
  done
  [[ -n "$first" ]] && text+="${text:+,}$([[ $first == "$last" ]] && echo "$first" || echo "$first-$last")"
  echo "$text"
}

run_layer() {
  local i=$1 name cmd range chunk frames=() starts=() n index start end spec task
  name=$(xpath "string(/spec/job/layers/layer[$i]/@name)")
  cmd=$(xpath "string(/spec/job/layers/layer[$i]/cmd)")
  range=$(xpath "string(/spec/job/layers/layer[$i]/range)")
  chunk=$(xpath "string(/spec/job/layers/layer[$i]/chunk)")
  mapfile -t frames < <(expand_range "$range")
  n=${#frames[@]}
  for ((index = 0; index < n; index += chunk)); do starts+=("$index"); done
  [[ "$order" == --reverse ]] && mapfile -t starts < <(printf '%s\n' "${starts[@]}" | tac)
  for index in "${starts[@]}"; do
    start=${frames[$index]}
    # cuebot's arithmetic, not the range's: #FRAME_END# may lie past the layer's last frame.
    end=$((start + chunk - 1))
    # FrameSet.getChunk as cuebot has it: a chunk that reaches the end of the range stops
    # one frame short of it (a chunk of 1 is the frame itself).
    local stop=$((index + chunk)); ((chunk > 1 && stop > n - 1)) && stop=$((n - 1))
    ((chunk == 1)) && stop=$((index + 1))
    spec=$(frames_text "${frames[@]:index:stop-index}")
    task=$cmd
    task=${task//#ZFRAME#/$(printf %04d "$start")}
    task=${task//#IFRAME#/$start}
    task=${task//#FRAME_START#/$start}
    task=${task//#FRAME_END#/$end}
    task=${task//#FRAME_CHUNK#/$chunk}
    task=${task//#LAYER#/$name}
    task=${task//#JOB#/$job}
    task=${task//#FRAMESPEC#/$spec}
    task=${task//#FRAME#/$(printf %04d "$start")-$name}
    echo "run_locally: task $(printf %04d "$start")-$name: $task"
    (cd "$scratch" && /bin/sh -c "$task") || { echo "run_locally: task $(printf %04d "$start")-$name failed" >&2; return 1; }
  done
}

layers=$(xpath 'count(/spec/job/layers/layer)')
declare -A done_layers=()
while ((${#done_layers[@]} < layers)); do
  progressed=0
  for ((i = 1; i <= layers; i++)); do
    name=$(xpath "string(/spec/job/layers/layer[$i]/@name)")
    [[ -n "${done_layers[$name]:-}" ]] && continue
    ready=1
    for ((d = 1; d <= $(xpath 'count(/spec/depends/depend)'); d++)); do
      [[ $(xpath "string(/spec/depends/depend[$d]/deplayer)") == "$name" ]] || continue
      on=$(xpath "string(/spec/depends/depend[$d]/onlayer)")
      [[ -n "${done_layers[$on]:-}" ]] || ready=0
    done
    ((ready)) || continue
    run_layer "$i"
    done_layers[$name]=1 progressed=1
  done
  ((progressed)) || { echo "run_locally: $job_file: its dependencies form a cycle or name a missing layer" >&2; exit 1; }
done
echo "run_locally: job $job: ${layers} layers done"
