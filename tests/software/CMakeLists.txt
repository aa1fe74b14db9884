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
  SimdKernelTest.cpp
  RasterKernelTest.cpp
  BandSpansAvx2Test.cpp
  BandWinnersAvx2Test.cpp
  SmallTrianglesAvx2Test.cpp
  TriangleSetupAvx2Test.cpp
  PlaneSetupAvx2Test.cpp
  VertexTransformAvx2Test.cpp
)
target_link_libraries(software_tests PRIVATE phongdiff::software)
# TriangleSetupAvx2Test, PlaneSetupAvx2Test and VertexTransformAvx2Test call the library's
# private eight-lane kernels directly.
target_include_directories(software_tests PRIVATE ${CMAKE_SOURCE_DIR}/software/src)
# Its own binary: it replaces the global operator new to count allocations.
phongdiff_test(software_allocation_tests FrameAllocationTest.cpp)
target_link_libraries(software_allocation_tests PRIVATE phongdiff::software)

