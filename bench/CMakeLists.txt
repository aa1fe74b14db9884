# Frame-time benchmarks: software and GL on the same scenes in one run, so that the
# ratio between them is measured under the same machine load.
add_executable(render_bench RenderBench.cpp)
target_link_libraries(render_bench PRIVATE
  phongdiff::scene phongdiff::software phongdiff::gl_reference benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE PHONGDIFF_SHARED_DATA="${PHONGDIFF_SHARED_DATA}")
phongdiff_warnings(render_bench)

# The independent GL timing program of `phongdiff bench` (docs/performance.md): its own
# OSMesa or EGL context and shaders around the model's GLSL, read from the source tree.
# Linked, not opened at run time: it exists to draw with GL.
add_executable(gl_frame_timer gl_frame_timer.cpp)
target_link_libraries(gl_frame_timer PRIVATE phongdiff::scene phongdiff::perf phongdiff_glad
  ${PHONGDIFF_EGL_LIBRARY} nlohmann_json::nlohmann_json)
target_include_directories(gl_frame_timer SYSTEM PRIVATE ${PHONGDIFF_EGL_INCLUDE_DIR})
target_compile_definitions(gl_frame_timer PRIVATE
  PHONGDIFF_SHADER_DIR="${CMAKE_SOURCE_DIR}/gl_reference/shaders")
if(PHONGDIFF_HAVE_OSMESA)
  target_link_libraries(gl_frame_timer PRIVATE PkgConfig::OSMESA)
  target_compile_definitions(gl_frame_timer PRIVATE PHONGDIFF_HAVE_OSMESA=1
    PHONGDIFF_DEFAULT_PLATFORM="osmesa")
else()
  target_compile_definitions(gl_frame_timer PRIVATE PHONGDIFF_DEFAULT_PLATFORM="egl")
endif()
phongdiff_warnings(gl_frame_timer)

# Per-stage benchmarks of the software pipeline (software::StageTimer): vertex stage,
# binning, rasterization, shading.
add_executable(stage_bench StageBench.cpp)
target_link_libraries(stage_bench PRIVATE phongdiff::scene phongdiff::software benchmark::benchmark)
target_compile_definitions(stage_bench PRIVATE PHONGDIFF_SHARED_DATA="${PHONGDIFF_SHARED_DATA}"
  PHONGDIFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
phongdiff_warnings(stage_bench)
