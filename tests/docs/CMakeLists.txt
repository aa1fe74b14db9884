# docs_links: every file README.md and docs/*.md cite is in the repository.
# docs_links_finds_faults: the check finds the five faults planted in fixture/.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py)
  add_test(NAME docs_links COMMAND Python3::Interpreter ${check} ${CMAKE_SOURCE_DIR})
  add_test(NAME docs_links_finds_faults
    COMMAND Python3::Interpreter ${check} ${CMAKE_CURRENT_SOURCE_DIR}/fixture)
  set_tests_properties(docs_links_finds_faults PROPERTIES
    PASS_REGULAR_EXPRESSION "2 documents, 5 faults")
  # library_messages_name_no_flags: no "--flag" in a library's string literals; the
  # check finds the one planted in flag_fixture/.
  set(flags ${CMAKE_CURRENT_SOURCE_DIR}/check_library_flags.py)
  add_test(NAME library_messages_name_no_flags COMMAND Python3::Interpreter ${flags}
    ${CMAKE_SOURCE_DIR})
  add_test(NAME library_messages_check_finds_flags COMMAND Python3::Interpreter ${flags}
    ${CMAKE_CURRENT_SOURCE_DIR}/flag_fixture)
  set_tests_properties(library_messages_check_finds_flags PROPERTIES
    PASS_REGULAR_EXPRESSION "^report/src/Planted.cpp:3: --case in .*\n1 flag names")
endif()

# docs_model_example: docs/model.md's worked pixel of h3, when the course data is here.
if(Python3_Interpreter_FOUND AND TARGET phongdiff AND EXISTS ${PHONGDIFF_SHARED_DATA}/h3/scene.json)
  add_test(NAME docs_model_example
    COMMAND ${CMAKE_COMMAND} -DPHONGDIFF=$<TARGET_FILE:phongdiff>
            -DPYTHON=${Python3_EXECUTABLE} -DSCENE=${PHONGDIFF_SHARED_DATA}/h3/scene.json
            -DSCRIPT=${CMAKE_SOURCE_DIR}/scripts/model-example.py
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/model-example
            -P ${CMAKE_CURRENT_SOURCE_DIR}/ModelExample.cmake)
  set_tests_properties(docs_model_example PROPERTIES TIMEOUT 120)
endif()
