# A C++ program on phongdiff's installed library (docs/cpp-api.md): psnr A B prints
# the PSNR of two images with phongdiff::compare. After
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<phongdiff's install prefix>
#   cmake --build build && ctest --test-dir build
# test `psnr_matches_cli` renders the built-in scene with Gouraud and with Phong shading
# (the installed phongdiff executable) and checks that psnr prints the PSNR `phongdiff
# compare` writes in its JSON; `psnr_identical` compares an image with itself.
cmake_minimum_required(VERSION 3.25)
project(compare_psnr LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(phongdiff 0.1 REQUIRED)

add_executable(psnr psnr.cpp)
target_link_libraries(psnr PRIVATE phongdiff::compare)

enable_testing()
add_test(NAME psnr_matches_cli
         COMMAND ${CMAKE_COMMAND} -DPHONGDIFF=$<TARGET_FILE:phongdiff::phongdiff>
                 -DPSNR=$<TARGET_FILE:psnr> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/renders
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/psnr_matches_cli.cmake)
set_tests_properties(psnr_matches_cli PROPERTIES FIXTURES_SETUP renders)
add_test(NAME psnr_identical COMMAND psnr ${CMAKE_CURRENT_BINARY_DIR}/renders/gouraud.exr
                                          ${CMAKE_CURRENT_BINARY_DIR}/renders/gouraud.exr)
set_tests_properties(psnr_identical PROPERTIES FIXTURES_REQUIRED renders
                     PASS_REGULAR_EXPRESSION "^identical\n$")
