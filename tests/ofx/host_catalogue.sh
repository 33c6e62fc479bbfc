#!/usr/bin/env bash
# The bad-input catalogue of the headless host (issue 27): each case runs mien-render on a bad
# graph, frame or plug-in binary and asserts its exit status, a fragment of its message, and
# that every file that existed before is unchanged (as tests/cli/bad_input_catalogue.sh does
# for the command line). Renders that may succeed write under fresh/, which the comparison
# leaves out. Needs no data: the frames are made here with oiiotool, the plug-ins are the
# build's test plug-ins and broken binaries compiled here.
# Usage: host_catalogue.sh MIEN_RENDER PLUGIN_DIR
set -uo pipefail
render=$(realpath "$1") plugins=$(realpath "$2")
here=$(dirname "$(realpath "$0")")
work=$(mktemp -d "${TMPDIR:-/tmp}/mien-host-catalogue-XXXXXX")
cd "$work" || exit 1

source "$here/../support/catalogue_checks.sh"

catalogue_host "$render" "$plugins"
trap 'rm -rf "$work" "$bin"' EXIT

# Frames: an 8x6 plate of three frames, one of another size, one not an EXR, one whose data
# window lies outside its display window.
mkdir -p plate odd fresh
for f in 1 2 3; do
  oiiotool --pattern fill:topleft=0.1,0.2,0.3,1:topright=0.9,0.1,0.5,1:bottomleft=0.2,0.8,0.4,1:bottomright=0.6,0.6,0.1,1 \
    8x6 4 -d float -o "plate/p.000$f.exr" || exit 1
done
oiiotool --create 16x12 4 -d float -o odd/size.0001.exr && cp plate/p.0001.exr odd/size.0002.exr
cp plate/p.0001.exr odd/text.0001.exr && echo "not an image" >odd/text.0002.exr
oiiotool --create 8x6 4 --origin +100+100 --fullsize 8x6+0+0 -d float -o odd/unseen.0001.exr
cp plate/p.0001.exr odd/hole.0001.exr && cp plate/p.0001.exr odd/hole.0003.exr

# graph NAME FRAMES NODES...: a graph file of those node objects.
graph() {
  local name=$1 frames=$2
  shift 2
  local IFS=,
  printf '{"schema": "mien-render-graph", "version": 1, "frames": "%s", "nodes": [%s]}\n' "$frames" "$*" >"$name"
}
read_plate() { printf '{"name": "plate", "read": "%s"}' "${1:-plate/p.####.exr}"; }
write_to() { printf '{"name": "out", "write": "%s", "input": "%s"}' "$1" "${2:-plate}"; }
effect() { printf '{"name": "%s", "plugin": "%s", "inputs": {"Source": "%s"}%s}' "$1" "$2" "$3" "${4:+, \"params\": $4}"; }
# A chain of N Invert nodes after the plate.
chain() {
  local n=$1 k nodes
  nodes=$(read_plate)
  for ((k = 1; k <= n; ++k)); do
    nodes+=",{\"name\": \"n$k\", \"plugin\": \"org.mien.test.Invert\", \"inputs\": {\"Source\": \"$([[ $k == 1 ]] && echo plate || echo n$((k - 1)))\"}}"
  done
  nodes+=",$(write_to "fresh/chain$n.####.exr" "n$n")"
  printf '{"schema": "mien-render-graph", "version": 1, "frames": "1", "nodes": [%s]}\n' "$nodes"
}
nest() { printf "%${1}s" | tr ' ' '['; printf "%${1}s" | tr ' ' ']'; }

# --- The graph file (item 8: nesting and depth bounded, no recursion a file sets) -----------
graph ok.json 1-3 "$(read_plate)" "$(write_to 'fresh/copy.####.exr')"
# The document's root is level 1; a parameter's list inside a node of "nodes" starts at 4.
printf '{"schema": "mien-render-graph", "version": 1, "frames": "1", "nodes": [%s, %s, {"name": "x", "plugin": "org.mien.test.Invert", "inputs": {"Source": "plate"}, "params": {"p": %s}}]}\n' \
  "$(read_plate)" "$(write_to fresh/n.####.exr x)" "$(nest 60)" >nest64.json
printf '{"schema": "mien-render-graph", "version": 1, "frames": "1", "nodes": [%s, %s, {"name": "x", "plugin": "org.mien.test.Invert", "inputs": {"Source": "plate"}, "params": {"p": %s}}]}\n' \
  "$(read_plate)" "$(write_to fresh/n.####.exr x)" "$(nest 61)" >nest65.json
