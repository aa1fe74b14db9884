# data/scenes/default.json is compiled into the library so that the binary needs no data
# files; configure_file only rewrites the generated source when the scene changed.
set(PHONGDIFF_DEFAULT_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/../data/scenes/default.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PHONGDIFF_DEFAULT_SCENE})
file(READ ${PHONGDIFF_DEFAULT_SCENE} PHONGDIFF_DEFAULT_SCENE_TEXT)
string(FIND "${PHONGDIFF_DEFAULT_SCENE_TEXT}" ")pd_json" PHONGDIFF_DELIMITER_AT)
if(NOT PHONGDIFF_DELIMITER_AT EQUAL -1)
  message(FATAL_ERROR "default.json contains the raw string delimiter )pd_json")
endif()
configure_file(src/DefaultSceneText.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultSceneText.cpp
  @ONLY)

add_library(phongdiff_scene
  src/AssimpChecks.cpp
  src/AssimpImport.cpp
  src/Bounds.cpp
  src/Camera.cpp
  src/Framing.cpp
  src/GltfImport.cpp
  src/ImageSize.cpp
  src/ImportSummary.cpp
  src/JsonNode.cpp
  src/JsonText.cpp
  src/MeshImport.cpp
  src/MeshSpec.cpp
  src/ModelSceneFile.cpp
  src/ObjReader.cpp
  src/OffReader.cpp
  src/PlyHeader.cpp
  src/PlyReader.cpp
  src/PainterOrder.cpp
  src/RenderOptionWords.cpp
  src/PolygonTriangulator.cpp
  src/PreparedFrame.cpp
  src/Primitives.cpp
  src/ScalarLaneRules.cpp
  src/SceneLoader.cpp
  src/StlReader.cpp
  src/TextEncoding.cpp
  src/Transform.cpp
  src/SceneFrame.cpp
  src/VertexNormals.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/DefaultSceneText.cpp
)
add_library(phongdiff::scene ALIAS phongdiff_scene)
target_include_directories(phongdiff_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(phongdiff_scene PUBLIC phongdiff::core glm::glm nlohmann_json::nlohmann_json PRIVATE PkgConfig::ASSIMP)
# The illumination model is header code: every float operation rounded as written (no
# FMA contraction) wherever it is compiled, so the result does not depend on -march.
target_compile_options(phongdiff_scene PUBLIC -ffp-contract=off)
phongdiff_warnings(phongdiff_scene)

# Unity units (phongdiff_unity): no per-pixel code with flags of its own here.
phongdiff_unity(phongdiff_scene 8)
