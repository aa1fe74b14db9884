phongdiff_test(gl_tests
  GlContextTest.cpp
  GlProbeTest.cpp
  GlRendererTest.cpp
  GlVisibilityTest.cpp
  GlAffineNearEyeTest.cpp
  GlOptionsTest.cpp
  GlEglTest.cpp)
target_link_libraries(gl_tests PRIVATE phongdiff::gl_reference phongdiff::scene GTest::gmock)

phongdiff_test(glsl_deviation_tests
  GlslDeviationPowTest.cpp GlslDeviationNanTest.cpp GlslDeviationArithmeticTest.cpp
  GlslDeviationProbeTest.cpp)
target_link_libraries(glsl_deviation_tests PRIVATE phongdiff::gl_reference)

# explain against the GL images and the software's ids.
phongdiff_test(gl_explain_tests GlExplainTest.cpp)
target_link_libraries(gl_explain_tests PRIVATE phongdiff::gl_reference phongdiff::software)
