#!/usr/bin/env bash
# Installs phongdiff's build and test dependencies from Debian 12 packages.
# Idempotent: packages that are already installed are left alone.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  clang-tidy  # the naming check of CONTRIBUTING.md (scripts/lint.sh)
  libosmesa6-dev python3-glad
  # The GL reference on EGL (gl_reference/src/EglLibrary.cpp): the EGL headers and glvnd's
  # libEGL, Mesa's EGL driver and its DRI drivers (swrast_dri.so: llvmpipe, softpipe),
  # which libegl-mesa0 does not pull in itself. Where Mesa >= 25.1 ships no OSMesa, EGL
  # is the only way to its llvmpipe without a window.
  libegl-dev libegl-mesa0 libgl1-mesa-dri
  libglm-dev
  # Three OpenCV modules, not libopencv-dev, which pulls in all of them (cmake/OpenCVModules.cmake)
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib  # phongdiff bench's plots (scripts/plot-bench.py)
  nlohmann-json3-dev libcli11-dev libassimp-dev
  libpng-dev libopenexr-dev
  libdeflate-dev  # EXR ZIP chunks and PNG IDAT streams (ExrScanlineDecoder, PngFastDecoder)
  zlib1g-dev  # the PNG pictures, in strips on every core (compare/src/PngEncoder.cpp)
  clang libclang-rt-14-dev
  python3-numpy  # the independent course renderer of tests/diagnose (course_renderer.py)
  # import phongdiff (python/): pybind11 is the usual small header-only binding layer, and
  # what numpy-facing C++ projects ship with; python3-dev has the headers it builds against.
  # python3-pytest runs tests/python and hosts the phongdiff_image plugin.
  pybind11-dev python3-pybind11 python3-dev python3-pytest
  chromium  # the HTML report's browser test (tests/report/HtmlReportBrowserTest.cpp)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
