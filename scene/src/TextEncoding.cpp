#include "phongdiff/scene/TextEncoding.hpp"

#include <cstdint>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"

namespace phongdiff::scene {

namespace {

void appendUtf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out.push_back(static_cast<char>(c));
  } else if (c < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (c >> 6)));
    out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
  } else if (c < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (c >> 12)));
    out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (c >> 18)));
    out.push_back(static_cast<char>(0x80 | ((c >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
  }
}

std::string fromUtf16(std::string_view bytes, bool bigEndian, const std::string& file) {
  if (bytes.size() % 2 != 0)
    throw core::InputError(file, "byte " + std::to_string(bytes.size() - 1),
                           "expected UTF-16 (it has a byte-order mark) of an even number of "
                           "bytes, the last one is alone");
  const auto unit = [&](std::size_t at) {
    const auto hi = static_cast<unsigned char>(bytes[at + (bigEndian ? 0 : 1)]);
    const auto lo = static_cast<unsigned char>(bytes[at + (bigEndian ? 1 : 0)]);
    return static_cast<std::uint32_t>(hi << 8 | lo);
  };
  const auto unpaired = [&](std::size_t at) {
    return core::InputError(file, "byte " + std::to_string(at),
                            "expected UTF-16 (it has a byte-order mark), found an unpaired "
                            "surrogate");
  };
  std::string out;
  out.reserve(bytes.size() / 2);
  for (std::size_t at = 2; at < bytes.size(); at += 2) {  // after the byte-order mark
    std::uint32_t c = unit(at);
    if (c >= 0xDC00 && c <= 0xDFFF) throw unpaired(at);
    if (c >= 0xD800 && c <= 0xDBFF) {
      if (at + 2 >= bytes.size()) throw unpaired(at);
      const std::uint32_t low = unit(at + 2);
      if (low < 0xDC00 || low > 0xDFFF) throw unpaired(at);
      c = 0x10000 + ((c - 0xD800) << 10) + (low - 0xDC00);
      at += 2;
    }
    appendUtf8(out, c);
  }
  return out;
}

}  // namespace

bool hasUtf16ByteOrderMark(std::string_view bytes) {
  return bytes.size() >= 2 &&
         ((bytes[0] == '\xFF' && bytes[1] == '\xFE') || (bytes[0] == '\xFE' && bytes[1] == '\xFF'));
}

std::string decodeText(std::string bytes, const std::string& file) {
  if (bytes.starts_with("\xEF\xBB\xBF")) return bytes.substr(3);
  if (hasUtf16ByteOrderMark(bytes)) return fromUtf16(bytes, bytes[0] == '\xFE', file);
  return bytes;
}

std::string readText(const std::string& path) {
  return decodeText(readTextFile(path), path);
}

}  // namespace phongdiff::scene