nest 300000 >nest300000.json
expect "graph nested 64 levels deep: read, then refused for its parameter" 1 "node 'x' ... parameter 'p'" host nest64.json
expect "graph nested 65 levels deep" 1 "nest65.json: nests objects and lists deeper than 64 levels" host nest65.json
expect "graph nested 300,000 levels deep" 1 "nests objects and lists deeper than 64 levels" host nest300000.json
chain 1001 >chain1001.json
expect "chain of 1,001 effects" 1 "node 'n1001': lies more than 1000 nodes downstream of a read node" host chain1001.json
chain 1000 >chain1000.json
expect "chain of 1,000 effects renders" 0 "" host chain1000.json --threads 1
idiff -q -fail 1e-6 -failpercent 0 -warn 1e-6 fresh/chain1000.0001.exr plate/p.0001.exr >/dev/null 2>&1 ||
  fail "chain of 1,000 effects" "1,000 inversions are not the plate (within 1e-6: 1 - (1 - x) rounds)"
printf '{"schema": "mien-render-graph", "version": 1, "frames": "1", "nodes": [%s, %s, %s]}\n' "$(read_plate)" \
  "$(effect a org.mien.test.Invert b)" "$(effect b org.mien.test.Invert a),$(write_to fresh/c.####.exr a)" >cycle.json
expect "cycle" 1 "is part of a cycle" host cycle.json
graph unknown.json 1 "$(read_plate)" "$(effect x org.mien.nope plate)" "$(write_to fresh/u.####.exr x)"
expect "unknown plug-in" 1 "node 'x': no plug-in 'org.mien.nope' on the plug-in path" host unknown.json
mkdir -p folder.json
expect "graph file that is a folder" 1 "folder.json: is a folder, not a graph file" host folder.json
expect "graph name not UTF-8" 2 "('g\xff\xfe.json') is not UTF-8 text" host $'g\xff\xfe.json'

# --- Flags (items 6, 12) ---------------------------------------------------------------------
expect "--frames empty" 2 "--frames" host ok.json --frames ''
expect "--proxy nan" 2 "--proxy takes 1, 0.5, 0.25 or another 1/N" host ok.json --proxy nan
expect "--proxy 1e-300" 2 "--proxy" host ok.json --proxy 1e-300
expect "--tile 0x64" 2 "--tile takes WxH" host ok.json --tile 0x64
expect "--threads 0" 2 "--threads" host ok.json --threads 0

# --- Outputs over inputs (items 1, 6) --------------------------------------------------------
graph over.json 1-3 "$(read_plate)" "$(write_to 'plate/p.####.exr')"
expect "write node over its read node" 1 "write node 'out': plate/p.0001.exr is also an input of this command: refusing to overwrite it" host over.json
graph spelt.json 1-3 "$(read_plate)" "$(write_to './plate/../plate/p.####.exr')"
expect "write node over its read node, spelt ./plate/../plate" 1 "is the same file as the input 'plate/p.0001.exr': refusing to overwrite an input" host spelt.json
ln -s plate linked
graph linked.json 1-3 "$(read_plate)" "$(write_to 'linked/p.####.exr')"
expect "write node over its read node through a symlinked folder" 1 "linked/p.0001.exr is the same file as the input 'plate/p.0001.exr'" host linked.json
graph twice.json 1-3 "$(read_plate)" "$(write_to 'fresh/t.####.exr')" \
  '{"name": "out2", "write": "fresh/t.####.exr", "input": "plate"}'
expect "two write nodes, one pattern" 1 "is also written by write node" host twice.json

# --- Frames (items 5, 16) ---------------------------------------------------------------------
graph size.json 1-2 "$(read_plate odd/size.####.exr)" "$(write_to 'fresh/s.####.exr')"
expect "a frame of another size" 1 "odd/size.0002.exr ... one read node is one shot" host size.json
graph text.json 1-2 "$(read_plate odd/text.####.exr)" "$(write_to 'fresh/x.####.exr')"
expect "a frame that is not an image" 1 "odd/text.0002.exr" host text.json
graph hole.json 1-3 "$(read_plate odd/hole.####.exr)" "$(write_to 'fresh/h.####.exr')"
expect "a frame missing inside the sequence" 1 "odd/hole.0002.exr" host hole.json
graph unseen.json 1 "$(read_plate odd/unseen.####.exr)" "$(effect x org.mien.test.Invert plate)" "$(write_to 'fresh/v.####.exr' x)"
expect "a data window outside the display window: rendered, with a warning" 0 \
  "odd/unseen.0001.exr: its data window lies entirely outside its display window" host unseen.json

# The channels of a plate (item 5): RGB-only frames stay RGB, and layers an OFX graph does not
# carry (Z, diffuse.R/G/B) pass around it, as `mien blend` keeps them.
oiiotool --pattern fill:color=0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8 8x6 8 --chnames R,G,B,A,Z,diffuse.R,diffuse.G,diffuse.B \
  -d float -o odd/layers.0001.exr
oiiotool --pattern fill:color=0.1,0.2,0.3 8x6 3 -d float -o odd/rgb.0001.exr
channels_of() { oiiotool --info -v "$1" | sed -n 's/^ *channel list: //p'; }
for plate in layers rgb; do
  graph "$plate.json" 1 "$(read_plate "odd/$plate.####.exr")" "$(effect x org.mien.test.Invert plate)" \
    "$(write_to "fresh/$plate.####.exr" x)"
  expect "a plate's channels ($plate)" 0 "" host "$plate.json"
