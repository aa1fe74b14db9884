#include "ExrCodec.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "ExrHeader.hpp"
#include "ExrScanlineDecoder.hpp"
#include "HugePages.hpp"
#include "Printable.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::compare {

using core::MemoryBudget;

namespace {

// OpenEXR reads the file we already hold and checked, not the path again.
class MemoryStream : public Imf::IStream {
 public:
  MemoryStream(std::string_view bytes, const std::string& path)
      : Imf::IStream(path.c_str()), bytes_(bytes) {}
  bool isMemoryMapped() const override { return true; }
  bool read(char c[], int n) override {
    std::memcpy(c, readMemoryMapped(n), static_cast<std::size_t>(n));
    return pos_ < bytes_.size();
  }
  char* readMemoryMapped(int n) override {
    if (n < 0 || static_cast<std::size_t>(n) > bytes_.size() - pos_)
      throw std::runtime_error("file ends early (truncated?)");
    char* p = const_cast<char*>(bytes_.data()) + pos_;  // OpenEXR only reads through it
    pos_ += static_cast<std::size_t>(n);
    return p;
  }
  uint64_t tellg() override { return pos_; }
  void seekg(uint64_t pos) override {
    if (pos > bytes_.size()) throw std::runtime_error("seek beyond the end of the file");
    pos_ = static_cast<std::size_t>(pos);
  }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

void useAllCores() {
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  });
}

// Scan lines per chunk by compression (0 none, 1 RLE, 2 ZIPS, 3 ZIP, 4 PIZ, 5 PXR24,
// 6 B44, 7 B44A, 8 DWAA, 9 DWAB); an unknown one is OpenEXR's to refuse.
std::uint64_t linesPerChunk(int compression) {
  static constexpr std::uint64_t kLines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  return compression >= 0 && compression < 10 ? kLines[compression] : 256;
}

std::string channelList(const ExrHeader& header) {
  std::string names;
  for (const ExrChannel& ch : header.channels)
    names += (names.empty() ? "" : ", ") + printable(ch.name);
  return names;
}

bool has(const ExrHeader& header, const std::string& name) {
  return std::any_of(header.channels.begin(), header.channels.end(),
                     [&](const ExrChannel& ch) { return ch.name == name; });
}

// What the file's channels hold, by our rules.
struct ExrLayout {
  bool grey = false;  // Y [, A]; otherwise R, G, B [, A]
  bool ids = false;   // with the triangle-id channel
};

// The id channel is ours: anything but full-resolution UINT under its name is refused
// rather than read as ids that might be something else.
void checkTriangleChannel(const ExrChannel& ch, const std::string& path) {
  if (ch.pixelType != 0)
    throw core::InputError(path, "channel " + std::string(kTriangleIdChannel),
                           std::string("is ") + (ch.pixelType == 1 ? "HALF" : "FLOAT") +
                               "; expected UINT (triangle id + 1, 0 for none)");
  if (ch.xSampling != 1 || ch.ySampling != 1)
    throw core::InputError(path, "channel " + std::string(kTriangleIdChannel),
                           "is subsampled; expected one sample per pixel");
}

ExrLayout checkChannels(const ExrHeader& header, const std::string& path) {
  ExrLayout layout;
  const bool rgb = has(header, "R") && has(header, "G") && has(header, "B");
  layout.grey = !rgb && has(header, "Y");
  layout.ids = has(header, kTriangleIdChannel);
  const std::size_t expected = (rgb ? 3 : 1) + (has(header, "A") ? 1 : 0) + (layout.ids ? 1 : 0);
  if ((!rgb && !layout.grey) || header.channels.size() != expected)
    throw core::InputError(path, "channels",
                           "found " + channelList(header) +
                               "; expected R, G, B [, A] or Y [, A], and optionally " +
                               kTriangleIdChannel);
  for (const ExrChannel& ch : header.channels) {
    if (ch.name == kTriangleIdChannel) {
      checkTriangleChannel(ch, path);
      continue;
    }
    if (ch.pixelType == 0)
      throw core::InputError(path, "channel " + printable(ch.name),
                             "is 32-bit unsigned integer (UINT); expected HALF or FLOAT");
    if (ch.xSampling != 1 || ch.ySampling != 1)
      throw core::InputError(path, "channel " + printable(ch.name),
                             "is subsampled; expected one sample per pixel");
  }
  return layout;
}

// OpenEXR decodes the UINT values straight into Image::primitive (int32 and uint32 may
// alias); decodeTriangleIds then turns them into ids in place.
void insertTriangleSlice(Imf::FrameBuffer& frame, core::Image& image, const Imath::Box2i& window) {
  image.primitive.assign(static_cast<std::size_t>(image.width) * image.height, 0);
  char* base = reinterpret_cast<char*>(image.primitive.data());
  const std::size_t xStride = sizeof(std::uint32_t);
  frame.insert(kTriangleIdChannel,
               Imf::Slice::Make(Imf::UINT, base, window, xStride,
                                xStride * static_cast<std::size_t>(image.width)));
}

// File value v is id + 1 (0: no triangle), so v - 1 must fit Image::primitive's int32.
void decodeTriangleIds(core::Image& image, const std::string& path) {
  constexpr std::uint32_t kMax = std::uint32_t(std::numeric_limits<std::int32_t>::max()) + 1;
  for (std::size_t i = 0; i < image.primitive.size(); ++i) {
    const auto v = static_cast<std::uint32_t>(image.primitive[i]);
    if (v > kMax)
      throw core::InputError(path, "channel " + std::string(kTriangleIdChannel),
                             "pixel (" + std::to_string(i % static_cast<std::size_t>(image.width)) +
                                 ", " + std::to_string(i / static_cast<std::size_t>(image.width)) +
                                 ") holds " + std::to_string(v) +
                                 "; expected a triangle id + 1 of at most " + std::to_string(kMax) +
                                 " (0: no triangle)");
    image.primitive[i] = static_cast<std::int32_t>(v - 1u);  // 0 -> -1, 2^31 -> INT32_MAX
  }
}

