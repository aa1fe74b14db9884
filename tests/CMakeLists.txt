include(GoogleTest)
set(PHONGDIFF_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# One test executable per library, plus the command-line tests; each registered with CTest.
function(phongdiff_test name)
  add_executable(${name} ${ARGN})
  # gmock for its matchers: HasSubstr prints the text a substring was not found in.
  target_link_libraries(${name} PRIVATE GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PHONGDIFF_TESTS_DIR})  # support/
  target_compile_definitions(${name} PRIVATE
    PHONGDIFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PHONGDIFF_SHARED_DATA="${PHONGDIFF_SHARED_DATA}")
  phongdiff_warnings(${name})
  # The test code itself at -O1 (the libraries it tests keep the build's -O3): GCC
  # compiles a test file about a quarter faster so, and the tests spend their time in
  # the libraries.
  target_compile_options(${name} PRIVATE -O1)
  # In the sanitizer build, the tests' own code is compiled without the sanitizers (their
  # runtime is still linked, and the libraries and the phongdiff executable under test keep
  # them): instrumenting the test bodies took half of that build's time. The cost: an
  # inline function that a test also instantiates may run uninstrumented in the library.
  if(PHONGDIFF_SANITIZE OR PHONGDIFF_FUZZ)
    target_compile_options(${name} PRIVATE -fno-sanitize=all
      $<$<CXX_COMPILER_ID:Clang>:-Wno-unused-command-line-argument>)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(dir core scene software gl_reference renderers compare report perf app agreement fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(docs)  # docs_links: README.md and docs/ cite only files in the repository
add_subdirectory(diagnose)  # phongdiff diagnose against an independent renderer
if(PHONGDIFF_PYTHON AND TARGET phongdiff)
  add_subdirectory(python)  # import phongdiff, and its pytest plugin
endif()

# The project's own image regression suite (docs/regress.md), run as docs/regress.md says;
# its outside-command case runs data/regress/outside_renderer.sh, which finds phongdiff
# through PHONGDIFF: regress sets it to itself (nothing here does).
if(TARGET phongdiff)
  add_test(NAME regress_suite
    COMMAND phongdiff regress ${CMAKE_SOURCE_DIR}/data/regress/suite.json
            --out ${CMAKE_CURRENT_BINARY_DIR}/regress-suite)
  set_tests_properties(regress_suite PROPERTIES TIMEOUT 300)
endif()

# phongdiff_add_image_test, as a user's project calls it (cmake/phongdiffImageTest.cmake);
# these share the suite's goldens.
if(TARGET phongdiff)
  include(${CMAKE_SOURCE_DIR}/cmake/phongdiffImageTest.cmake)
  set(regress_data ${CMAKE_SOURCE_DIR}/data/regress)
  phongdiff_add_image_test(NAME image_sphere_gouraud_software
    SCENE ${CMAKE_SOURCE_DIR}/data/scenes/sphere.json SHADER gouraud SIZE 96x96 TOLERANCE exact
    GOLDEN ${regress_data}/goldens/sphere_gouraud_software.software.exr)
  phongdiff_add_image_test(NAME image_sphere_phong_gl
    SCENE ${CMAKE_SOURCE_DIR}/data/scenes/sphere.json RENDERER gl SIZE 96x96
    GOLDEN ${regress_data}/goldens/sphere_phong_gl.gl.exr)

  # The installed package: install into a temp prefix, build examples/cmake-image-test
  # against it with find_package(phongdiff), run its test.
  add_test(NAME cmake_package_install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DEXAMPLE_DIR=${CMAKE_SOURCE_DIR}/examples/cmake-image-test
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake-package-install
            -P ${CMAKE_SOURCE_DIR}/cmake/phongdiffInstallTest.cmake)
  set_tests_properties(cmake_package_install PROPERTIES TIMEOUT 300)
  # The installed C++ API: examples/compare-psnr links phongdiff::compare from the same
  # kind of install. A sanitizer build's archives need its compiler and runtime.
  set(example_args -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
  if(PHONGDIFF_SANITIZE OR PHONGDIFF_FUZZ)
    list(APPEND example_args "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
         "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
  endif()
  string(REPLACE ";" "\\;" example_args "${example_args}")
  add_test(NAME cmake_package_cpp_api
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DEXAMPLE_DIR=${CMAKE_SOURCE_DIR}/examples/compare-psnr
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake-package-cpp-api
            "-DEXAMPLE_ARGS=${example_args}"
            -P ${CMAKE_SOURCE_DIR}/cmake/phongdiffInstallTest.cmake)
  set_tests_properties(cmake_package_cpp_api PROPERTIES TIMEOUT 300)
endif()
