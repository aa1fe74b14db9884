#!/usr/bin/env bash
# Configures and builds phongdiff into BUILD_DIR (default: build). Extra arguments go to cmake.
# BUILD_TARGETS (space-separated) builds only those targets; default: all.
# ccache is used when it is installed (it is optional: CI builds from scratch without it).
# A new tree uses Ninja when it is installed (it schedules the whole build, where make
# schedules per directory); an existing tree keeps the generator it was made with.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
args=(-DCMAKE_BUILD_TYPE=Release)
if command -v ccache >/dev/null; then
  args+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # The compile line names the coverage allowlist, not its contents: hash them too.
  export CCACHE_EXTRAFILES=$root/fuzz/coverage.allowlist
fi
if [ ! -f "$build_dir/CMakeCache.txt" ] && command -v ninja >/dev/null; then
  args+=(-G Ninja)
fi
cmake -S "$root" -B "$build_dir" "${args[@]}" "$@" >/dev/null
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
