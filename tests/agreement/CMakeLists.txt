# Software against the GL reference: the render-diff harness.
phongdiff_test(agreement_tests SoftwareVsGl.cpp CoverageVsLlvmpipe.cpp ExtremeScenes.cpp
  ManyLights.cpp ModelFiles.cpp)
target_link_libraries(agreement_tests PRIVATE
  phongdiff::scene phongdiff::software phongdiff::gl_reference phongdiff::compare)
# CoverageVsLlvmpipe sets triangles up with the software library's own clipper and setup.
target_include_directories(agreement_tests PRIVATE ${CMAKE_SOURCE_DIR}/software/src)

# EGL's llvmpipe against OSMesa's, byte for byte (docs/gl_reference.md).
phongdiff_test(gl_platform_identity_tests PlatformIdentityTest.cpp)
target_link_libraries(gl_platform_identity_tests PRIVATE
  phongdiff::scene phongdiff::gl_reference phongdiff::report)

# Every hard case is a test: software, oracle and GL rendered by `phongdiff accuracy`
# and held to the bounds in data/accuracy-bounds.json (the same command makes docs/accuracy.md).
file(GLOB hard_scenes CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/data/hard/*.json)
foreach(scene ${hard_scenes})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME HardCase.${name}
           COMMAND phongdiff accuracy ${scene} --bounds ${CMAKE_SOURCE_DIR}/data/accuracy-bounds.json)
  set_tests_properties(HardCase.${name} PROPERTIES TIMEOUT 900 LABELS hard)
endforeach()
