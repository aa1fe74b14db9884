#include "phongdiff/compare/PixelEncoding.hpp"

#include <cstring>
#include <fstream>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::compare {

PixelEncoding pixelEncodingOf(const std::string& path) {
  // A PNG's signature (8 bytes), then its IHDR chunk: length, type, width, height, bit depth.
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static constexpr unsigned char kExr[4] = {0x76, 0x2f, 0x31, 0x01};
  unsigned char head[25] = {};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, "", "cannot open for reading");
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got >= sizeof kExr && std::memcmp(head, kExr, sizeof kExr) == 0) return PixelEncoding::Linear;
  if (got >= sizeof kPng && std::memcmp(head, kPng, sizeof kPng) == 0)
    return got == sizeof head && head[24] == 16 ? PixelEncoding::Srgb16 : PixelEncoding::Srgb8;
  throw core::InputError(path, "", "not a PNG or EXR image");
}

const char* pixelEncodingName(PixelEncoding encoding) {
  switch (encoding) {
    case PixelEncoding::Srgb8:
      return "sRGB 8-bit";
    case PixelEncoding::Srgb16:
      return "sRGB 16-bit";
    case PixelEncoding::Linear:
      break;
  }
  return "linear";
}

}  // namespace phongdiff::compare
