# Software against the GL reference on whole scenes: the render-diff harness.
phongdiff_test(agreement_tests SoftwareVsGl.cpp)
target_link_libraries(agreement_tests PRIVATE
  phongdiff::scene phongdiff::software phongdiff::gl_reference phongdiff::compare)
