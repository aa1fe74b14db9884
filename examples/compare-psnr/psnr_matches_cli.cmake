# cmake -DPHONGDIFF=... -DPSNR=... -DWORK_DIR=... -P psnr_matches_cli.cmake
# Two renders of the built-in scene (Gouraud, Phong); psnr must print the PSNR that
# `phongdiff compare` writes, digit for digit (both print the shortest exact text).
file(MAKE_DIRECTORY "${WORK_DIR}")
function(run out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${rc}): ${text}${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

foreach(shader gouraud phong)
  run(ignored "${PHONGDIFF}" render --shader ${shader} --size 64x64 -o "${WORK_DIR}/${shader}.exr")
endforeach()
run(printed "${PSNR}" "${WORK_DIR}/gouraud.exr" "${WORK_DIR}/phong.exr")
run(ignored "${PHONGDIFF}" compare "${WORK_DIR}/gouraud.exr" "${WORK_DIR}/phong.exr"
    --json "${WORK_DIR}/metrics.json")
file(READ "${WORK_DIR}/metrics.json" json)
# The top-level psnr_db (indented by two: the nested blocks have their own) as written;
# string(JSON) would reformat the number.
string(REGEX MATCH "\n  \"psnr_db\": ([-+.0-9eE]+)" ignored "${json}")
set(expected "${CMAKE_MATCH_1}")
if(NOT printed STREQUAL "PSNR ${expected} dB\n")
  message(FATAL_ERROR "psnr printed '${printed}', phongdiff compare wrote psnr_db ${expected}")
endif()
message(STATUS "psnr and phongdiff compare agree: ${expected} dB")
