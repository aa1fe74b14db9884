# Installs phongdiff as a CMake package: the executable (phongdiff::phongdiff, with
# phongdiff_add_image_test), and the libraries with their public headers as the C++ API
# (phongdiff::core, phongdiff::scene, phongdiff::compare, ...; docs/cpp-api.md).
#
# The libraries install as the static archives the executable is built from: the installed
# API is the code that was tested, compiled alike (no -fPIC, no symbol interposition in the
# per-pixel loops), and no runtime search path to set. Their private dependencies stay out
# of the public headers but must still be linked by a user; the export names them
# ($<LINK_ONLY:...>) and phongdiffConfig.cmake finds each of them again.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PHONGDIFF_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/phongdiff)

# Every library folder, lowest layer first; each installs its include/ tree.
set(PHONGDIFF_INSTALLED_LIBRARIES
    core scene software gl_reference renderers compare report diagnose perf)

# The include directories a target gives its users: its source tree while building, the
# installed include/ once installed. Set here, so that the libraries' own CMakeLists.txt
# keep their one plain target_include_directories line.
function(_phongdiff_install_interface target)
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs ${target} ${property})
    if(dirs)
      list(TRANSFORM dirs REPLACE "^(.+)$" "$<BUILD_INTERFACE:\\1>")
      set_property(TARGET ${target} PROPERTY ${property} ${dirs})
    endif()
  endforeach()
endfunction()

set(installed_targets)
foreach(lib IN LISTS PHONGDIFF_INSTALLED_LIBRARIES)
  if(NOT TARGET phongdiff_${lib})
    continue()
  endif()
  _phongdiff_install_interface(phongdiff_${lib})
  target_include_directories(phongdiff_${lib} INTERFACE
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(phongdiff_${lib} PROPERTIES EXPORT_NAME ${lib})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${lib}/include/ TYPE INCLUDE)
  list(APPEND installed_targets phongdiff_${lib})
endforeach()
# The generated GL loader is linked into gl_reference (privately): its archive comes along,
# its header does not.
if(TARGET phongdiff_glad)
  _phongdiff_install_interface(phongdiff_glad)
  set_target_properties(phongdiff_glad PROPERTIES EXPORT_NAME glad)
  list(APPEND installed_targets phongdiff_glad)
endif()

install(TARGETS phongdiff ${installed_targets} EXPORT phongdiffTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT phongdiffTargets NAMESPACE phongdiff:: DESTINATION ${PHONGDIFF_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/phongdiffConfig.cmake.in
  ${CMAKE_BINARY_DIR}/phongdiffConfig.cmake INSTALL_DESTINATION ${PHONGDIFF_CMAKE_INSTALL_DIR})
# The suite format and the command line may change between minor versions before 1.0.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/phongdiffConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/phongdiffConfig.cmake
              ${CMAKE_BINARY_DIR}/phongdiffConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/phongdiffImageTest.cmake
              ${CMAKE_CURRENT_LIST_DIR}/OpenCVModules.cmake
        DESTINATION ${PHONGDIFF_CMAKE_INSTALL_DIR})
