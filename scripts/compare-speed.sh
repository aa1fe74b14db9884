#!/usr/bin/env bash
# Times `phongdiff compare A B --json M --heatmap H` (every figure, SSIM, the heatmap) against
# other image-difference tools on the same two 4096x4096 renders of the default scene (phong
# and gouraud shading), as float RGBA EXRs and as 8-bit RGB PNGs:
#   EXR: OpenImageIO's idiff and ImageMagick's `compare -metric PSNR` (both needed);
#   PNG: odiff and pixelmatch, when installed (ODIFF, PIXELMATCH: their commands; else found
#        on PATH), ImageMagick and idiff.
# Every tool runs once per round, all rounds interleaved (REPS of them), so that the tools share
# the machine's load; prints per tool the median wall time, the median CPU time (user + system,
# from /usr/bin/time) and phongdiff's time over the tool's, each ratio from this one run.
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
odiff=${ODIFF:-$(command -v odiff || true)}
pixelmatch=${PIXELMATCH:-$(command -v pixelmatch || true)}
mkdir -p "$out"
for ext in exr png; do
  for shader in phong gouraud; do
    f=$out/${shader}_${size}.$ext
    [[ -f $f ]] || "$phongdiff" render --shader "$shader" --size "${size}x${size}" -o "$f"
  done
done

# name|format|command with A and B for the two inputs (word-split, no quoting inside)
rows=("phongdiff compare --json --heatmap|exr|$phongdiff compare A B --json $out/m.json --heatmap $out/h.png"
  "idiff|exr|/usr/bin/idiff A B"
  "ImageMagick compare -metric PSNR|exr|/usr/bin/compare -metric PSNR A B null:"
  "phongdiff compare --json --heatmap|png|$phongdiff compare A B --json $out/m.json --heatmap $out/h.png")
[[ -n $odiff ]] && rows+=("odiff|png|$odiff A B $out/odiff.png")
[[ -n $pixelmatch ]] && rows+=("pixelmatch|png|$pixelmatch A B $out/pixelmatch.png")
rows+=("ImageMagick compare -metric PSNR|png|/usr/bin/compare -metric PSNR A B null:"
  "idiff|png|/usr/bin/idiff A B")

timed() {  # "wall cpu" seconds of "$@"; the tools' exit codes (images differ) ignored
  local log
  log=$(mktemp)
  /usr/bin/time -o "$log" -f '%e %U %S' "$@" >/dev/null 2>&1 || true
  awk 'END {printf "%s %.2f\n", $1, $2 + $3}' "$log"
  rm -f "$log"
}

declare -a wall cpu
for ((i = 0; i < reps; i++)); do
  line="round $((i + 1))/$reps (wall / CPU s):"
  for r in "${!rows[@]}"; do
    IFS='|' read -r name format command <<<"${rows[r]}"
    a=$out/phong_${size}.$format
    b=$out/gouraud_${size}.$format
    read -ra words <<<"${command}"
    for w in "${!words[@]}"; do
      [[ ${words[w]} == A ]] && words[w]=$a
      [[ ${words[w]} == B ]] && words[w]=$b
    done
    read -r w c < <(timed "${words[@]}")
    wall[r]="${wall[r]:-} $w"
    cpu[r]="${cpu[r]:-} $c"
    line+=" $name ($format) $w / $c;"
  done
  echo "$line" >&2
done

median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "inputs: ${size}x${size} renders of the default scene (phong vs gouraud), float RGBA EXR" \
  "(ZIP) and 8-bit RGB PNG; $reps rounds, interleaved; $(nproc) cores, load average" \
  "$(cut -d' ' -f1-3 /proc/loadavg)"
for format in exr png; do
  printf '\n%s\n\n' "$(tr '[:lower:]' '[:upper:]' <<<"$format")"
  printf '| tool | median wall s | phongdiff / tool | median CPU s | phongdiff / tool |\n'
  printf '| --- | --- | --- | --- | --- |\n'
  mw="" mc=""
  for r in "${!rows[@]}"; do
    IFS='|' read -r name f _ <<<"${rows[r]}"
    [[ $f == "$format" && $name == phongdiff* ]] || continue
    # shellcheck disable=SC2086
    mw=$(median ${wall[r]}) mc=$(median ${cpu[r]})
  done
  for r in "${!rows[@]}"; do
    IFS='|' read -r name f _ <<<"${rows[r]}"
    [[ $f == "$format" ]] || continue
    # shellcheck disable=SC2086
    w=$(median ${wall[r]}) c=$(median ${cpu[r]})
    printf '| %s | %.2f | %.2f | %.2f | %.2f |\n' "$name" "$w" "$(echo "$mw / $w" | bc -l)" "$c" \
      "$(echo "$mc / $c" | bc -l)"
  done
done

# The goals (docs/compare-speed.md): EXR at most half the faster of idiff and ImageMagick, PNG
# at most odiff's time; wall times of this run.
ratioTo() {  # FORMAT NAME...: phongdiff's median wall over the fastest named tool's
  local format=$1 best="" mine=""
  shift
  for r in "${!rows[@]}"; do
    IFS='|' read -r name f _ <<<"${rows[r]}"
    [[ $f == "$format" ]] || continue
    # shellcheck disable=SC2086
    local w
    w=$(median ${wall[r]})
    [[ $name == phongdiff* ]] && mine=$w
    for want in "$@"; do
      [[ $name == "$want" ]] && { [[ -z $best ]] || (($(echo "$w < $best" | bc -l))); } && best=$w
    done
  done
  [[ -n $best ]] && printf '%.2f' "$(echo "$mine / $best" | bc -l)" || printf 'n/a'
}
echo
echo "EXR: phongdiff / the faster of idiff and ImageMagick: $(ratioTo exr idiff "ImageMagick compare -metric PSNR") (goal <= 0.5)"
echo "PNG: phongdiff / odiff: $(ratioTo png odiff) (goal <= 1.0)"
# The ꟻLIP reference as a peer when it is given (FLIP=path) or installed as `flip`: its rows
# are printed by scripts/compare-speed-flip.sh (docs/compare-speed.md, "ꟻLIP").
flip_tool=${FLIP:-$(command -v flip || true)}
if [[ -n $flip_tool ]]; then "$root/scripts/compare-speed-flip.sh" "$flip_tool" "$build" "$out"; fi
