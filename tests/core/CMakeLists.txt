phongdiff_test(core_tests
  AtomicFileTest.cpp
  FailureTest.cpp
  MemoryBudgetTest.cpp
  ParallelBandsTest.cpp
  ThreadPoolTest.cpp
)
target_link_libraries(core_tests PRIVATE phongdiff::core GTest::gmock)
