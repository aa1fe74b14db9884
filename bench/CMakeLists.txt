# Frame-time benchmarks: software and GL on the same scenes in one run, so that the
# ratio between them is measured under the same machine load.
add_executable(render_bench RenderBench.cpp)
target_link_libraries(render_bench PRIVATE
  phongdiff::scene phongdiff::software phongdiff::gl_reference benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE PHONGDIFF_SHARED_DATA="${PHONGDIFF_SHARED_DATA}")
phongdiff_warnings(render_bench)
