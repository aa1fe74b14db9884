# import phongdiff: the extension module _phongdiff and the pure-Python package around it,
# laid out in ${CMAKE_BINARY_DIR}/python (the tests' PYTHONPATH; install-python.sh copies it).
set(PHONGDIFF_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
pybind11_add_module(_phongdiff
  src/Module.cpp
  src/ImageArrays.cpp
  src/JsonBridge.cpp
  src/SceneBindings.cpp
  src/RenderBindings.cpp
  src/RenderOptionsFromPython.cpp
  src/CompareBindings.cpp
  src/DiagnoseBindings.cpp
)
target_link_libraries(_phongdiff PRIVATE
  phongdiff::scene phongdiff::renderers phongdiff::gl_reference phongdiff::compare
  phongdiff::report phongdiff::diagnose phongdiff::core)
phongdiff_warnings(_phongdiff)
set_property(TARGET phongdiff_core phongdiff_scene phongdiff_software phongdiff_gl_reference
  phongdiff_glad phongdiff_renderers phongdiff_compare phongdiff_report phongdiff_diagnose
  PROPERTY POSITION_INDEPENDENT_CODE ON)
set_target_properties(_phongdiff PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PHONGDIFF_PYTHON_DIR}/phongdiff)
target_compile_definitions(_phongdiff PRIVATE PHONGDIFF_VERSION="${PROJECT_VERSION}")

set(_package_files __init__.py __init__.pyi _phongdiff.pyi py.typed pytest_phongdiff.py)
foreach(f ${_package_files})
  configure_file(phongdiff/${f} ${PHONGDIFF_PYTHON_DIR}/phongdiff/${f} COPYONLY)
endforeach()
