phongdiff_test(software_tests
  RasterizerTest.cpp
  ClippingTest.cpp
  VisibilityTest.cpp
  ShadingTest.cpp
  RendererTest.cpp
  H3Test.cpp
  AccuracyTest.cpp
  HardScenesTest.cpp
  AttenuationCapTest.cpp
  SafeNormalizeTest.cpp
  ExplainTest.cpp
  ShadingKernelTest.cpp
  RasterKernelTest.cpp
)
target_link_libraries(software_tests PRIVATE phongdiff::software)
