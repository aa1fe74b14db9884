phongdiff_test(cli_tests CliCompareSceneTest.cpp CliExitCodes.cpp CliPicturesTest.cpp
  CliBenchTest.cpp CliRegressTest.cpp CliReliabilityTest.cpp CliReportTest.cpp CliResourceTest.cpp
  CliModelFileTest.cpp CliRun.cpp CliVerdictTest.cpp ExrTriangleIdsTest.cpp CliExplainTest.cpp
  CliToleranceTest.cpp CliFlipTest.cpp
  CliJsonAgreementTest.cpp CliOptionNamesTest.cpp ExitCodeTest.cpp CliGlPlatformTest.cpp
  ${CMAKE_SOURCE_DIR}/app/src/ExitCode.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json
  phongdiff::scene phongdiff::software phongdiff::gl_reference phongdiff::compare phongdiff::report)
# ExitCode.cpp, the one mapping of failures to exit codes, tested in-process.
target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/app/src)
target_link_libraries(cli_tests PRIVATE GTest::gmock)
target_compile_definitions(cli_tests PRIVATE PHONGDIFF_EXE="$<TARGET_FILE:phongdiff>"
  PHONGDIFF_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_tests phongdiff)
