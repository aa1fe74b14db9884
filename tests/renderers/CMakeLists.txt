phongdiff_test(renderers_tests RendererFactoryTest.cpp PixelExplainTest.cpp)
target_link_libraries(renderers_tests PRIVATE phongdiff::renderers phongdiff::scene)
