# The Python module (python/): on by default when pybind11 and the Python headers are
# found. It links the static libraries into a shared object, so python/CMakeLists.txt
# builds those as position-independent code (the executables are unchanged). A sanitizer build leaves it off by default: an ASan
# module needs libasan preloaded into the interpreter.
# The module is for the system's interpreter (install-python.sh installs it there), not
# another python3 earlier on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
set(_phongdiff_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND AND NOT PHONGDIFF_SANITIZE AND NOT PHONGDIFF_FUZZ)
  set(_phongdiff_python_default ON)
endif()
option(PHONGDIFF_PYTHON "Build the Python module (import phongdiff)" ${_phongdiff_python_default})
if(PHONGDIFF_PYTHON)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "PHONGDIFF_PYTHON needs pybind11-dev and python3-dev")
  endif()
endif()
