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
  DiagnosisTest.cpp
  CourseRendererTest.cpp
)
target_link_libraries(diagnose_tests PRIVATE phongdiff::diagnose phongdiff::software
  phongdiff::compare)
if(TARGET phongdiff)  # the command line, run as the app's tests run it
  phongdiff_test(diagnose_cli_tests CliDiagnoseTest.cpp ${PHONGDIFF_TESTS_DIR}/app/CliRun.cpp)
  target_link_libraries(diagnose_cli_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(diagnose_cli_tests PRIVATE PHONGDIFF_EXE="$<TARGET_FILE:phongdiff>"
    COURSE_PYTHON="${course_python}")
  add_dependencies(diagnose_cli_tests phongdiff)
endif()
target_compile_definitions(diagnose_tests PRIVATE
  COURSE_PYTHON="${course_python}"
  DIAGNOSE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
