#include "ExrHeader.hpp"

#include <array>
#include <cstring>
#include <utility>

#include "Printable.hpp"
#include "phongdiff/core/InputError.hpp"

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
    throw core::InputError(path_, "byte " + std::to_string(pos_), what);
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

// The size OpenEXR reads for each attribute type of fixed size, whatever the
// attribute's size field says. A size that disagrees would make OpenEXR read the
// following bytes as the next attribute (whose garbage size it then allocates),
// so such a header is refused here, before OpenEXR sees it.
constexpr std::array<std::pair<std::string_view, int>, 24> kFixedSizeTypes{{
    {"box2i", 16},
    {"box2f", 16},
    {"chromaticities", 32},
    {"compression", 1},
    {"deepImageState", 1},
    {"double", 8},
    {"envmap", 1},
    {"float", 4},
    {"int", 4},
    {"keycode", 28},
    {"lineOrder", 1},
    {"m33f", 36},
    {"m33d", 72},
    {"m44f", 64},
    {"m44d", 128},
    {"rational", 8},
    {"tiledesc", 9},
    {"timecode", 8},
    {"v2i", 8},
    {"v2f", 8},
    {"v2d", 16},
    {"v3i", 12},
    {"v3f", 12},
    {"v3d", 24},
}};

// Checks that OpenEXR will read exactly `size` bytes for this attribute: fixed
// types by the table above, the variable ones by walking their own counts.
void checkAttributeSize(Cursor& c, const std::string& name, const std::string& type,
                        std::int32_t size) {
  const std::string what = "attribute '" + printable(name) + "' of type '" + printable(type) + "'";
  for (const auto& [fixed, bytes] : kFixedSizeTypes)
    if (type == fixed) {
      if (size != bytes)
        c.fail(what + " has size " + std::to_string(size) + "; expected " + std::to_string(bytes));
      return;
    }
  Cursor body = c;
  const std::size_t end = c.offset() + static_cast<std::size_t>(size);
  if (type == "preview") {
    // Width and height, then 4 bytes a pixel: OpenEXR allocates from the two counts.
    if (size < 8) c.fail(what + " is shorter than its 8-byte size fields");
    const auto w = static_cast<std::uint64_t>(static_cast<std::uint32_t>(body.int32()));
    const auto h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(body.int32()));
    if (w * h * 4 != static_cast<std::uint64_t>(size) - 8)
      c.fail(what + " declares " + std::to_string(w) + "x" + std::to_string(h) +
             " pixels; expected them to fill its " + std::to_string(size - 8) + " bytes");
  } else if (type == "stringvector") {
    // A sequence of (length, characters) that must end exactly at the attribute's end.
    while (body.offset() < end) {
      if (end - body.offset() < 4) c.fail(what + " ends inside a string length");
      const std::int32_t length = body.int32();
      if (length < 0 || static_cast<std::size_t>(length) > end - body.offset())
        c.fail(what + " holds a string of " + std::to_string(length) +
               " bytes; expected at most the " + std::to_string(end - body.offset()) + " left");
      body.skip(static_cast<std::uint64_t>(length));
    }
  } else if (type == "floatvector") {
    if (size % 4 != 0)
      c.fail(what + " has size " + std::to_string(size) + "; expected a multiple of 4");
  } else if (type == "idmanifest") {
    if (size < 4) c.fail(what + " is shorter than its 4-byte size field");
  }
}

}  // namespace

ExrHeader parseExrHeader(std::string_view bytes, const std::string& path) {
  Cursor c(bytes, path);
  c.need(8, "the magic number and version");
  c.skip(4);  // magic, checked by the caller
  const auto version = static_cast<std::uint32_t>(c.int32());
  if ((version & 0xff) != 2)
    throw core::InputError(
        path, "byte 4", "file format version " + std::to_string(version & 0xff) + "; expected 2");
  if ((version & (kDeepFlag | kMultiPartFlag)) != 0)
    throw core::InputError(path, "byte 4",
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
    checkAttributeSize(c, name, type, size);
    const std::size_t end = c.offset() + static_cast<std::size_t>(size);
    if (name == "dataWindow") {
      if (type != "box2i" || size != 16)
        throw core::InputError(path, "byte " + std::to_string(at),
                               "expected dataWindow to be a box2i of 16 bytes");
      const std::int64_t xMin = c.int32(), yMin = c.int32(), xMax = c.int32(), yMax = c.int32();
      header.width = xMax - xMin + 1;
      header.height = yMax - yMin + 1;
      header.yMin = yMin;
      if (header.width < 1 || header.height < 1)
        throw core::InputError(path, "byte " + std::to_string(at),
                               "data window is empty; expected max >= min");
      haveWindow = true;
    } else if (name == "channels" && type != "chlist") {
      throw core::InputError(path, "byte " + std::to_string(at),
                             "expected channels to be a chlist");
    } else if (type == "chlist") {
      // OpenEXR reads every chlist to its null name, whatever its size says.
      std::vector<ExrChannel> channels = readChannels(c, end, maxName);
      if (name == "channels") header.channels = std::move(channels);
    } else if (name == "compression" && type == "compression") {
      if (size != 1)
        throw core::InputError(path, "byte " + std::to_string(at),
                               "expected compression to be 1 byte");
      header.compression = c.byte();
    } else if (name == "tiles" && type == "tiledesc") {
      if (size != 9)
        throw core::InputError(path, "byte " + std::to_string(at),
                               "expected tiles to be a tiledesc of 9 bytes");
      header.tileWidth = static_cast<std::uint32_t>(c.int32());
      header.tileHeight = static_cast<std::uint32_t>(c.int32());
    }
    c.skip(end - c.offset());
  }
  header.headerEnd = c.offset();
  if (!haveWindow || header.channels.empty())
    throw core::InputError(path, "byte " + std::to_string(c.offset()),
                           "expected a header with dataWindow and channels");
  if (header.tiled && (header.tileWidth < 1 || header.tileHeight < 1))
    throw core::InputError(path, "byte " + std::to_string(c.offset()),
                           "tiled file without a valid tiles attribute");
  return header;
}

void checkUncompressedChunks(std::string_view bytes, const ExrHeader& header,
                             const std::string& path) {
  if (header.compression != 0) return;
  if (header.tiled)
    throw core::InputError(path, "compression",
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
      throw core::InputError(path, "byte " + std::to_string(c.offset() - 8),
                             "chunk " + std::to_string(i) + " offset " + std::to_string(offset) +
                                 " is beyond the file's " + std::to_string(bytes.size()) +
                                 " bytes");
    Cursor chunk(bytes, path);
    chunk.skip(offset + 4);  // after its y
    const auto declared = static_cast<std::uint32_t>(chunk.int32());
    if (declared != bytesPerLine)
      throw core::InputError(path, "byte " + std::to_string(offset + 4),
                             "uncompressed chunk " + std::to_string(i) + " declares " +
                                 std::to_string(declared) + " bytes; expected " +
                                 std::to_string(bytesPerLine) + " for a line of the data window");
  }
}

}  // namespace phongdiff::compare
