#!/usr/bin/env bash
# EGL against OSMesa frame times in one interleaved run (docs/gl_reference.md, "Speed"):
# ROUNDS rounds of `phongdiff render --renderer gl --repeat FRAMES`, OSMesa then EGL in each
# round, so that both platforms see the same machine load; prints each render's median
# frame time, then per shading the median of those medians and EGL / OSMesa.
# Usage: scripts/gl-platform-times.sh PHONGDIFF SCENE [ROUNDS] [FRAMES] [SHADINGS]
#   e.g. scripts/gl-platform-times.sh build/app/phongdiff data/scenes/sphere.json 6 15 phong,gouraud
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n 2,7p "$0" >&2
  exit 2
fi
bin=$1 scene=$2 rounds=${3:-6} frames=${4:-15} shadings=${5:-phong,gouraud}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
results=$out/results.txt
for round in $(seq "$rounds"); do
  for shading in ${shadings//,/ }; do
    for platform in osmesa egl; do
      # render prints "frame_ms median=M min=N n=K".
      line=$("$bin" render "$scene" --renderer gl --shader "$shading" --gl-platform "$platform" \
        --repeat "$frames" -o "$out/$platform.exr" 2>&1 | grep '^frame_ms')
      median=${line#*median=}
      median=${median%% *}
      echo "$shading $round $platform $median" | tee -a "$results"
    done
    cmp -s "$out/osmesa.exr" "$out/egl.exr" || echo "$shading $round: the images differ" >&2
  done
done
python3 - "$results" <<'EOF'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
for shading in dict.fromkeys(r[0] for r in rows):
    ms = {p: [float(r[3]) for r in rows if r[0] == shading and r[2] == p] for p in ("osmesa", "egl")}
    o, e = statistics.median(ms["osmesa"]), statistics.median(ms["egl"])
    per_round = [b / a for a, b in zip(ms["osmesa"], ms["egl"])]
    print(f"{shading}: osmesa {o:.2f} ms, egl {e:.2f} ms (medians of {len(ms['egl'])} renders "
          f"of each), egl / osmesa {e / o:.3f}; per round {min(per_round):.3f} to "
          f"{max(per_round):.3f}")
EOF
