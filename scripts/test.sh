#!/usr/bin/env bash
# The test command of the README: sets a fresh Debian 12 machine up (packages, data),
# builds, and runs every test suite with ctest. CI runs exactly this (.ci/run).
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
start=$SECONDS

bash "$repo_root/scripts/setup-deps.sh"
# The tests need the first 300 frames of the footage only; that keeps CI fast.
bash "$repo_root/scripts/fetch-data.sh" --frames 1-300
bash "$repo_root/scripts/build.sh"
bash "$repo_root/scripts/build-model.sh"

# The build for older farm nodes (README, "CPU level") must keep compiling: the command line
# at plain x86-64, without tests, in its own tree.
MIEN_BUILD_DIR="${MIEN_BUILD_DIR:-$repo_root/build}-x86-64" bash "$repo_root/scripts/build.sh" \
  -DMIEN_X86_LEVEL=x86-64 -DMIEN_BUILD_TESTS=OFF -DMIEN_BUILD_BENCH=OFF

# Every parser's libFuzzer target, for a bounded time each (MIEN_FUZZ_SECONDS). 30 s each
# keeps the whole CI under 60 minutes on 2 cores now that the TSan step and the node-graph
# suites run too; longer runs locally with scripts/fuzz.sh.
bash "$repo_root/scripts/fuzz.sh" "${MIEN_FUZZ_SECONDS:-30}"
echo "test.sh: setup, build and fuzzing took $((SECONDS - start)) s; now the test suites"

# The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer, in its own tree
# (a report aborts the test that hit it: -fno-sanitize-recover=all). Measured on 2 cores: about
# 12 minutes to build, 5 to run. Its log is kept; the plain run's summary closes the output.
asan_dir="${MIEN_BUILD_DIR:-$repo_root/build}-asan"
MIEN_BUILD_DIR="$asan_dir" bash "$repo_root/scripts/build.sh" -DMIEN_SANITIZE=address,undefined -DMIEN_BUILD_BENCH=OFF
(cd "$asan_dir" && ctest --output-on-failure -j "${MIEN_JOBS:-$(nproc)}" >"$asan_dir/ctest.log" 2>&1) ||
  { tail -n 80 "$asan_dir/ctest.log"; echo "test.sh: error: a test failed under ASan+UBSan ($asan_dir/ctest.log)" >&2; exit 1; }
echo "test.sh: under ASan+UBSan: $(grep -o '[0-9]*% tests passed.*' "$asan_dir/ctest.log" | tail -n 1)"

# The tests that run code on several threads (ctest label `concurrency`: mien flow and blend
# --threads over the frame pool, mien-render --threads with the multithread suite, the
# sidecar cache) under ThreadSanitizer, in a tree that builds only what they run (target
# concurrency_tests). Every report of every process, the tools the tests start included, is
# logged under tsan-report.*, and any report fails CI, whatever the test made of the exit
# status. tests/tsan.supp holds the reports inside uninstrumented libraries, each with its
# reason; none of ours. Measured on 2 cores under load: 29 min to build (12 CPU-minutes, so
# about 7 on idle cores), 7 to run.
tsan_dir="${MIEN_BUILD_DIR:-$repo_root/build}-tsan"
tsan_start=$SECONDS
MIEN_BUILD_DIR="$tsan_dir" MIEN_BUILD_TYPE=RelWithDebInfo MIEN_BUILD_TARGET=concurrency_tests \
  bash "$repo_root/scripts/build.sh" -DMIEN_SANITIZE=thread -DMIEN_BUILD_BENCH=OFF
rm -f "$tsan_dir"/tsan-report.*
(cd "$tsan_dir" &&
  TSAN_OPTIONS="suppressions=$repo_root/tests/tsan.supp log_path=$tsan_dir/tsan-report second_deadlock_stack=1" \
    ctest -L concurrency --output-on-failure -j "${MIEN_JOBS:-$(nproc)}" >"$tsan_dir/ctest.log" 2>&1) ||
  { tail -n 80 "$tsan_dir/ctest.log"; echo "test.sh: error: a test failed under TSan ($tsan_dir/ctest.log)" >&2; exit 1; }
if compgen -G "$tsan_dir/tsan-report.*" >/dev/null; then
  head -n 60 "$tsan_dir"/tsan-report.*
  echo "test.sh: error: ThreadSanitizer reports ($tsan_dir/tsan-report.*)" >&2
  exit 1
fi
echo "test.sh: under TSan: $(grep -o '[0-9]*% tests passed.*' "$tsan_dir/ctest.log" | tail -n 1)" \
  "($((SECONDS - tsan_start)) s with the build)"

# Last, so that ctest's summary line closes the output.
cd "${MIEN_BUILD_DIR:-$repo_root/build}"
exec ctest --output-on-failure -j "${MIEN_JOBS:-$(nproc)}"
