#!/usr/bin/env bash
# The convention checks of CONTRIBUTING.md, as CI runs them: clang-format on every C++ file
# of the repository, and clang-tidy's naming check (.clang-tidy) on the libraries and app/.
# BUILD_DIR (default: build) is a configured tree: clang-tidy reads its compile_commands.json.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
cd "$root"

git ls-files '*.cpp' '*.hpp' '*.h' | xargs clang-format --dry-run --Werror

# The translation units of the libraries and app/ (not generated code, tests or tools).
mapfile -t units < <(python3 - "$build/compile_commands.json" "$root" <<'PY'
import json, re, sys
root = sys.argv[2]
pattern = re.compile(re.escape(root) + r"/(core|scene|software|gl_reference|renderers|compare|report|python|"
                     r"diagnose|perf|app)/src/[^/]+\.cpp$")
for entry in json.load(open(sys.argv[1])):
    if pattern.match(entry["file"]):
        print(entry["file"])
PY
)
[ ${#units[@]} -gt 0 ] || { echo "lint: no library sources in $build/compile_commands.json" >&2; exit 1; }
run-clang-tidy -p "$build" -j "$(nproc)" -quiet "${units[@]}" 2>&1 |
  sed -r "s/\x1b\[[0-9;]*m//g" >"$build/clang-tidy.log" || {
  grep -E "(error|warning):" "$build/clang-tidy.log" | sort -u >&2
  echo "lint: clang-tidy found names against the convention (CONTRIBUTING.md)" >&2
  exit 1
}
echo "lint: clang-format and the naming check are clean (${#units[@]} translation units)" >&2
