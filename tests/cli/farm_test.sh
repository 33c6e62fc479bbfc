#!/usr/bin/env bash
# `mien farm` (docs/farm.md): the OpenCue job it writes for the franck graph on frames 1-12
# is valid against OpenCue's job-spec DTD, has the layers, chunks and dependencies the doc
# states, and run the way a farm runs it (examples/opencue/run_locally.sh: analyse, then
# each chunk's command with cuebot's tokens filled in) gives the frames of one whole
# `mien-render` render, pixel for pixel. Bad input is refused naming the fault.
# Usage: farm_test.sh MIEN MIEN_RENDER PLUGIN_DIR REPO_ROOT
set -uo pipefail
mien=$1 render=$2 plugins=$3 repo=$4
cache=${MIEN_CACHE:-${MIEN_CACHE_DEFAULT:-$HOME/.cache/mien}}
source "$(dirname "$0")/../support/shell_checks.sh"
command -v xmllint >/dev/null || { echo "FAIL: xmllint missing (apt libxml2-utils; scripts/setup-deps.sh)"; exit 1; }

# cuebot resolves the DOCTYPE's URL to its own copy of the DTD; this catalog does the same
# with OpenCue's file in tests/data/opencue, so the DOCTYPE itself is checked too.
cat >"$scratch/catalog.xml" <<XML
<?xml version="1.0"?>
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
  <rewriteSystem systemIdStartString="http://localhost:8080/spcue/dtd/"
                 rewritePrefix="file://$repo/tests/data/opencue/"/>
</catalog>
XML
valid_spec() {
  XML_CATALOG_FILES="$scratch/catalog.xml" xmllint --nonet --noout --valid "$1" 2>&1 &&
    XML_CATALOG_FILES="$scratch/catalog.xml" xmllint --nonet --noout \
      --dtdvalid "$repo/tests/data/opencue/cjsl-1.15.dtd" "$1" 2>&1
}
xpath() { xmllint --nonet --xpath "$2" "$1" 2>/dev/null; }

# --- the graph: examples/franck_smile.graph.json on franck frames 1-12 ---------------------
# Two working folders with the same graph and footage: one for the farm job, one for the
# whole render. The graph's paths are relative to its working folder.
farm_dir="$scratch/farm" whole_dir="$scratch/whole"
for dir in "$farm_dir" "$whole_dir"; do
  mkdir -p "$dir/source"
  for f in $(seq 1 12); do cp "$cache/footage/franck/franck.$(printf %04d "$f").exr" "$dir/source/"; done
  # The graph's range and the frames Track Landmarks tracks, as examples/franck_smile.sh sets them.
  sed -e 's/"frames": "2376-2535"/"frames": "1-12"/' -e 's/"first_frame": 2376/"first_frame": 1/' \
    -e 's/"last_frame": 2535/"last_frame": 12/' "$repo/examples/franck_smile.graph.json" >"$dir/franck.graph.json"
done
graph="$farm_dir/franck.graph.json"
grep -q '"frames": "1-12"' "$graph" && grep -q '"last_frame": 12' "$graph" ||
  { echo "FAIL: could not set the graph's frames to 1-12"; exit 1; }

# --- the job --------------------------------------------------------------------------------
job="$scratch/franck.job.xml"
step "$mien" farm "$graph" --chunk 5 --user mien_test --mien-render "$render" \
  --plugin-path "$plugins" --workdir "$farm_dir" --env "MIEN_CACHE=$cache" -o "$job"
out=$(valid_spec "$job") || fail "the job is not valid against cjsl-1.15.dtd: $out"
sed '0,/<range>[^<]*<\/range>/s///' "$job" >"$scratch/no_range.xml"
valid_spec "$scratch/no_range.xml" >/dev/null && fail "the DTD check accepts a layer without <range>"

layers=$(for i in $(seq 1 "$(xpath "$job" 'count(/spec/job/layers/layer)')"); do
  printf '%s ' "$(xpath "$job" "string(/spec/job/layers/layer[$i]/@name)")"; done)
