# The lowest layer (docs/architecture.md): what every library uses -- images, the error
# kinds and their exit codes, the memory budget, text formatting, files written whole or
# not at all, output directories, cleanup on a signal, and the thread helpers.
add_library(phongdiff_core
  src/AtomicFile.cpp
  src/CleanupOnSignal.cpp
  src/Failure.cpp
  src/FaultPoint.cpp
  src/MemoryBudget.cpp
  src/OutputDirectory.cpp
  src/ThreadPool.cpp)
add_library(phongdiff::core ALIAS phongdiff_core)
target_include_directories(phongdiff_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(phongdiff_core PRIVATE Threads::Threads)
phongdiff_warnings(phongdiff_core)

# Unity units (phongdiff_unity): no per-pixel code with flags of its own here.
phongdiff_unity(phongdiff_core 8)
