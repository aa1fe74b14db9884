add_library(phongdiff_report
  src/CheckJson.cpp
  src/CompareReport.cpp
  src/ComparisonJson.cpp
  src/ExplainJson.cpp
  src/ExplainText.cpp
  src/PixelMatch.cpp
  src/Goldens.cpp
  src/HtmlReport.cpp
  src/HtmlText.cpp
  src/JUnitReport.cpp
  src/PositionDeviation.cpp
  src/Provenance.cpp
  src/RegressRun.cpp
  src/ResultsJson.cpp
  src/Shard.cpp
  src/ShellCommand.cpp
  src/Suite.cpp
  src/AccuracyTable.cpp
  src/Tolerance.cpp
  src/Verdict.cpp
)
add_library(phongdiff::report ALIAS phongdiff_report)
target_include_directories(phongdiff_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(phongdiff_report PUBLIC phongdiff::compare phongdiff::scene
  nlohmann_json::nlohmann_json)
phongdiff_warnings(phongdiff_report)
