add_library(phongdiff_compare
  src/AntiAliasing.cpp
  src/ByteImage.cpp
  src/Colormap.cpp
  src/Comparison.cpp
  src/ComparisonInputs.cpp
  src/ComparisonPictures.cpp
  src/ComparisonSummary.cpp
  src/ComparisonMemory.cpp
  src/CvImage.cpp
  src/DifferenceClasses.cpp
  src/EdgeMask.cpp
  src/Figures.cpp
  src/Flip.cpp
  src/FlipPictures.cpp
  src/FlipExposureRange.cpp
  src/FlipFigures.cpp
  src/FlipFilters.cpp
  src/FlipKernelAvx2.cpp
  src/FlipKernelScalar.cpp
  src/FlipKernels.cpp
  src/FlipOptions.cpp
  src/FlipPass.cpp
  src/FlipPooling.cpp
  src/FlipSrgb.cpp
  src/ErrorMap.cpp
  src/ExrCodec.cpp
  src/ExrHeader.cpp
  src/ExrScanlineDecoder.cpp
  src/Heatmap.cpp
  src/TriptychGrid.cpp
  src/ImageIO.cpp
  src/MappedFile.cpp
  src/Metrics.cpp
  src/NonFinite.cpp
  src/PictureDrawing.cpp
  src/PictureRegion.cpp
  src/PixelEncoding.cpp
  src/PngCodec.cpp
  src/PngEncoder.cpp
  src/PngFastDecoder.cpp
  src/PngUnfilter.cpp
  src/ScaleBar.cpp
  src/SignedHeatmap.cpp
  src/StructuralSimilarity.cpp
  src/Triptych.cpp
  src/WorstPixels.cpp
)
add_library(phongdiff::compare ALIAS phongdiff_compare)
target_include_directories(phongdiff_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Images are read by libpng, our scan-line EXR decoder on libdeflate, and OpenEXR for the
# other EXRs (their faults become our one-line errors; OpenCV's decoders print their own
# lines); OpenCV draws the pictures and libpng encodes them (not OpenCV's imgcodecs, whose
# dependencies cost a quarter of a second at every start). All private:
# no public header names their types.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng16)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
# libdeflate inflates the ZIP chunks of scan-line EXRs (ExrScanlineDecoder.cpp) and the IDAT
# stream of common PNGs (PngFastDecoder.cpp): several times as fast as zlib, which OpenEXR 3.1
# and libpng use (docs/compare-speed.md).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# zlib itself for the PNG pictures: level 1, RLE, compressed in strips on every core
# (PngEncoder.cpp); libpng links it anyway.
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
target_link_libraries(phongdiff_compare
  PUBLIC phongdiff::scene nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc PkgConfig::LIBPNG PkgConfig::OPENEXR
          PkgConfig::LIBDEFLATE PkgConfig::ZLIB
          Threads::Threads)
phongdiff_warnings(phongdiff_compare)
# The eight-lane ꟻLIP kernel alone is built for AVX2 and FMA; FlipKernels.cpp picks it at run
# time where the CPU has both (docs/flip.md).
set_source_files_properties(src/FlipKernelAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
