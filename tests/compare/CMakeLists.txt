phongdiff_test(compare_tests
  DifferenceClassesTest.cpp
  EdgeToleranceTest.cpp
  HeatmapTest.cpp
  ImageIOTest.cpp
  MetricsTest.cpp
  ScaleBarTest.cpp
)
# OpenCV directly, to check our files and colours against it independently.
target_link_libraries(compare_tests PRIVATE phongdiff::compare opencv_core opencv_imgproc
  opencv_imgcodecs)
