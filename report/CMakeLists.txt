# The HTML report's CSS and JS live in report/assets and are embedded at build time.
set(PHONGDIFF_REPORT_ASSETS
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.js)
set(PHONGDIFF_EMBEDDED_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedAssets.cpp)
add_custom_command(
  OUTPUT ${PHONGDIFF_EMBEDDED_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PHONGDIFF_EMBEDDED_ASSETS} "-DSOURCES=${PHONGDIFF_REPORT_ASSETS}"
          -DHEADER=ReportAssets.hpp -DNAMESPACE=phongdiff::report::assets -DNAME_PART=NAME
          -DDELIMITER=asset -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PHONGDIFF_REPORT_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the HTML report's assets"
  VERBATIM)

add_library(phongdiff_report
  src/CheckJson.cpp
  ${PHONGDIFF_EMBEDDED_ASSETS}
  src/CompareReport.cpp
  src/ComparisonJson.cpp
  src/ExplainJson.cpp
  src/ExplainText.cpp
  src/PixelMatch.cpp
  src/Goldens.cpp
  src/HtmlReport.cpp
  src/HtmlTables.cpp
  src/HtmlText.cpp
  src/JUnitReport.cpp
  src/PositionDeviation.cpp
  src/Provenance.cpp
  src/RegressRun.cpp
  src/ResultsJson.cpp
  src/Shard.cpp
  src/ShellCommand.cpp
  src/Suite.cpp
  src/TermsFigure.cpp
  src/AccuracyTable.cpp
  src/Tolerance.cpp
  src/Verdict.cpp
)
add_library(phongdiff::report ALIAS phongdiff_report)
target_include_directories(phongdiff_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(phongdiff_report PUBLIC phongdiff::compare phongdiff::scene
  nlohmann_json::nlohmann_json)
phongdiff_warnings(phongdiff_report)

# Unity units (phongdiff_unity): nlohmann::json in most files; 68 s of CPU in a fresh build
# become about 28 s.
phongdiff_unity(phongdiff_report 12)
