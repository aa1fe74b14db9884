# The three OpenCV modules phongdiff uses, found one by one: core and imgproc (compare
# draws its pictures with them) and imgcodecs (only the tests, which write images with an
# encoder that is not ours). Debian's OpenCVConfig.cmake comes only with libopencv-dev,
# which depends on every module's -dev package (contrib, dnn, viz with VTK, highgui,
# videoio with its codecs): hundreds of packages more to install for three libraries.
# Each becomes the imported target opencv_<module> that OpenCVConfig.cmake would define.
# The installed package (phongdiffConfig.cmake) asks only for the two that compare links.
if(NOT PHONGDIFF_OPENCV_MODULES)
  set(PHONGDIFF_OPENCV_MODULES core imgproc imgcodecs)
endif()
find_path(PHONGDIFF_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module IN LISTS PHONGDIFF_OPENCV_MODULES)
  if(TARGET opencv_${module})
    continue()
  endif()
  find_library(PHONGDIFF_OPENCV_${module} NAMES opencv_${module} REQUIRED)
  add_library(opencv_${module} UNKNOWN IMPORTED)
  set_target_properties(opencv_${module} PROPERTIES
    IMPORTED_LOCATION ${PHONGDIFF_OPENCV_${module}}
    INTERFACE_INCLUDE_DIRECTORIES ${PHONGDIFF_OPENCV_INCLUDE_DIR})
endforeach()
