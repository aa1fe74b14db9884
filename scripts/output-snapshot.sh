#!/usr/bin/env bash
# Writes every output of one phongdiff binary on the bundled scenes (and the course scene
# h3 when COURSE_DATA/h3 exists) into DIR, so that two binaries can be compared byte for
# byte after a change that must not alter any output:
#   scripts/output-snapshot.sh OLD_BIN out/before
#   scripts/output-snapshot.sh NEW_BIN out/after
#   diff -r out/before out/after
# Timings are the only figures that differ between runs of one binary: they are replaced
# by "T" in the text outputs (no --repeat, no bench).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "$1")
out=$2
course=${COURSE_DATA:-$root/../shared/data}
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")

scenes=("$root"/data/scenes/*.json "$root"/data/hard/*.json)
[ -f "$course/h3/scene.json" ] && scenes+=("$course/h3/scene.json")

run() {  # NAME ARGS...: the command's exit code and its stdout/stderr are outputs too
  local name=$1
  shift
  set +e
  (cd "$out" && "$bin" "$@" >"$out/$name.stdout" 2>"$out/$name.stderr")
  echo $? >"$out/$name.rc"
  set -e
}

for s in "${scenes[@]}"; do
  n=$(basename "$(dirname "$s")")_$(basename "$s" .json)
  size=()
  # The hard cases at their own size; the rest smaller, so that a snapshot takes minutes.
  case $s in */data/scenes/* | */h3/*) size=(--size 160x120) ;; esac
  for shader in phong gouraud flat; do
    for r in software gl oracle; do
      run "${n}_${shader}_$r" render "$s" "${size[@]}" --shader "$shader" --renderer "$r" \
        -o "$out/${n}_${shader}_$r.exr"
    done
    run "${n}_${shader}_check" check "$s" "${size[@]}" --shader "$shader" \
      --out "$out/${n}_${shader}_check"
  done
  run "${n}_painter_png" render "$s" "${size[@]}" --visibility painter -o "$out/${n}_painter.png"
  run "${n}_explain" explain "$s" "${size[@]}" --pixel 80,60 --json "$out/${n}_explain.json"
  run "${n}_compare" compare "$out/${n}_phong_software.exr" "$out/${n}_phong_gl.exr" \
    --json "$out/${n}_compare.json" --heatmap "$out/${n}_compare.png"
  run "${n}_compare_scene" compare "$out/${n}_gouraud_software.exr" --scene "$s" \
    "${size[@]}" --shader gouraud --out "$out/${n}_compare_scene"
done

run default_diagnose diagnose default "$out/data_default_gouraud_software.exr" \
  --size 160x120 --json "$out/default_diagnose.json" --out "$out/default_diagnose"
run accuracy accuracy "$root"/data/scenes/*.json --size 160x120 --json "$out/accuracy.json" \
  --markdown "$out/accuracy.md"
run regress regress "$root/data/regress/suite.json" --out "$out/regress"
# Text outputs name the snapshot's own folder, and carry timings.
find "$out" -type f \( -name '*.json' -o -name '*.xml' -o -name '*.stdout' -o -name '*.stderr' \
  -o -name '*.html' -o -name '*.md' \) -print0 |
  xargs -0 -r sed -i -E -e "s#$out#OUT#g" -e "s#$bin#PHONGDIFF#g" \
    -e 's/("(frame_ms_median|frame_ms_min|seconds)": )[-0-9.e+]+/\1T/g' \
    -e 's/(frame_ms median=)[0-9.]+ min=[0-9.]+/\1T/g' -e 's/ time="[0-9.]+"/ time="T"/g' \
    -e 's#/tmp/phongdiff-regress-[A-Za-z0-9]+#TMP#g' -e 's/\(([0-9]+\.[0-9]+) s\)/(T s)/g' \
    -e 's/"seconds">[0-9.]+ s</"seconds">T s</g'
echo "output-snapshot: $(find "$out" -type f | wc -l) files in $out"
