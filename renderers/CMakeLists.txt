# The one place that knows every renderer: makes one by scene::RendererKind, says how much
# memory it needs, and explains a pixel with all of them. Used by app/ (and the Python
# module); report/ and perf/ take a maker function instead, so they stay independent of it.
add_library(phongdiff_renderers
  src/PixelExplain.cpp
  src/RendererFactory.cpp
)
add_library(phongdiff::renderers ALIAS phongdiff_renderers)
target_include_directories(phongdiff_renderers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# gl_reference is public: makeRenderer takes its GlOptions (platform and device).
target_link_libraries(phongdiff_renderers PUBLIC phongdiff::scene phongdiff::gl_reference
  PRIVATE phongdiff::software)
phongdiff_warnings(phongdiff_renderers)
