# phongdiff bench (docs/performance.md): the run matrix, frame timing, peak memory, the
# error columns and the bench.json / .csv / .md writers. Renderers come in through a
# factory from the caller, so this library knows the Renderer interface, not renderers.
add_library(phongdiff_perf
  src/BenchMatrix.cpp
  src/BenchReport.cpp
  src/BenchRun.cpp
  src/ErrorFigures.cpp
  src/ExternalTimer.cpp
  src/FrameStats.cpp
  src/MachineInfo.cpp
  src/PeakMemory.cpp
  src/RawImageFile.cpp
  src/RowProcess.cpp
)
add_library(phongdiff::perf ALIAS phongdiff_perf)
target_include_directories(phongdiff_perf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(phongdiff_perf PUBLIC phongdiff::compare phongdiff::scene
  nlohmann_json::nlohmann_json)
phongdiff_warnings(phongdiff_perf)

# Unity units (phongdiff_unity), as report/: 35 s of CPU in a fresh build become about 12 s.
phongdiff_unity(phongdiff_perf 6)
