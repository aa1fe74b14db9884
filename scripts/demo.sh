#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and check the built-in default scene:
# software vs GL (llvmpipe), images, heatmap and metrics in out/demo.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"$root/build/app/phongdiff" check --shader phong --repeat 5 --out "$root/out/demo" "$@"
echo "demo: open $root/out/demo/{software,gl,heatmap}.png and $root/out/demo/metrics.json"
