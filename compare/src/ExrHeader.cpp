#include "ExrHeader.hpp"

#include <cstring>

#include "Printable.hpp"
#include "phongdiff/scene/InputError.hpp"

namespace phongdiff::compare {

namespace {

// Version field flags (OpenEXR file layout).
constexpr std::uint32_t kTiledFlag = 0x200;
constexpr std::uint32_t kLongNamesFlag = 0x400;
constexpr std::uint32_t kDeepFlag = 0x800;
constexpr std::uint32_t kMultiPartFlag = 0x1000;

// A cursor over the header bytes whose every read is checked against the end.
class Cursor {
 public:
  Cursor(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  std::size_t offset() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw scene::InputError(path_, "byte " + std::to_string(pos_), what);
  }
  std::int32_t int32() {
    need(4, "a 32-bit integer");
    std::uint32_t v = 0;  // little-endian in the file
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes_[pos_ + i]);
    pos_ += 4;
    return static_cast<std::int32_t>(v);
  }
  unsigned char byte() {
    need(1, "a byte");
    return static_cast<unsigned char>(bytes_[pos_++]);
  }
  // A null-terminated name of at most maxLength characters.
  std::string name(std::size_t maxLength) {
    const std::size_t end = bytes_.find('\0', pos_);
    if (end == std::string_view::npos || end - pos_ > maxLength)
      fail("expected a name of at most " + std::to_string(maxLength) +
           " characters ended by a null byte");
    std::string s(bytes_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return s;
  }
  void need(std::uint64_t n, const std::string& what) const {
    if (n > bytes_.size() - pos_)
      fail("expected " + what + " of " + std::to_string(n) + " bytes, file ends after " +
           std::to_string(bytes_.size() - pos_));
  }
  void skip(std::uint64_t n) {
    need(n, "fields");
    pos_ += static_cast<std::size_t>(n);
  }

 private:
  std::string_view bytes_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

std::vector<ExrChannel> readChannels(Cursor& c, std::size_t end, std::size_t maxName) {
  std::vector<ExrChannel> channels;
  while (true) {
    if (c.offset() >= end) c.fail("expected the channel list to end with a null byte");
    ExrChannel ch;
    ch.name = c.name(maxName);
    if (ch.name.empty()) break;
    // Each channel's 16 bytes of fields lie inside the attribute, not merely the file.
    if (end < c.offset() + 16)
      c.fail("channel " + printable(ch.name) +
             " has its 16 bytes of fields beyond the channel list");
    ch.pixelType = c.int32();
    c.skip(4);  // pLinear and reserved
    c.need(8, "channel sampling");
    ch.xSampling = c.int32();
    ch.ySampling = c.int32();
    if (ch.pixelType < 0 || ch.pixelType > 2)
      c.fail("channel " + printable(ch.name) + " has pixel type " + std::to_string(ch.pixelType) +
             "; expected 0 (UINT), 1 (HALF) or 2 (FLOAT)");
    channels.push_back(ch);
  }
  if (c.offset() != end) c.fail("expected the channel list to fill its attribute");
  return channels;
}

}  // namespace

ExrHeader parseExrHeader(std::string_view bytes, const std::string& path) {
  Cursor c(bytes, path);
  c.need(8, "the magic number and version");
  c.skip(4);  // magic, checked by the caller
  const auto version = static_cast<std::uint32_t>(c.int32());
  if ((version & 0xff) != 2)
    throw scene::InputError(
        path, "byte 4", "file format version " + std::to_string(version & 0xff) + "; expected 2");
  if ((version & (kDeepFlag | kMultiPartFlag)) != 0)
    throw scene::InputError(path, "byte 4",
                            "deep or multi-part file; expected a single-part scan-line or "
                            "tiled image");
  const std::size_t maxName = (version & kLongNamesFlag) != 0 ? 255 : 31;
  ExrHeader header;
  header.tiled = (version & kTiledFlag) != 0;
  bool haveWindow = false;
  while (true) {
    const std::size_t at = c.offset();
    const std::string name = c.name(maxName);
    if (name.empty()) break;  // end of the header
    const std::string type = c.name(maxName);
    const std::int32_t size = c.int32();
    if (size < 0) c.fail("attribute '" + printable(name) + "' has a negative size");
    c.need(static_cast<std::uint64_t>(size), "attribute '" + printable(name) + "'");
    const std::size_t end = c.offset() + static_cast<std::size_t>(size);
    if (name == "dataWindow") {
      if (type != "box2i" || size != 16)
        throw scene::InputError(path, "byte " + std::to_string(at),
                                "expected dataWindow to be a box2i of 16 bytes");
      const std::int64_t xMin = c.int32(), yMin = c.int32(), xMax = c.int32(), yMax = c.int32();
      header.width = xMax - xMin + 1;
      header.height = yMax - yMin + 1;
      if (header.width < 1 || header.height < 1)
        throw scene::InputError(path, "byte " + std::to_string(at),
                                "data window is empty; expected max >= min");
      haveWindow = true;
    } else if (name == "channels") {
      if (type != "chlist")
        throw scene::InputError(path, "byte " + std::to_string(at),
                                "expected channels to be a chlist");
      header.channels = readChannels(c, end, maxName);
    } else if (name == "compression" && type == "compression") {
      if (size != 1)
        throw scene::InputError(path, "byte " + std::to_string(at),
                                "expected compression to be 1 byte");
      header.compression = c.byte();
    } else if (name == "tiles" && type == "tiledesc") {
      if (size != 9)
        throw scene::InputError(path, "byte " + std::to_string(at),
                                "expected tiles to be a tiledesc of 9 bytes");
      header.tileWidth = static_cast<std::uint32_t>(c.int32());
      header.tileHeight = static_cast<std::uint32_t>(c.int32());
    }
    c.skip(end - c.offset());
  }
  header.headerEnd = c.offset();
  if (!haveWindow || header.channels.empty())
    throw scene::InputError(path, "byte " + std::to_string(c.offset()),
                            "expected a header with dataWindow and channels");
  if (header.tiled && (header.tileWidth < 1 || header.tileHeight < 1))
    throw scene::InputError(path, "byte " + std::to_string(c.offset()),
                            "tiled file without a valid tiles attribute");
  return header;
}

void checkUncompressedChunks(std::string_view bytes, const ExrHeader& header,
                             const std::string& path) {
  if (header.compression != 0) return;
  if (header.tiled)
    throw scene::InputError(path, "compression",
                            "uncompressed tiled file; expected a compressed or scan-line one");
  std::uint64_t bytesPerLine = 0;
  for (const ExrChannel& ch : header.channels)
    bytesPerLine += static_cast<std::uint64_t>(header.width) * (ch.pixelType == 1 ? 2 : 4);
  Cursor c(bytes, path);
  c.skip(header.headerEnd);
  const auto chunks = static_cast<std::uint64_t>(header.height);  // one line each
  c.need(chunks * 8, "the chunk offset table");
  for (std::uint64_t i = 0; i < chunks; ++i) {
    const std::uint64_t low = static_cast<std::uint32_t>(c.int32());
    const std::uint64_t high = static_cast<std::uint32_t>(c.int32());
    const std::uint64_t offset = high << 32 | low;
    if (offset > bytes.size() || bytes.size() - offset < 8)
      throw scene::InputError(path, "byte " + std::to_string(c.offset() - 8),
                              "chunk " + std::to_string(i) + " offset " + std::to_string(offset) +
                                  " is beyond the file's " + std::to_string(bytes.size()) +
                                  " bytes");
    Cursor chunk(bytes, path);
    chunk.skip(offset + 4);  // after its y
    const auto declared = static_cast<std::uint32_t>(chunk.int32());
    if (declared != bytesPerLine)
      throw scene::InputError(path, "byte " + std::to_string(offset + 4),
                              "uncompressed chunk " + std::to_string(i) + " declares " +
                                  std::to_string(declared) + " bytes; expected " +
                                  std::to_string(bytesPerLine) + " for a line of the data window");
  }
}

}  // namespace phongdiff::compare
