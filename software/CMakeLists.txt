add_library(phongdiff_software
  src/BandShader.cpp
  src/BandSpansAvx2.cpp
  src/BandWinnersAvx2.cpp
  src/BandShaderAvx2.cpp
  src/Clipper.cpp
  src/MemoryNeed.cpp
  src/Pipeline.cpp
  src/PipelineBand.cpp
  src/PipelineBinning.cpp
  src/PipelineShade.cpp
  src/PipelineTrace.cpp
  src/PlaneSetupAvx2.cpp
  src/RenderThreads.cpp
  src/SimdKernel.cpp
  src/SoftwareRenderer.cpp
  src/StageTimer.cpp
  src/TileRasterizer.cpp
  src/TileRasterizerAvx2.cpp
  src/TriangleSetup.cpp
  src/TriangleSetupAvx2.cpp
  src/VertexLightingAvx2.cpp
  src/VertexTransform.cpp
  src/VertexTransformAvx2.cpp
)
add_library(phongdiff::software ALIAS phongdiff_software)
target_include_directories(phongdiff_software PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(phongdiff_software PUBLIC phongdiff::scene PRIVATE Threads::Threads)
# Every float operation rounded as written (no FMA contraction), as the documented
# rules assume, so the result does not depend on -march. -fno-math-errno only lets
# sqrt compile to one instruction; it changes no value.
target_compile_options(phongdiff_software PRIVATE -ffp-contract=off -fno-math-errno)
# The eight-lane kernels: the shading pass and vertex lighting, the visibility pass,
# binning's band spans, the band's winner list and triangle setup, the vertex transform and
# the interpolation planes. They run only after a runtime check of the CPU (AVX2 and FMA3).
# -mfma only makes the explicit fused multiply-adds (planes evaluated as llvmpipe does)
# available: with -ffp-contract=off no other operation is fused, so the lanes round as the
# scalar code does.
set_source_files_properties(
  src/BandShaderAvx2.cpp src/VertexLightingAvx2.cpp src/TileRasterizerAvx2.cpp src/BandSpansAvx2.cpp
  src/BandWinnersAvx2.cpp src/TriangleSetupAvx2.cpp src/VertexTransformAvx2.cpp src/PlaneSetupAvx2.cpp
  PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
phongdiff_warnings(phongdiff_software)