// The ids as the file holds them: id + 1, 0 for background (-1).
std::vector<std::uint32_t> encodeTriangleIds(const core::Image& image) {
  std::vector<std::uint32_t> values(image.primitive.size());
  std::transform(image.primitive.begin(), image.primitive.end(), values.begin(),
                 [](std::int32_t id) { return static_cast<std::uint32_t>(id) + 1u; });
  return values;
}

}  // namespace

core::Image decodeExr(std::string_view bytes, const std::string& path) {
  const ExrHeader header = parseExrHeader(bytes, path);
  const ExrLayout layout = checkChannels(header, path);
  const bool grey = layout.grey;
  // Decoded straight into our float RGBA (16 bytes a pixel). OpenEXR adds its buffers:
  // 2 per thread, each of a chunk's lines (or a tile) three times (read, uncompressed and
  // the compressor's own), sized for a whole chunk even when the image is less high, and
  // for tiled files a row of tiles in 4-byte channels. A wide PIZ or B44 file (32 lines a
  // chunk) needs far more than its pixels (found by ImageMutation).
  useAllCores();
  const auto buffers = static_cast<std::uint64_t>(std::max(1, 2 * Imf::globalThreadCount()));
  const auto width = static_cast<std::uint64_t>(header.width);
  const auto height = static_cast<std::uint64_t>(header.height);
  const std::uint64_t pixelBytes = 4 * header.channels.size();
  const std::uint64_t chunkPixels =
      header.tiled ? MemoryBudget::product(static_cast<std::uint64_t>(header.tileWidth),
                                           static_cast<std::uint64_t>(header.tileHeight))
                   : MemoryBudget::product(width, linesPerChunk(header.compression));
  const std::uint64_t tileRow =
      header.tiled
          ? MemoryBudget::product(static_cast<std::uint64_t>(header.tileHeight), width, pixelBytes)
          : 0;
  const std::uint64_t decodedBytes = layout.ids ? 20 : 16;  // float RGBA [+ int32 id]
  const std::uint64_t need = MemoryBudget::product(width, height, decodedBytes) +
                             MemoryBudget::product(buffers * 3, chunkPixels, pixelBytes) + tileRow;
  MemoryBudget::require(need,
                        "decoding " + std::to_string(header.width) + "x" +
                            std::to_string(header.height) + " pixels (" +
                            std::to_string(decodedBytes) + " bytes each, and OpenEXR's buffers)",
                        path);
  if (header.width > std::numeric_limits<int>::max() ||
      header.height > std::numeric_limits<int>::max())
    throw core::InputError(path, "dataWindow", "expected a width and height below 2^31");
  checkUncompressedChunks(bytes, header, path);
  core::Image image;
  image.width = static_cast<int>(header.width);
  image.height = static_cast<int>(header.height);
  resizeWithHugePages(image.rgba, static_cast<std::size_t>(width * height * 4));
  if (decodesExrScanlines(header)) {
    if (layout.ids) resizeWithHugePages(image.primitive, static_cast<std::size_t>(width * height));
    decodeExrScanlines(bytes, header, image, path);
    return image;
  }
  try {
    MemoryStream stream(bytes, path);
    Imf::InputFile file(stream);
    const Imath::Box2i window = file.header().dataWindow();
    if (window.max.x - window.min.x + 1 != header.width ||
        window.max.y - window.min.y + 1 != header.height)
      throw std::runtime_error("data window differs from the one read first");
    Imf::FrameBuffer frame;
    char* base = reinterpret_cast<char*>(image.rgba.data());
    const std::size_t xStride = 4 * sizeof(float);
    const std::size_t yStride = xStride * static_cast<std::size_t>(header.width);
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
      if (grey && c > 0 && c < 3) continue;  // copied from Y below
      const char* name = grey && c == 0 ? "Y" : names[c];
      frame.insert(name, Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), window, xStride,
                                          yStride, 1, 1, c == 3 ? 1.0 : 0.0));
    }
    if (layout.ids) insertTriangleSlice(frame, image, window);
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
  } catch (const core::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw core::InputError(path, "",
                           "cannot decode image (OpenEXR: " + printable(e.what(), 200) + ")");
  }
  if (grey)
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
      image.rgba[i + 1] = image.rgba[i + 2] = image.rgba[i];
  if (layout.ids) decodeTriangleIds(image, path);
  return image;
}

void encodeExr(const core::Image& image, const std::string& path, const std::string& messageName) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.rgba.data()));
    const std::size_t xStride = 4 * sizeof(float);
    const std::size_t yStride = xStride * static_cast<std::size_t>(image.width);
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride));
    }
    std::vector<std::uint32_t> ids = encodeTriangleIds(image);
    if (!ids.empty()) {
      header.channels().insert(kTriangleIdChannel, Imf::Channel(Imf::UINT));
      frame.insert(kTriangleIdChannel,
                   Imf::Slice(Imf::UINT, reinterpret_cast<char*>(ids.data()), sizeof(std::uint32_t),
                              sizeof(std::uint32_t) * static_cast<std::size_t>(image.width)));
    }
    useAllCores();
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw core::InputError(messageName, "", "cannot write: " + printable(e.what(), 200));
  }
}

}  // namespace phongdiff::compare
