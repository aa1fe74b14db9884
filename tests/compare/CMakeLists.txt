phongdiff_test(compare_tests
  ColormapTest.cpp
  CropZoomTest.cpp
  DifferenceClassesTest.cpp
  EdgeToleranceTest.cpp
  HeatmapTest.cpp
  ImageDecodeTest.cpp
  ImageIOTest.cpp
  ImageMutationTest.cpp
  MetricsTest.cpp
  ScaleBarTest.cpp
  SignedHeatmapTest.cpp
  TriptychGridTest.cpp
  NonFiniteTest.cpp
  StructuralSimilarityTest.cpp
  WorstPixelsTest.cpp
  ComparisonTest.cpp
  ComparisonAgreementTest.cpp
  ComparisonSummaryTest.cpp
  ExrScanlineDecoderTest.cpp
  PngFastDecoderTest.cpp
  PngEncoderTest.cpp
  ByteImageTest.cpp
  AntiAliasingTest.cpp
  SsimLocalityTest.cpp
  ScaleIndexTest.cpp
  FlipTest.cpp
  FlipExposureTest.cpp
  FlipInputTest.cpp
  FlipKernelTest.cpp
  FlipPicturesTest.cpp
  FlipPoolingTest.cpp
)
# ScaleIndexTest checks a private helper of the heatmap against its definition.
target_include_directories(compare_tests PRIVATE ${PROJECT_SOURCE_DIR}/compare/src)
# OpenCV, libpng and OpenEXR directly, to write test files and check ours independently.
pkg_check_modules(TEST_LIBPNG REQUIRED IMPORTED_TARGET libpng16)
pkg_check_modules(TEST_OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(TEST_LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(TEST_ZLIB REQUIRED IMPORTED_TARGET zlib)
target_link_libraries(compare_tests PRIVATE phongdiff::compare opencv_core opencv_imgproc
  opencv_imgcodecs PkgConfig::TEST_LIBPNG PkgConfig::TEST_OPENEXR
  PkgConfig::TEST_LIBDEFLATE PkgConfig::TEST_ZLIB)
