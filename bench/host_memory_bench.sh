#!/usr/bin/env bash
# Peak memory of mien-render against the length of the graph: chains of 1, 10, 100 and 1,000
# Invert nodes (the test plug-in) over one frame, each run's peak resident size and its ratio
# to the one-node chain's in the same run (issue 27: an image is freed once nothing
# downstream needs it, so the ratio stays near 1 while the chain grows 1,000-fold).
# Usage: host_memory_bench.sh MIEN_RENDER PLUGIN_DIR [WIDTHxHEIGHT]   (default 360x288)
set -euo pipefail
render=$(realpath "$1") plugins=$(realpath "$2") size=${3:-360x288}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
oiiotool --pattern noise:type=uniform "$size" 4 -d float -o "$work/plate.0001.exr"
chain() {
  local n=$1 k nodes="{\"name\": \"n0\", \"read\": \"$work/plate.####.exr\"}"
  for ((k = 1; k <= n; ++k)); do
    nodes+=", {\"name\": \"n$k\", \"plugin\": \"org.mien.test.Invert\", \"inputs\": {\"Source\": \"n$((k - 1))\"}}"
  done
  nodes+=", {\"name\": \"out\", \"write\": \"$work/out$n.####.exr\", \"input\": \"n$n\"}"
  printf '{"schema": "mien-render-graph", "version": 1, "frames": "1", "nodes": [%s]}\n' "$nodes" >"$work/chain$n.json"
}
# Peak resident size of one run, in MB (getrusage of the child).
peak_mb() {
  python3 - "$@" <<'PY'
import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
print("%.0f" % (resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024))
PY
}
printf '%-10s %10s %8s\n' nodes "peak MB" ratio
base=""
for n in 1 10 100 1000; do
  chain "$n"
  mb=$(OFX_PLUGIN_PATH= peak_mb "$render" --plugin-path "$plugins" "$work/chain$n.json" --threads 1)
  base=${base:-$mb}
  printf '%-10s %10s %8s\n' "$n" "$mb" "$(python3 -c "print('%.2fx' % ($mb / $base))")"
done
