add_library(phongdiff_scene
  src/Camera.cpp
  src/PainterOrder.cpp
  src/VertexNormals.cpp
)
add_library(phongdiff::scene ALIAS phongdiff_scene)
target_include_directories(phongdiff_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(phongdiff_scene PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE PkgConfig::ASSIMP)
phongdiff_warnings(phongdiff_scene)
