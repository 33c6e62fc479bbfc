#!/usr/bin/env bash
# Configures and builds Mien in ./build (Release, Ninja, ccache when present).
# Extra arguments go to CMake's configure step, e.g. -DMIEN_SANITIZE=address,undefined.
# MIEN_BUILD_TARGET builds one target instead of everything (e.g. concurrency_tests).
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${MIEN_BUILD_DIR:-$repo_root/build}
cache=${MIEN_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/mien}
jobs=${MIEN_JOBS:-$(nproc)}

# ccache caches compilations that use precompiled headers (cmake/PrecompiledHeaders.cmake) only
# when told that their time stamps and the headers' macros may be trusted.
export CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}

mkdir -p "$build_dir"
cmake -S "$repo_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${MIEN_BUILD_TYPE:-Release}" \
  -DMIEN_DATA_DIR="$cache" "$@" >"$build_dir/configure.log" 2>&1 ||
  { cat "$build_dir/configure.log" >&2; echo "build: error: CMake configure failed" >&2; exit 1; }
cmake --build "$build_dir" -j "$jobs" ${MIEN_BUILD_TARGET:+--target "$MIEN_BUILD_TARGET"}