done
[[ $(channels_of fresh/layers.0001.exr) == "R, G, B, A, Z, diffuse.R, diffuse.G, diffuse.B" ]] ||
  fail "a plate's layers" "written as $(channels_of fresh/layers.0001.exr)"
oiiotool fresh/layers.0001.exr --ch Z,diffuse.R --printstats | grep -q "Avg: 0.500000 0.600000" ||
  fail "a plate's layers" "Z and diffuse.R are not the plate's: $(oiiotool fresh/layers.0001.exr --ch Z,diffuse.R --printstats | grep Avg)"
[[ $(channels_of fresh/rgb.0001.exr) == "R, G, B" ]] || fail "an RGB-only plate" "written as $(channels_of fresh/rgb.0001.exr)"

# --- Regions of definition a plug-in states (item 12) -----------------------------------------
faults=("" "(0, 0)-(nan, 6) is not a finite rectangle" "is 60000 x 60000 pixels, larger than this host renders"
  "is 1000000008 x 6 pixels, larger than this host renders" "(8, 0)-(0, 6) is inverted" "lies beyond 2^30 pixels")
for fault in 1 2 3 4 5; do
  graph "rod$fault.json" 1 "$(read_plate)" "$(effect shift org.mien.test.Shift plate "{\"region_fault\": $fault}")" \
    "$(write_to "fresh/r$fault.####.exr" shift)"
  expect "region of definition fault $fault" 1 "frame 1: node 'shift' ... ${faults[fault]}" host "rod$fault.json"
done

# --- Plug-in binaries (item 9): listed in a child process, skipped with the reason ------------
cc=${CC:-cc}
bad_bundle() {
  local name=$1 source=$2 folder="bad/$1.ofx.bundle/Contents/Linux-x86-64"
  mkdir -p "$folder" && printf '%s\n' "$source" >"$name.c" &&
    "$cc" -shared -fPIC -o "$folder/$name.ofx" "$name.c" || fail "bundle $name" "does not compile"
}
bad_bundle wild 'int OfxGetNumberOfPlugins(void) { return 1; } void* OfxGetPlugin(int i) { return (void*)16; }'
bad_bundle huge 'int OfxGetNumberOfPlugins(void) { return 2147483647; } void* OfxGetPlugin(int i) { return 0; }'
bad_bundle loads_crashing '__attribute__((constructor)) static void c(void) { *(volatile int*)0 = 1; }
int OfxGetNumberOfPlugins(void) { return 0; } void* OfxGetPlugin(int i) { return 0; }'
bad_bundle loads_exiting '#include <stdlib.h>
__attribute__((constructor)) static void c(void) { exit(3); }
int OfxGetNumberOfPlugins(void) { return 0; } void* OfxGetPlugin(int i) { return 0; }'
bad_bundle counts_aborting '#include <stdlib.h>
int OfxGetNumberOfPlugins(void) { abort(); } void* OfxGetPlugin(int i) { return 0; }'
mkdir -p bad/text.ofx.bundle/Contents/Linux-x86-64 && echo "text" >bad/text.ofx.bundle/Contents/Linux-x86-64/text.ofx
graph invert.json 1-3 "$(read_plate)" "$(effect x org.mien.test.Invert plate)" "$(write_to 'fresh/i.####.exr' x)"
printf '#!/bin/sh\nexec host --plugin-path "%s" "$@"\n' "$work/bad" >"$bin/badhost"
chmod +x "$bin/badhost"
expect "a binary whose OfxGetPlugin is a wild pointer: the render goes on" 0 "" badhost invert.json
expect "--list: the wild pointer" 0 "wild.ofx: crashed (SIGSEGV) while it was opened or listed its plug-ins" badhost --list
expect "--list: INT_MAX plug-ins" 0 "huge.ofx: OfxGetNumberOfPlugins says 2147483647 plug-ins (this host takes 0 to 4096)" badhost --list
expect "--list: a binary crashing as it loads" 0 "loads_crashing.ofx: crashed (SIGSEGV)" badhost --list
expect "--list: a binary calling exit() as it loads" 0 "loads_exiting.ofx: ended the process (it called exit())" badhost --list
expect "--list: a count that aborts" 0 "counts_aborting.ofx: crashed (SIGABRT)" badhost --list
expect "--list: a text file as a binary" 0 "text.ofx: cannot open" badhost --list
expect "--list: the good plug-ins are listed beside the bad" 0 "org.mien.test.Invert 1.0" badhost --list
graph nope.json 1 "$(read_plate)" "$(effect x org.mien.nope plate)" "$(write_to 'fresh/n.####.exr' x)"
expect "an unknown plug-in names the skipped binaries" 1 \
  "no plug-in 'org.mien.nope' on the plug-in path ... binaries or plug-ins there were skipped: --list says why" badhost nope.json

echo "$passed passed, $failures failed"
[[ $failures == 0 ]]
