# The Python module's tests (pytest), one CTest test per file, against the module of this
# build (PYTHONPATH) and the phongdiff executable of this build (the CLI they agree with).
# pytest makes --basetemp itself, not its parent.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(GLOB python_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${python_test_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python_${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -p pytester
            --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp/${name} ${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PHONGDIFF_PYTHON_DIR};PHONGDIFF_EXE=$<TARGET_FILE:phongdiff>;PHONGDIFF_SOURCE_DIR=${CMAKE_SOURCE_DIR};PHONGDIFF_PYTHON_BUILD=${PHONGDIFF_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
