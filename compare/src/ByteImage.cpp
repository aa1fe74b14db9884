#include "phongdiff/compare/ByteImage.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>

#include "HugePages.hpp"
#include "MappedFile.hpp"
#include "PngFastDecoder.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::compare {

core::Image toImage(const ByteImage& image) {
  float value[256];
  for (int k = 0; k < 256; ++k) value[k] = static_cast<float>(k / 255.0);
  core::Image out;
  out.width = image.width;
  out.height = image.height;
  resizeWithHugePages(out.rgba, image.rgba.size());
  for (std::size_t i = 0; i < image.rgba.size(); ++i) out.rgba[i] = value[image.rgba[i]];
  return out;
}

std::optional<ByteImage> readByteImage(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw core::InputError(path, "", "is a directory, expected a PNG or EXR file");
  // The signature first, of a regular file only (a FIFO would block; MappedFile refuses it):
  // an EXR is not mapped twice.
  static constexpr char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (std::filesystem::is_regular_file(path, ec)) {
    char head[8] = {};
    std::ifstream in(path, std::ios::binary);
    if (in && in.read(head, sizeof head) && std::memcmp(head, kPng, sizeof head) != 0)
      return std::nullopt;
  }
  const MappedFile file(path);  // its errors are readImage's
  return decodePngFastBytes(file.bytes(), path);
}

}  // namespace phongdiff::compare
