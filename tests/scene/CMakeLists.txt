phongdiff_test(scene_tests
  AssimpImportTest.cpp
  CameraTest.cpp
  FramingTest.cpp
  RenderOptionWordsTest.cpp
  GltfImportTest.cpp
  MeshFileTest.cpp
  MeshMutationTest.cpp
  MeshTopology.cpp
  ObjReaderTest.cpp
  OffReaderTest.cpp
  PhongModelLanesTest.cpp
  PhongModelTest.cpp
  PlyReaderTest.cpp
  PolygonCoverage.cpp
  PolygonTriangulatorTest.cpp
  PreparedFrameTest.cpp
  PrimitivesTest.cpp
  SceneLoaderErrorsTest.cpp
  SceneLoaderJsonTextTest.cpp
  SceneLoaderLimitsTest.cpp
  SceneLoaderTest.cpp
  VertexNormalsTest.cpp
)
target_link_libraries(scene_tests PRIVATE phongdiff::scene GTest::gmock)
# The eight-lane model's tests run AVX2 code (they skip where the CPU has none).
set_source_files_properties(PhongModelLanesTest.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
