#!/usr/bin/env bash
# Installs the Python module of a build (import phongdiff, and its pytest plugin) for
# /usr/bin/python3, offline: it copies the built package and writes the .dist-info that
# registers the plugin (entry_points.txt, group pytest11). Nothing is downloaded.
#   scripts/install-python.sh [TARGET_DIR]
# BUILD_DIR: the build tree (default: build). TARGET_DIR (default: the interpreter's
# site-packages, /usr/local/lib/python3.X/dist-packages on Debian) must be on sys.path.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
python=${PYTHON:-/usr/bin/python3}
package=$build_dir/python/phongdiff
if ! ls "$package"/_phongdiff*.so >/dev/null 2>&1; then
  echo "install-python: no built module in $package; build first (scripts/build.sh," \
       "with pybind11-dev and python3-dev installed)" >&2
  exit 2
fi
target=${1:-$("$python" -c 'import site; print(site.getsitepackages()[0])')}
version=$("$python" -c "import sys; sys.path.insert(0, '$build_dir/python'); import phongdiff; print(phongdiff.__version__)")
mkdir -p "$target"
rm -rf "$target/phongdiff" "$target"/phongdiff-*.dist-info
cp -r "$package" "$target/phongdiff"
find "$target/phongdiff" -name __pycache__ -prune -exec rm -rf {} +
info=$target/phongdiff-$version.dist-info
mkdir -p "$info"
cat >"$info/METADATA" <<META
Metadata-Version: 2.1
Name: phongdiff
Version: $version
Summary: Render a scene, compare images, diagnose mistakes; pytest image regression
META
printf '[pytest11]\nphongdiff = phongdiff.pytest_phongdiff\n' >"$info/entry_points.txt"
printf 'phongdiff\n' >"$info/top_level.txt"
printf 'phongdiff install-python.sh\n' >"$info/INSTALLER"
(cd "$target" && find phongdiff "${info##*/}" -type f | sort | sed 's/$/,,/') >"$info/RECORD"
echo "install-python: phongdiff $version installed in $target" >&2
