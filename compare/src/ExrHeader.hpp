#pragma once
// The parts of an OpenEXR header that decide how much memory reading the file takes
// and whether we can read it, parsed by us from the bytes so that a lying header is
// refused before OpenEXR allocates for it (it sizes its tables from the data window).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace phongdiff::compare {

struct ExrChannel {
  std::string name;
  int pixelType = 0;  // 0 UINT, 1 HALF, 2 FLOAT, as in the file
  int xSampling = 1;
  int ySampling = 1;
};

struct ExrHeader {
  std::int64_t width = 0;  // of the data window
  std::int64_t height = 0;
  std::int64_t yMin = 0;  // the data window's first line, as chunks name their lines
  bool tiled = false;
  std::int64_t tileWidth = 0;
  std::int64_t tileHeight = 0;
  std::vector<ExrChannel> channels;
  int compression = 0;        // 0: none, as in the file's compression attribute
  std::size_t headerEnd = 0;  // where the chunk offset table starts
};

// Walks the attributes of a single-part scan-line or tiled file, checking that each
// fits in the file. Throws core::InputError(path, "byte N", what was expected).
ExrHeader parseExrHeader(std::string_view bytes, const std::string& path);

// OpenEXR 3.1 copies an uncompressed chunk into the frame buffer by the size the header
// implies, not the size the chunk declares: a data window widened in the header makes it
// read past the chunk (a SIGSEGV, found by ImageMutation). So each chunk of an
// uncompressed file must declare exactly its lines' bytes. Uncompressed tiled files are
// refused (their chunks are not checked). Throws core::InputError.
void checkUncompressedChunks(std::string_view bytes, const ExrHeader& header,
                             const std::string& path);

}  // namespace phongdiff::compare
