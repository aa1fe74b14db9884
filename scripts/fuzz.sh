#!/usr/bin/env bash
# Runs the libFuzzer targets in fuzz/ (docs/reliability.md, "Fuzzing").
#   scripts/fuzz.sh TARGET SECONDS   one target for SECONDS
#   scripts/fuzz.sh all SECONDS      every target, SECONDS each, as many at once as there
#                                    are cores (FUZZ_JOBS)
# Builds the fuzz targets in build-sanitize/ first if needed (clang, ASan, UBSan: the
# tree scripts/test.sh runs the sanitizer tests in). Each run starts from the
# committed seeds (fuzz/corpus/TARGET/, read only) and writes what it finds into a
# scratch corpus, out/fuzz/TARGET/corpus/, made afresh each run. Crash, leak, timeout and
# out-of-memory inputs go to out/fuzz/TARGET/; after one the target is started again
# for the rest of its time (at most FUZZ_MAX_FINDINGS, 25, times). Exit status 1 when
# any target found anything.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
targets=(scene_loader obj_reader off_reader mesh_import png_reader exr_reader)
usage="usage: scripts/fuzz.sh TARGET|all SECONDS (TARGET: ${targets[*]})"
[ $# -eq 2 ] || { echo "$usage" >&2; exit 2; }
[[ $2 =~ ^[0-9]+$ ]] && [ "$2" -gt 0 ] || { echo "$usage" >&2; exit 2; }
if [ "$1" = all ]; then
  run=("${targets[@]}")
elif [[ " ${targets[*]} " == *" $1 "* ]]; then
  run=("$1")
else
  echo "$usage" >&2
  exit 2
fi
seconds=$2
build_dir=${FUZZ_BUILD_DIR:-$root/build-sanitize}
out_root=${FUZZ_OUT:-$root/out/fuzz}
max_findings=${FUZZ_MAX_FINDINGS:-25}

"$root/scripts/install-deps.sh"
mkdir -p "$out_root"
if ! BUILD_DIR="$build_dir" BUILD_TARGETS="${run[*]/#/fuzz_}" "$root/scripts/build.sh" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPHONGDIFF_SANITIZE=ON \
  -DPHONGDIFF_FUZZ=ON -DPHONGDIFF_BUILD_BENCH=OFF >"$out_root/build.log" 2>&1; then
  tail -40 "$out_root/build.log" >&2
  echo "fuzz: the fuzz build failed (log: $out_root/build.log)" >&2
  exit 1
fi

dictionary() {
  case $1 in
    scene_loader) echo "$root/fuzz/scene.dict" ;;
    obj_reader) echo "$root/fuzz/obj.dict" ;;
    off_reader) echo "$root/fuzz/off.dict" ;;
    mesh_import) echo "$root/fuzz/mesh.dict" ;;
  esac
}

# assimp's own leaks on its error paths are suppressed by library name (lsan.supp).
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

# One target for $seconds; prints its summary line (and any finding's first lines).
fuzz_target() {
  local target=$1 status=0
  out="$out_root/$target"
  rm -rf "$out"
  mkdir -p "$out/corpus"
  dict=$(dictionary "$target")
  args=(-rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1
        -artifact_prefix="$out/")
  [ -n "$dict" ] && args+=(-dict="$dict")
  execs=0
  runs=0
  start=$(date +%s)
  # The budget is 256 MiB (fuzz/FuzzInputs.hpp); one allocation of 4 times that means a
  # size from the input bypassed it, so it counts as a finding.
  while :; do
    left=$((seconds - ($(date +%s) - start)))
    [ "$left" -gt 0 ] || break
    runs=$((runs + 1))
    log="$out/run$runs.log"
    "$build_dir/fuzz/fuzz_$target" "${args[@]}" -max_total_time="$left" \
      "$out/corpus" "$root/fuzz/corpus/$target" >"$log" 2>&1 || true
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    execs=$((execs + ${n:-0}))
    if ! grep -q '^stat::number_of_executed_units' "$log"; then
      echo "fuzz: $target: the fuzzer did not run; its log:" >&2
      tail -20 "$log" >&2
      return 1
    fi
    findings=$(find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o \
      -name 'timeout-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) | wc -l)
    grep -q 'Done [0-9]* runs in' "$log" && break  # the time is up
    [ "$findings" -lt "$max_findings" ] || break
  done
  elapsed=$(($(date +%s) - start))
  last=$(grep -E '^#[0-9]+.*cov: ' "$out"/run*.log | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$last")
  findings=$(find "$out" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o \
    -name 'timeout-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) | wc -l)
  echo "fuzz: $target: ${elapsed} s, $execs execs ($((execs / (elapsed > 0 ? elapsed : 1))) /s)," \
    "cov ${cov:-?} ft ${ft:-?}, corpus ${corp:-?} (inputs/bytes), $runs run(s)," \
    "$findings finding(s)$([ "$findings" -eq 0 ] || echo " in $out/")"
  # A finding already recorded in fuzz/pending/ (its target and a text of its report in
  # fuzz/pending/known-findings) is reported but does not fail the run; any other does.
  known=$(sed -n "s/^$target //p" "$root/fuzz/pending/known-findings" 2>/dev/null || true)
  if [ "$findings" -gt 0 ] && [ -n "$known" ]; then
    unknown=0
    for log in "$out"/run*.log; do
      grep -qE 'ERROR: |runtime error|terminate called' "$log" || continue
      grep -qF "$known" "$log" || unknown=1
    done
    if [ "$unknown" -eq 0 ]; then
      echo "fuzz: $target: every finding is the pending one of fuzz/pending/$target/ ('$known'): not failing" >&2
      findings=0
    fi
  fi
  if [ "$findings" -gt 0 ]; then
    status=1
    grep -h -m3 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|terminate called|what\(\)' \
      "$out"/run*.log | sed "s|^|fuzz: $target:   |" >&2 || true
  fi
  return $status
}

# Each target in the background, at most FUZZ_JOBS at once; the summaries in target order.
# A target whose status file is missing ended abnormally, which counts as failing.
jobs_max=${FUZZ_JOBS:-$(nproc)}
for target in "${run[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
  rm -f "$out_root/$target.status"
  { fuzz_target "$target"; echo $? >"$out_root/$target.status"; } >"$out_root/$target.summary" 2>&1 &
done
wait
status=0
for target in "${run[@]}"; do
  cat "$out_root/$target.summary"
  [ "$(cat "$out_root/$target.status" 2>/dev/null)" = 0 ] || status=1
done
exit $status
