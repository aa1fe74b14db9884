#!/usr/bin/env bash
# Quick start 2: install what is missing, build, run every test; then the same tests
# again in the sanitizer build (clang, -fsanitize=address,undefined), which also holds
# the fuzz targets and is built without OSMesa, so that its GL reference runs on EGL,
# after the lint of that tree; then a brief run of the fuzzers. Each phase prints its time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
began=$(date +%s)
phase() { echo "test.sh: $1 done at $(($(date +%s) - began)) s" >&2; }

"$root/scripts/install-deps.sh"
phase "install-deps"

BUILD_DIR="$root/build" "$root/scripts/build.sh"
phase "release build"
ctest --test-dir "$root/build" --output-on-failure -j"$jobs"
phase "release tests"

# clang, not GCC: GCC 12 compiles with -fsanitize=address,undefined at four to eight
# times its usual cost, clang at about one and a half (measured per file). Mesa (libOSMesa,
# its EGL and DRI driver, and the LLVM they JIT with) keeps a few allocations for the
# process lifetime: suppressed by library name in lsan.supp, leak checking stays on.
# -DPHONGDIFF_OSMESA=OFF: this tree is the build of a system without OSMesa (Mesa >= 25.1
# removed it): the whole suite runs with the GL reference on EGL here, on OSMesa in the
# release tree above, without a third build.
# use_tls=0: clang 14's LeakSanitizer misreads a dynamic thread-local block of the
# dlopen'd Mesa/LLVM on Debian 12's glibc 2.36 ("DTLS 10 at 0xc9d-...") and crashes in
# its own scan at exit ("Tracer caught signal 11", ScanRangeForPointers), depending on
# the heap's state: 4 to 8 of 12 runs of the SoftwareVsGl gouraud tests. Not scanning
# thread-local storage can only report more leaks, never fewer (what only TLS points to
# counts as leaked): it reported GDAL's TLS caches, suppressed by name in lsan.supp.
BUILD_DIR="$root/build-sanitize" "$root/scripts/build.sh" -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DPHONGDIFF_SANITIZE=ON -DPHONGDIFF_FUZZ=ON \
  -DPHONGDIFF_BUILD_BENCH=OFF -DPHONGDIFF_OSMESA=OFF
phase "sanitizer build"
# The convention (CONTRIBUTING.md): clang-format, and clang-tidy's naming check on the
# libraries, with the compile commands of the clang tree just built.
BUILD_DIR="$root/build-sanitize" "$root/scripts/lint.sh"
phase "lint"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
LSAN_OPTIONS=suppressions="$root/scripts/lsan.supp":print_suppressions=0:use_tls=0 \
  ctest --test-dir "$root/build-sanitize" --output-on-failure -j"$jobs"
phase "sanitizer tests"

# A brief fuzz of every input surface (fuzz/, docs/reliability.md): each target for
# PHONGDIFF_CI_FUZZ_SECONDS (15) from its seeds, as many at once as there are cores; any
# crash, leak, timeout or runaway allocation fails the run. The inputs it found are in
# out/fuzz/TARGET/.
"$root/scripts/fuzz.sh" all "${PHONGDIFF_CI_FUZZ_SECONDS:-15}"
phase "fuzzing"
