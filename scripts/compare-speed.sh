#!/usr/bin/env bash
# Times `phongdiff compare` (all figures, SSIM, heatmap) against OpenImageIO's idiff and
# ImageMagick's `compare -metric PSNR` on the same two 4096x4096 float RGBA EXRs: the default
# scene rendered with phong and with gouraud shading. The three run interleaved, REPS times
# each, so that they share the machine's load; prints each one's median wall time and CPU time
# (user + system, from /usr/bin/time) and the ratios. On a loaded machine the wall times
# swing with the load; the CPU times much less, so both are printed.
# Usage: scripts/compare-speed.sh [BUILD_DIR] [OUT_DIR]   (REPS=5, SIZE=4096 in the environment)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/compare-speed}
reps=${REPS:-5}
size=${SIZE:-4096}
phongdiff=$build/app/phongdiff
for tool in "$phongdiff" /usr/bin/idiff /usr/bin/compare /usr/bin/time; do
  [[ -x $tool ]] || { echo "compare-speed: $tool is missing" >&2; exit 2; }
done
mkdir -p "$out"
a=$out/phong_${size}.exr
b=$out/gouraud_${size}.exr
[[ -f $a ]] || "$phongdiff" render --shader phong --size "${size}x${size}" -o "$a"
[[ -f $b ]] || "$phongdiff" render --shader gouraud --size "${size}x${size}" -o "$b"

timed() {  # "wall cpu" seconds of "$@"; the tools' exit codes (1 or 2: images differ) ignored
  local log
  log=$(mktemp)
  /usr/bin/time -o "$log" -f '%e %U %S' "$@" >/dev/null 2>&1 || true
  awk 'END {printf "%s %.2f\n", $1, $2 + $3}' "$log"
  rm -f "$log"
}

declare -a tp ti tm cp ci cm
for ((i = 0; i < reps; i++)); do
  read -r w c < <(timed "$phongdiff" compare "$a" "$b" --heatmap "$out/heatmap.png" --json "$out/metrics.json")
  tp+=("$w"); cp+=("$c")
  read -r w c < <(timed /usr/bin/idiff "$a" "$b")
  ti+=("$w"); ci+=("$c")
  read -r w c < <(timed /usr/bin/compare -metric PSNR "$a" "$b" null:)
  tm+=("$w"); cm+=("$c")
  echo "run $((i + 1))/$reps (wall / CPU s): phongdiff ${tp[i]} / ${cp[i]}, idiff ${ti[i]} / ${ci[i]}," \
    "compare ${tm[i]} / ${cm[i]}" >&2
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
ratio() { echo "$1 / $2" | bc -l; }
mp=$(median "${tp[@]}") mi=$(median "${ti[@]}") mm=$(median "${tm[@]}")
np=$(median "${cp[@]}") ni=$(median "${ci[@]}") nm=$(median "${cm[@]}")
fastest=$(echo "if ($mi < $mm) $mi else $mm" | bc -l)
fastestCpu=$(echo "if ($ni < $nm) $ni else $nm" | bc -l)
echo "inputs: $a, $b (${size}x${size} float RGBA EXR, ZIP); $reps runs each, interleaved;" \
  "$(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
printf '| tool | median wall s | phongdiff / tool | median CPU s | phongdiff / tool |\n'
printf '| --- | --- | --- | --- | --- |\n'
printf '| phongdiff compare --heatmap --json | %.2f | 1 | %.2f | 1 |\n' "$mp" "$np"
printf '| idiff | %.2f | %.2f | %.2f | %.2f |\n' "$mi" "$(ratio "$mp" "$mi")" "$ni" "$(ratio "$np" "$ni")"
printf '| compare -metric PSNR | %.2f | %.2f | %.2f | %.2f |\n' "$mm" "$(ratio "$mp" "$mm")" "$nm" \
  "$(ratio "$np" "$nm")"
printf 'phongdiff / the faster of the two: wall %.2f (the goal: <= 0.5), CPU %.2f\n' \
  "$(ratio "$mp" "$fastest")" "$(ratio "$np" "$fastestCpu")"
