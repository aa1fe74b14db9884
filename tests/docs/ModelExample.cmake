# docs_model_example: the worked example of docs/model.md still holds. Renders h3 with
# the oracle and runs scripts/model-example.py on the example's pixel; the script's
# double result must show the oracle's triangle and agree within 1e-7 (the oracle's
# float storage is 3e-8). -D PHONGDIFF=exe -D PYTHON=exe -D SCENE=h3/scene.json
# -D SCRIPT=model-example.py -D WORK_DIR=dir
file(MAKE_DIRECTORY ${WORK_DIR})
set(exr ${WORK_DIR}/oracle.exr)
execute_process(COMMAND ${PHONGDIFF} render ${SCENE} --shader phong --renderer oracle -o ${exr}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "phongdiff render failed (${rc})")
endif()
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${SCENE} --exr ${exr}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "model-example.py failed (${rc}): ${err}")
endif()
string(REGEX MATCH "visible triangle ([0-9]+)" _ "${out}")
set(triangle ${CMAKE_MATCH_1})
string(REGEX MATCH "oracle.exr: RGB [^\n]*, triangle ([0-9]+), max \\|difference\\| ([^\n]+)" _
       "${out}")
set(shown ${CMAKE_MATCH_1})
set(difference ${CMAKE_MATCH_2})
if(NOT shown STREQUAL triangle)
  message(FATAL_ERROR "the script found triangle ${triangle}, the oracle shows '${shown}':\n${out}")
endif()
# The difference is printed as %.3g: below 1e-7 it has an exponent of -08 or smaller.
if(NOT difference MATCHES "e-(0[89]|[1-9][0-9])$" AND NOT difference STREQUAL "0")
  message(FATAL_ERROR "the script and the oracle differ by '${difference}' (expected < 1e-7):\n"
                      "${out}")
endif()
message(STATUS "triangle ${triangle}, difference from the oracle ${difference}")
