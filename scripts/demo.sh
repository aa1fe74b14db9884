#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and check the built-in default scene:
# software vs GL (llvmpipe), images, heatmap and metrics in out/demo.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
# Only what the demo runs: the phongdiff executable and the libraries it links, not the
# tests and benchmarks. The same tree and the same configuration as scripts/test.sh, so
# that test.sh afterwards builds only what is left, without reconfiguring.
BUILD_TARGETS=${BUILD_TARGETS-phongdiff} "$root/scripts/build.sh"
"$root/build/app/phongdiff" check --shader phong --repeat 5 --out "$root/out/demo" "$@"
echo "demo: open $root/out/demo/{software,gl,heatmap}.png and $root/out/demo/metrics.json"
