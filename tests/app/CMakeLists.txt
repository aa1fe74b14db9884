phongdiff_test(cli_tests CliCompareSceneTest.cpp CliExitCodes.cpp CliPicturesTest.cpp
  CliBenchTest.cpp CliRegressTest.cpp CliReliabilityTest.cpp CliReportTest.cpp CliResourceTest.cpp
  CliRun.cpp CliVerdictTest.cpp ExrTriangleIdsTest.cpp CliExplainTest.cpp CliToleranceTest.cpp
  CliJsonAgreementTest.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json
  phongdiff::scene phongdiff::software phongdiff::gl_reference phongdiff::compare phongdiff::report)
target_compile_definitions(cli_tests PRIVATE PHONGDIFF_EXE="$<TARGET_FILE:phongdiff>")
add_dependencies(cli_tests phongdiff)
