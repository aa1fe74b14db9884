phongdiff_test(perf_tests BenchMatrixTest.cpp FrameStatsTest.cpp)
target_link_libraries(perf_tests PRIVATE phongdiff::perf)
