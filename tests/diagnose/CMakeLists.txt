# The independent renderer (course_renderer.py) needs Python 3 with numpy; without one
# the tests that use it skip.
set(course_python "")
find_program(course_python_candidate NAMES python3)
foreach(candidate /usr/bin/python3 ${course_python_candidate})
  if(NOT course_python AND EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE numpy_missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(numpy_missing EQUAL 0)
      set(course_python ${candidate})
    endif()
  endif()
endforeach()

phongdiff_test(diagnose_tests
  RankingTest.cpp
  ImageMistakesTest.cpp
  CourseRendererTest.cpp
)
target_link_libraries(diagnose_tests PRIVATE phongdiff::diagnose phongdiff::software
  phongdiff::compare)
target_compile_definitions(diagnose_tests PRIVATE
  COURSE_PYTHON="${course_python}"
  DIAGNOSE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
if(TARGET phongdiff)
  add_dependencies(diagnose_tests phongdiff)
  target_compile_definitions(diagnose_tests PRIVATE PHONGDIFF_BINARY="$<TARGET_FILE:phongdiff>")
endif()
