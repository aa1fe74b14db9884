phongdiff_test(software_tests
  RasterizerTest.cpp
  PlaneTest.cpp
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

# Its own binary too: it is linked with --wrap on each eight-lane kernel the pipeline calls,
# whose mangled names KernelChoiceTest.cpp lists (one place: read from it here), so that
# the test counts their calls. A name that no longer matches its kernel fails the link.
phongdiff_test(software_kernel_choice_tests KernelChoiceTest.cpp)
target_link_libraries(software_kernel_choice_tests PRIVATE phongdiff::software)
target_include_directories(software_kernel_choice_tests PRIVATE ${CMAKE_SOURCE_DIR}/software/src)
file(READ KernelChoiceTest.cpp kernel_choice_source)
string(REGEX MATCHALL "_ZN9phongdiff8software[0-9]+[A-Za-z0-9]*Avx2[A-Za-z0-9_]*" lane_kernels
       "${kernel_choice_source}")
list(REMOVE_DUPLICATES lane_kernels)
foreach(kernel ${lane_kernels})
  target_link_options(software_kernel_choice_tests PRIVATE "LINKER:--wrap=${kernel}")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS KernelChoiceTest.cpp)
# The default kernel from the environment, once with the scalar one asked for.
add_test(NAME KernelChoice.DefaultFollowsTheEnvironment.scalar
         COMMAND software_kernel_choice_tests --gtest_filter=KernelChoice.DefaultFollowsTheEnvironment)
set_tests_properties(KernelChoice.DefaultFollowsTheEnvironment.scalar PROPERTIES
                     ENVIRONMENT PHONGDIFF_SHADING_KERNEL=scalar TIMEOUT 600)
