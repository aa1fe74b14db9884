#!/usr/bin/env bash
# Quick start 2: install what is missing, build, run every test; then the same
# tests again built with -fsanitize=address,undefined; then a brief run of the fuzzers.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
jobs=$(nproc)

BUILD_DIR="$root/build" "$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j"$jobs"

# libOSMesa (and the LLVM it JITs with) keep a few allocations for the process
# lifetime: suppressed by library name in lsan.supp, leak checking stays on.
BUILD_DIR="$root/build-asan" "$root/scripts/build.sh" -DPHONGDIFF_SANITIZE=ON -DPHONGDIFF_BUILD_BENCH=OFF
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
LSAN_OPTIONS=suppressions="$root/scripts/lsan.supp":print_suppressions=0 \
  ctest --test-dir "$root/build-asan" --output-on-failure -j"$jobs"

# A brief fuzz of every input surface (fuzz/, docs/reliability.md): each target for
# PHONGDIFF_CI_FUZZ_SECONDS (15) from its seeds; any crash, leak, timeout or runaway
# allocation fails the run. The inputs it found are in out/fuzz/TARGET/.
"$root/scripts/fuzz.sh" all "${PHONGDIFF_CI_FUZZ_SECONDS:-15}"
