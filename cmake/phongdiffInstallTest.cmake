# cmake -DBUILD_DIR=... -DEXAMPLE_DIR=... -DWORK_DIR=... [-DEXAMPLE_ARGS=...] -P phongdiffInstallTest.cmake
# Installs the build into WORK_DIR/prefix, configures and builds the example project against
# it with find_package(phongdiff) and runs its tests: the installed package as a user meets
# it. EXAMPLE_ARGS (a list) go to the example's configure: the compiler and sanitizer flags
# of a sanitizer build, whose archives need its runtime.
foreach(var BUILD_DIR EXAMPLE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

run("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run("configure the example" ${CMAKE_COMMAND} -S "${EXAMPLE_DIR}" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" ${EXAMPLE_ARGS})
run("build the example" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("the example's tests" ${CMAKE_CTEST_COMMAND} --test-dir "${WORK_DIR}/build"
    --output-on-failure)
file(REMOVE_RECURSE "${WORK_DIR}")
