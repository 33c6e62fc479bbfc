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

# Every parser's libFuzzer target, for a bounded time each (MIEN_FUZZ_SECONDS).
bash "$repo_root/scripts/fuzz.sh" "${MIEN_FUZZ_SECONDS:-60}"
echo "test.sh: setup, build and fuzzing took $((SECONDS - start)) s; now the test suites"

# The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer, in its own tree
# (a report aborts the test that hit it: -fno-sanitize-recover=all). Measured on 2 cores: about
# 12 minutes to build, 5 to run. Its log is kept; the plain run's summary closes the output.
asan_dir="${MIEN_BUILD_DIR:-$repo_root/build}-asan"
MIEN_BUILD_DIR="$asan_dir" bash "$repo_root/scripts/build.sh" -DMIEN_SANITIZE=address,undefined -DMIEN_BUILD_BENCH=OFF
(cd "$asan_dir" && ctest --output-on-failure -j "${MIEN_JOBS:-$(nproc)}" >"$asan_dir/ctest.log" 2>&1) ||
  { tail -n 80 "$asan_dir/ctest.log"; echo "test.sh: error: a test failed under ASan+UBSan ($asan_dir/ctest.log)" >&2; exit 1; }
echo "test.sh: under ASan+UBSan: $(grep -o '[0-9]*% tests passed.*' "$asan_dir/ctest.log" | tail -n 1)"

# Last, so that ctest's summary line closes the output.
cd "${MIEN_BUILD_DIR:-$repo_root/build}"
exec ctest --output-on-failure -j "${MIEN_JOBS:-$(nproc)}"
