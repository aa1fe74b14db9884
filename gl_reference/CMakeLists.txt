# GLSL reference renderer on OSMesa or EGL (llvmpipe / softpipe, or a GPU), see
# docs/gl_reference.md.

# GLAD 2 loader for GL 3.3 core, generated into the build tree at configure time and
# never committed. --reproducible uses the specification bundled with glad: no network.
set(PHONGDIFF_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
if(NOT EXISTS ${PHONGDIFF_GLAD_DIR}/src/gl.c OR NOT EXISTS ${PHONGDIFF_GLAD_DIR}/include/glad/gl.h)
  find_program(PHONGDIFF_GLAD_EXECUTABLE glad REQUIRED)
  execute_process(
    COMMAND ${PHONGDIFF_GLAD_EXECUTABLE} --api gl:core=3.3 --out-path ${PHONGDIFF_GLAD_DIR}
            --reproducible --quiet c
    RESULT_VARIABLE glad_result
    ERROR_VARIABLE glad_error)
  if(NOT glad_result EQUAL 0 OR NOT EXISTS ${PHONGDIFF_GLAD_DIR}/src/gl.c)
    message(FATAL_ERROR "glad failed to generate the GL 3.3 core loader: ${glad_error}")
  endif()
endif()

# Generated code: built without our warning flags.
add_library(phongdiff_glad STATIC ${PHONGDIFF_GLAD_DIR}/src/gl.c)
target_include_directories(phongdiff_glad SYSTEM PUBLIC ${PHONGDIFF_GLAD_DIR}/include)
set_target_properties(phongdiff_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The GLSL sources are compiled into the binary (no file reads at run time).
set(PHONGDIFF_SHADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong_model.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fragment_outputs.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gouraud_vertex.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/gouraud_fragment.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong_vertex.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong_fragment.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/primitive_id_geometry.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/flat_vertex.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/flat_geometry.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/flat_fragment.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/probe_vertex.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/probe_fragment.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/explain_uniforms.glsl)
set(PHONGDIFF_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
add_custom_command(
  OUTPUT ${PHONGDIFF_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PHONGDIFF_EMBEDDED_SHADERS} "-DSOURCES=${PHONGDIFF_SHADERS}"
          -DHEADER=ShaderSources.hpp -DNAMESPACE=phongdiff::gl_reference::shaders
          -DNAME_PART=NAME_WE -DDELIMITER=glsl -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PHONGDIFF_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(phongdiff_gl_reference
  src/GlRenderer.cpp
  src/GlRendererExplain.cpp
  src/GlProbe.cpp
  src/GlMemoryNeed.cpp
  src/GlOptions.cpp
  src/GlContext.cpp
  src/GlContextInfo.cpp
  src/MakeGlContext.cpp
  src/GalliumScreen.cpp
  src/ScopedEnvironment.cpp
  src/EglLibrary.cpp
  src/EglDisplays.cpp
  src/EglContext.cpp
  src/GlSurvey.cpp
  src/GlProgram.cpp
  src/Framebuffer.cpp
  src/GlMesh.cpp
  src/ShadingProgram.cpp
  ${PHONGDIFF_EMBEDDED_SHADERS})
add_library(phongdiff::gl_reference ALIAS phongdiff_gl_reference)
target_include_directories(phongdiff_gl_reference
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The soname of a library found now, for dlopen at run time.
function(phongdiff_soname library out)
  execute_process(COMMAND objdump -p ${library} OUTPUT_VARIABLE headers)
  string(REGEX MATCH "SONAME +([^\n ]+)" ignored "${headers}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "cannot read the soname of ${library} (objdump -p)")
  endif()
  set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

# libOSMesa and libEGL are opened on first use (src/OsmesaLibrary.cpp, src/EglLibrary.cpp),
# not linked: they bring Mesa's LLVM, about 400,000 relocations, which every phongdiff
# process would pay for at start-up. Only their headers are needed here, and their sonames.
find_path(PHONGDIFF_EGL_INCLUDE_DIR EGL/egl.h REQUIRED DOC "EGL headers (libegl-dev)")
find_library(PHONGDIFF_EGL_LIBRARY NAMES EGL REQUIRED DOC "libEGL (libegl-dev)")
phongdiff_soname(${PHONGDIFF_EGL_LIBRARY} egl_soname)
target_compile_definitions(phongdiff_gl_reference PRIVATE PHONGDIFF_EGL_SONAME="${egl_soname}")
target_include_directories(phongdiff_gl_reference SYSTEM PRIVATE ${PHONGDIFF_EGL_INCLUDE_DIR})

# OSMesa is optional: Mesa 25.1 removed it. Without it the GL reference runs on EGL alone,
# and no source file includes <GL/osmesa.h>.
set(PHONGDIFF_HAVE_OSMESA OFF)
if(PHONGDIFF_OSMESA)
  pkg_check_modules(OSMESA IMPORTED_TARGET GLOBAL osmesa)
  if(OSMESA_FOUND)
    set(PHONGDIFF_HAVE_OSMESA ON)
  else()
    message(STATUS "OSMesa not found: the GL reference is built for EGL only")
  endif()
endif()
# For bench/ and tests/ (a cache entry, so that every directory sees it).
set(PHONGDIFF_HAVE_OSMESA ${PHONGDIFF_HAVE_OSMESA} CACHE INTERNAL "OSMesa is built in")
if(PHONGDIFF_HAVE_OSMESA)
  find_library(PHONGDIFF_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
  phongdiff_soname(${PHONGDIFF_OSMESA_LIBRARY} osmesa_soname)
  target_sources(phongdiff_gl_reference PRIVATE src/OsmesaLibrary.cpp src/OsmesaContext.cpp)
  target_compile_definitions(phongdiff_gl_reference PRIVATE
    PHONGDIFF_OSMESA_SONAME="${osmesa_soname}" PHONGDIFF_HAVE_OSMESA=1)
  target_include_directories(phongdiff_gl_reference PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()
target_link_libraries(phongdiff_gl_reference
  PUBLIC phongdiff::scene
  PRIVATE phongdiff_glad ${CMAKE_DL_LIBS})
phongdiff_warnings(phongdiff_gl_reference)

# Unity units (phongdiff_unity): no per-pixel code with flags of its own here.
phongdiff_unity(phongdiff_gl_reference 13)
