phongdiff_test(report_tests
  AccuracyTableTest.cpp
  PixelMatchTest.cpp
  CompareReportTest.cpp
  HtmlReportBrowserTest.cpp
  HtmlReportTest.cpp
  ToleranceTest.cpp
  VerdictTest.cpp
)
target_link_libraries(report_tests PRIVATE phongdiff::report)

# The regression-suite pieces: suite files, goldens, JUnit, outside commands.
phongdiff_test(regress_tests GoldensTest.cpp JUnitTest.cpp ProvenanceTest.cpp ShellCommandTest.cpp
  SuiteTest.cpp)
target_link_libraries(regress_tests PRIVATE phongdiff::report phongdiff::compare)
