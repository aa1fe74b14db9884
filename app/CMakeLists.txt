add_executable(phongdiff
  src/main.cpp
  src/AccuracyCommand.cpp
  src/BenchCommand.cpp
  src/CheckCommand.cpp
  src/CompareCommand.cpp
  src/CompareSceneOptions.cpp
  src/DiagnoseCommand.cpp
  src/ExitCode.cpp
  src/ExplainCommand.cpp
  src/ExplainCommandLine.cpp
  src/FlipOptionGroup.cpp
  src/FrameTimer.cpp
  src/GlOptionGroup.cpp
  src/InfoCommand.cpp
  src/MemoryOption.cpp
  src/OptionParsing.cpp
  src/OutputChecks.cpp
  src/PictureOptionGroup.cpp
  src/ReferenceRender.cpp
  src/RegressCommand.cpp
  src/RenderArgs.cpp
  src/RenderCommand.cpp
  src/RenderOptionGroup.cpp
  src/RunMemory.cpp
  src/SelfExecutable.cpp
  src/TimedRender.cpp
  src/ToleranceOptionGroup.cpp
  src/VerdictPrint.cpp
)
target_link_libraries(phongdiff PRIVATE
  phongdiff::scene phongdiff::renderers phongdiff::gl_reference phongdiff::compare
  phongdiff::report phongdiff::diagnose phongdiff::perf
  CLI11::CLI11)
# Recorded with every golden a run writes (docs/regress.md).
target_compile_definitions(phongdiff PRIVATE PHONGDIFF_VERSION="${PROJECT_VERSION}")
# bench draws its plots with the source tree's script (docs/performance.md).
target_compile_definitions(phongdiff PRIVATE
  PHONGDIFF_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/plot-bench.py")
phongdiff_warnings(phongdiff)
# The command line's own code at -O1 (the libraries it links keep the build's -O3): it
# parses options and assembles outputs, no per-pixel work, and every command file includes
# CLI11, whose header-only code each of them compiles again (5.8 s CPU per file at -O3,
# 4.1 s at -O1). The app's files took 148 s CPU at -O3 and take 103 s at -O1, the largest
# part of what scripts/demo.sh builds; the outputs are the same bytes.
target_compile_options(phongdiff PRIVATE -O1)
# And as unity units (phongdiff_unity): the app's CPU in a fresh build, 122 s, becomes 25 s.
phongdiff_unity(phongdiff 16)
# The name find_package(phongdiff) gives it, so that phongdiff_add_image_test works in-tree too.
add_executable(phongdiff::phongdiff ALIAS phongdiff)
