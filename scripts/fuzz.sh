#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs each parser's
# fuzzer for a bounded time on its seed corpus (fuzz/corpus/<name>/; the model reader's
# seeds are binary and written by the real model writer, fuzz/model_fuzz_seeds.cpp, into
# build-fuzz/seeds/model/). Any crash, sanitizer report, leak or exception other than
# mien::Error fails the run; the input that caused it is left in build-fuzz/ (crash-*).
# Usage: fuzz.sh [SECONDS per target, default 50; CI gives each 30]
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-50}
build="$repo_root/build-fuzz"
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not installed; skipping the fuzzers" >&2
  exit 0
fi
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$repo_root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMIEN_FUZZ=ON -DMIEN_BUILD_TESTS=OFF -DMIEN_BUILD_BENCH=OFF -DMIEN_SANITIZE=address,undefined \
  >"$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j "${MIEN_JOBS:-$(nproc)}" --target pts_fuzz landmarks_fuzz fit_fuzz retime_fuzz edit_fuzz \
  model_fuzz model_fuzz_seeds
rm -rf "$build/seeds/model" && mkdir -p "$build/seeds/model"
"$build/fuzz/model_fuzz_seeds" "$build/seeds/model"

failures=0
targets=(pts landmarks fit retime edit model)
for name in "${targets[@]}"; do
  corpus="$build/corpus/$name"  # grows across runs; the committed seeds stay as they are
  seeds="$repo_root/fuzz/corpus/$name"
  [[ $name == model ]] && seeds="$build/seeds/model"
  mkdir -p "$corpus"
  echo "fuzz: $name for ${seconds}s"
  if ! (cd "$build" && "./fuzz/${name}_fuzz" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 "$corpus" "$seeds" \
        >"$build/$name.log" 2>&1); then
    echo "fuzz: $name FAILED:" >&2
    tail -40 "$build/$name.log" >&2
    failures=$((failures + 1))
  else
    grep -E '^stat::number_of_executed_units|^stat::new_units_added' "$build/$name.log" | tr '\n' ' '
    echo
  fi
done
((failures == 0)) || { echo "fuzz: $failures target(s) failed" >&2; exit 1; }
echo "fuzz: ${#targets[@]} targets ran ${seconds}s each without a failure"
