cmake_minimum_required(VERSION 3.25)
project(phongdiff VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHONGDIFF_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(PHONGDIFF_BUILD_TESTS "Build the tests" ON)
option(PHONGDIFF_BUILD_BENCH "Build the benchmarks" ON)
# The libFuzzer targets in fuzz/ as well (clang only; implies PHONGDIFF_SANITIZE): one
# sanitizer build serves the tests and the fuzzers (scripts/test.sh, scripts/fuzz.sh).
option(PHONGDIFF_FUZZ "Also build the libFuzzer targets (clang)" OFF)
# The GL reference's OSMesa platform (gl_reference/CMakeLists.txt): OFF, or OSMesa not
# found (Mesa 25.1 removed it), builds the GL reference on EGL alone.
option(PHONGDIFF_OSMESA "Build the GL reference's OSMesa platform (libosmesa6-dev)" ON)

if(PHONGDIFF_SANITIZE OR PHONGDIFF_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # For the tests whose figures the sanitizers change (peak memory): GCC says
  # __SANITIZE_ADDRESS__, clang 14 does not, so the build says it for both.
  add_compile_definitions(PHONGDIFF_SANITIZED=1)
endif()

if(PHONGDIFF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PHONGDIFF_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Coverage feedback only in the code that handles input (fuzz/coverage.allowlist): the
  # per-pixel loops stay uninstrumented, so the tests in this build run at ASan speed.
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-allowlist=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/coverage.allowlist
                      -gline-tables-only)
endif()

# Our own code builds with warnings on and none allowed; generated code (glad) does not use this.
function(phongdiff_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

# Compiles a target's files as unity units of up to BATCH files: those that share CLI11 and
# nlohmann::json then parse and compile them once per unit rather than once per file (the
# first build of scripts/demo.sh). Only where it holds no per-pixel code with flags of its
# own, and not in the sanitizer tree, whose compile_commands.json the naming check reads file
# by file.
function(phongdiff_unity target batch)
  if(NOT PHONGDIFF_SANITIZE AND NOT PHONGDIFF_FUZZ)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()

# The course scene lives beside the repository, never in it; tests skip when it is absent.
set(PHONGDIFF_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Course data directory")

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
include(cmake/OpenCVModules.cmake)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
include(cmake/PythonModule.cmake)

# A library folder joins the build once it has its CMakeLists.txt.
macro(phongdiff_subdir dir)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endmacro()

phongdiff_subdir(core)
phongdiff_subdir(scene)
phongdiff_subdir(software)
phongdiff_subdir(gl_reference)
phongdiff_subdir(renderers)
phongdiff_subdir(compare)
phongdiff_subdir(report)
phongdiff_subdir(diagnose)
phongdiff_subdir(perf)
phongdiff_subdir(app)
if(PHONGDIFF_PYTHON)
  add_subdirectory(python)
endif()
if(TARGET phongdiff)
  include(cmake/phongdiffPackage.cmake)
endif()
# The fuzz inputs library is also what tests/fuzz replays the corpus and regressions with.
phongdiff_subdir(fuzz)

if(PHONGDIFF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PHONGDIFF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
