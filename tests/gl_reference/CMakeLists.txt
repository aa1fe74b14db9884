phongdiff_test(gl_tests
  GlContextTest.cpp
  GlProbeTest.cpp
  GlRendererTest.cpp
  GlVisibilityTest.cpp
  TestScenes.cpp)
target_link_libraries(gl_tests PRIVATE phongdiff::gl_reference phongdiff::scene)
