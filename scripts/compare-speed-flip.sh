#!/usr/bin/env bash
# The ꟻLIP row of scripts/compare-speed.sh (docs/compare-speed.md): `phongdiff compare A B
# --flip` against NVIDIA's reference tool (the `flip` program of github.com/NVlabs/flip, built
# with OpenMP; not a dependency: its path is given, or it is found on PATH) on one 1920x1080
# pair: the default scene rendered with phong and with gouraud shading, as 8-bit PNGs
# (LDR-FLIP) and as float EXRs (HDR-FLIP). Each tool writes its ꟻLIP map (the reference's
# default; --flip-map for phongdiff) and phongdiff also all its default figures (SSIM
# included). The two run interleaved, REPS times each; prints the median wall and CPU times
# and the ratios.
# Usage: scripts/compare-speed-flip.sh FLIP_TOOL [BUILD_DIR] [OUT_DIR]   (REPS=5)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tool=${1:?usage: compare-speed-flip.sh FLIP_TOOL [BUILD_DIR] [OUT_DIR]}
build=$(realpath "${2:-$root/build}")
out=${3:-$root/out/compare-speed}
reps=${REPS:-5}
phongdiff=$build/app/phongdiff
for t in "$phongdiff" "$tool" /usr/bin/time; do
  [[ -x $t ]] || { echo "compare-speed-flip: $t is missing" >&2; exit 2; }
done
mkdir -p "$out/flip"
out=$(realpath "$out")
for ext in png exr; do
  for shader in phong gouraud; do
    f=$out/flip/${shader}_1920x1080.$ext
    [[ -f $f ]] || "$phongdiff" render --shader "$shader" --size 1920x1080 -o "$f"
  done
done

timed() {  # "wall cpu" seconds of "$@" run in $out/flip (the reference writes its map there)
  local log
  log=$(mktemp)
  (cd "$out/flip" && /usr/bin/time -o "$log" -f '%e %U %S' "$@" >/dev/null 2>&1) || true
  awk 'END {printf "%s %.2f\n", $1, $2 + $3}' "$log"
  rm -f "$log"
}
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
ratio() { echo "$1 / $2" | bc -l; }

echo "inputs: the default scene, phong against gouraud, 1920x1080; $reps runs each, interleaved;" \
  "$(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
printf '| pair | phongdiff compare --flip: wall s | CPU s | reference flip: wall s | CPU s | wall ratio | CPU ratio |\n'
printf '| --- | --- | --- | --- | --- | --- | --- |\n'
for ext in png exr; do
  a=$out/flip/phong_1920x1080.$ext b=$out/flip/gouraud_1920x1080.$ext
  declare -a tp=() cp=() tf=() cf=()
  for ((i = 0; i < reps; i++)); do
    read -r w c < <(timed "$phongdiff" compare "$a" "$b" --flip --flip-map "$out/flip/ours.png" \
      --json "$out/flip/ours.json")
    tp+=("$w"); cp+=("$c")
    read -r w c < <(timed "$tool" -r "$a" -t "$b" -b reference)
    tf+=("$w"); cf+=("$c")
    echo "$ext run $((i + 1))/$reps (wall / CPU s): phongdiff ${tp[i]} / ${cp[i]}," \
      "reference ${tf[i]} / ${cf[i]}" >&2
  done
  mp=$(median "${tp[@]}") np=$(median "${cp[@]}") mf=$(median "${tf[@]}") nf=$(median "${cf[@]}")
  mode=$([[ $ext == png ]] && echo "LDR-FLIP, 8-bit PNG" || echo "HDR-FLIP, float EXR")
  printf '| %s | %.2f | %.2f | %.2f | %.2f | **%.2f** | %.2f |\n' "$mode" "$mp" "$np" "$mf" "$nf" \
    "$(ratio "$mp" "$mf")" "$(ratio "$np" "$nf")"
done
echo "the goal: phongdiff's wall time <= 0.5 of the reference's on the 1920x1080 pair"
