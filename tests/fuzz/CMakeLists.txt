phongdiff_test(fuzz_tests FuzzReplayTest.cpp)
target_link_libraries(fuzz_tests PRIVATE phongdiff::fuzz_inputs)
