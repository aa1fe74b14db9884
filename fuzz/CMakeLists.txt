# The input handling of every fuzz target, in a library of its own: the libFuzzer
# executables below call it, and so does the replay test in tests/fuzz.
add_library(phongdiff_fuzz_inputs
  inputs/ImageInputs.cpp
  inputs/MeshInputs.cpp
  inputs/Promises.cpp
  inputs/SceneLoaderInput.cpp
  inputs/Scratch.cpp
  inputs/Targets.cpp
)
add_library(phongdiff::fuzz_inputs ALIAS phongdiff_fuzz_inputs)
target_include_directories(phongdiff_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The PNG target checks compare's fast PNG path against libpng (compare/src/PngFastDecoder.hpp).
target_include_directories(phongdiff_fuzz_inputs PRIVATE ${PROJECT_SOURCE_DIR}/compare/src)
target_compile_definitions(phongdiff_fuzz_inputs PRIVATE
  PHONGDIFF_FUZZ_SCENE_MESHES="${CMAKE_CURRENT_SOURCE_DIR}/scene_meshes")
target_link_libraries(phongdiff_fuzz_inputs
  PUBLIC phongdiff::scene PRIVATE phongdiff::software phongdiff::compare)
phongdiff_warnings(phongdiff_fuzz_inputs)

if(PHONGDIFF_FUZZ)
  # fuzz_<target>: the names scripts/fuzz.sh runs and fuzz/corpus/<target> seeds.
  foreach(pair scene_loader:SceneLoader obj_reader:ObjReader off_reader:OffReader
               mesh_import:MeshImport png_reader:PngReader exr_reader:ExrReader)
    string(REPLACE ":" ";" parts ${pair})
    list(GET parts 0 target)
    list(GET parts 1 source)
    add_executable(fuzz_${target} ${source}Fuzzer.cpp)
    target_link_libraries(fuzz_${target} PRIVATE phongdiff::fuzz_inputs)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    phongdiff_warnings(fuzz_${target})
  endforeach()
endif()
