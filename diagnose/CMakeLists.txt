add_library(phongdiff_diagnose
  src/Diagnosis.cpp
  src/ImageMistakes.cpp
  src/Mistake.cpp
  src/Ranking.cpp
  src/Variant.cpp
  src/VariantRenderer.cpp
  src/VariantSet.cpp
)
add_library(phongdiff::diagnose ALIAS phongdiff_diagnose)
target_include_directories(phongdiff_diagnose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(phongdiff_diagnose PUBLIC phongdiff::scene phongdiff::compare
  PRIVATE phongdiff::software)
phongdiff_warnings(phongdiff_diagnose)

# Unity units (phongdiff_unity): no per-pixel code with flags of its own here.
phongdiff_unity(phongdiff_diagnose 8)
