add_library(phongdiff_compare
  src/AtomicWrite.cpp
  src/CleanupOnSignal.cpp
  src/ComparisonMemory.cpp
  src/FaultPoint.cpp
  src/OutputDirectory.cpp
  src/CvImage.cpp
  src/DifferenceClasses.cpp
  src/EdgeMask.cpp
  src/Figures.cpp
  src/ErrorMap.cpp
  src/Heatmap.cpp
  src/ImageIO.cpp
  src/Metrics.cpp
  src/NonFinite.cpp
  src/ScaleBar.cpp
  src/Triptych.cpp
)
add_library(phongdiff::compare ALIAS phongdiff_compare)
target_include_directories(phongdiff_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OpenCV stays private: no public header names a cv:: type.
target_link_libraries(phongdiff_compare
  PUBLIC phongdiff::scene nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads)
phongdiff_warnings(phongdiff_compare)