[[ "$layers" == "analyse render render_2 " ]] || fail "the layers are '$layers', not analyse, render, render_2"
check_layer() {  # NAME RANGE CHUNK COMMAND-SUFFIX
  local at="/spec/job/layers/layer[@name='$1']"
  [[ $(xpath "$job" "string($at/range)") == "$2" ]] || fail "layer $1: range $(xpath "$job" "string($at/range)"), not $2"
  [[ $(xpath "$job" "string($at/chunk)") == "$3" ]] || fail "layer $1: chunk $(xpath "$job" "string($at/chunk)"), not $3"
  [[ $(xpath "$job" "string($at/cmd)") == *"$4" ]] || fail "layer $1: command $(xpath "$job" "string($at/cmd)") does not end in $4"
}
check_layer analyse 1 1 "--press-only"
check_layer render 1-10 5 "--skip-press --frames #FRAME_START#-#FRAME_END#"
check_layer render_2 11-12 2 "--skip-press --frames #FRAME_START#-#FRAME_END#"
for layer in render render_2; do
  at="/spec/depends/depend[deplayer='$layer']"
  [[ $(xpath "$job" "string($at/@type)") == LAYER_ON_LAYER && $(xpath "$job" "string($at/onlayer)") == analyse ]] ||
    fail "layer $layer does not depend on analyse (LAYER_ON_LAYER)"
done

# --- run it as a farm would, and as one whole render ------------------------------------------
bash "$repo/examples/opencue/run_locally.sh" "$job" --reverse >"$scratch/farm.log" 2>&1 ||
  fail "the job failed on this machine: $(tail -5 "$scratch/farm.log")"
# The tasks' frames: each of 1-12 once (cuebot's #FRAME_END# stays inside the graph).
grep -o -- '--frames [0-9]*-[0-9]*' "$scratch/farm.log" | awk '{ split($2, r, "-"); for (f = r[1]; f <= r[2]; ++f) print f }' |
  sort -n >"$scratch/task_frames"
[[ "$(tr '\n' ' ' <"$scratch/task_frames")" == "$(seq -s ' ' 1 12) " ]] ||
  fail "the render tasks render frames $(tr '\n' ' ' <"$scratch/task_frames"), not 1-12 once each"
[[ $(grep -c -- '--press-only' "$scratch/farm.log") == 1 ]] || fail "the analyses did not run exactly once"
(cd "$whole_dir" && "$render" --plugin-path "$plugins" franck.graph.json) >"$scratch/log" 2>&1 ||
  fail "the whole render failed: $(cat "$scratch/log")"
for f in $(seq -f %04g 1 12); do
  [[ -f "$farm_dir/edited/franck_edited.$f.exr" ]] || { fail "the farm job wrote no frame $f"; continue; }
  same_pixels "$farm_dir/edited/franck_edited.$f.exr" "$whole_dir/edited/franck_edited.$f.exr" ||
    fail "frame $f of the farm job differs from the whole render"
done

# --- bad input ----------------------------------------------------------------------------------
echo '{"schema": "something-else"}' >"$scratch/not_a_graph.json"
"$mien" farm "$scratch/not_a_graph.json" --chunk 5 --user mien_test -o "$scratch/x.xml" >"$scratch/log" 2>&1 &&
  fail "a file that is not a graph was accepted"
grep -q "not_a_graph.json: schema: not a mien-render graph" "$scratch/log" || fail "not-a-graph error: $(cat "$scratch/log")"
"$mien" farm "$graph" --user mien_test -o "$scratch/x.xml" >"$scratch/log" 2>&1 && fail "a job without --chunk was written"
grep -q -- "--chunk: is required" "$scratch/log" || fail "missing --chunk error: $(cat "$scratch/log")"
"$mien" farm "$graph" --chunk 0 --user mien_test -o "$scratch/x.xml" >"$scratch/log" 2>&1 && fail "--chunk 0 was accepted"
cp "$graph" "$scratch/graph_before.json"
"$mien" farm "$graph" --chunk 5 --user mien_test -o "$graph" >"$scratch/log" 2>&1 && fail "the job was written over its graph"
cmp -s "$graph" "$scratch/graph_before.json" || fail "the graph changed when given as the output"
"$mien" farm "$graph" --chunk 5 --user mien_test --name "a b" -o "$scratch/x.xml" >"$scratch/log" 2>&1 &&
  fail "a job name OpenCue refuses was accepted"
grep -q "job name 'a b'" "$scratch/log" || fail "bad job name error: $(cat "$scratch/log")"
[[ -e "$scratch/x.xml" ]] && fail "a refused job left a file behind"

if ((failures)); then echo "$failures failures"; exit 1; fi
echo "farm_test: job valid against cjsl-1.15.dtd; 3 layers, 4 tasks; 12 frames equal the whole render"
