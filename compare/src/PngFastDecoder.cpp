#include "PngFastDecoder.hpp"

#include <libdeflate.h>
#include <png.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "HugePages.hpp"
#include "PngCodec.hpp"
#include "PngUnfilter.hpp"

namespace phongdiff::compare {

namespace {

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

bool isLetter(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

struct Header {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int channels = 0;  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
};

// IHDR of the fast path: within libpng's default size limits, 8 bits, no palette, no
// interlace, the only compression and filter methods.
bool readHeader(const unsigned char* d, std::uint32_t length, Header* h) {
  if (length != 13) return false;
  h->width = be32(d);
  h->height = be32(d + 4);
  const int depth = d[8], colour = d[9];
  if (h->width == 0 || h->height == 0 || h->width > PNG_USER_WIDTH_MAX ||
      h->height > PNG_USER_HEIGHT_MAX || depth != 8 || d[10] != 0 || d[11] != 0 || d[12] != 0)
    return false;
  switch (colour) {
    case 0:
      h->channels = 1;
      return true;
    case 2:
      h->channels = 3;
      return true;
    case 4:
      h->channels = 2;
      return true;
    case 6:
      h->channels = 4;
      return true;
    default:
      return false;
  }
}

struct Layout {
  Header header;
  std::vector<std::span<const unsigned char>> idat;  // the IDAT chunks' data, in order
};

// Every chunk up to IEND inside the file with a good CRC; IHDR first; IDATs in one run;
// besides them only ancillary chunks other than tRNS (libpng skips or parses those without
// changing the pixels). False for anything else.
bool scanChunks(std::string_view bytes, Layout* layout) {
  const auto* d = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t size = bytes.size();
  enum { kBeforeData, kInData, kAfterData } state = kBeforeData;
  for (std::size_t at = 8; at + 12 <= size;) {
    const std::uint32_t length = be32(d + at);
    if (length > 0x7fffffffu || length > size - at - 12) return false;
    const unsigned char* type = d + at + 4;
    const unsigned char* data = d + at + 8;
    if (!isLetter(type[0]) || !isLetter(type[1]) || !isLetter(type[2]) || !isLetter(type[3]))
      return false;
    if (libdeflate_crc32(0, type, length + 4) != be32(data + length)) return false;
    const std::string_view name(reinterpret_cast<const char*>(type), 4);
    if (at == 8) {
      if (name != "IHDR" || !readHeader(data, length, &layout->header)) return false;
    } else if (name == "IDAT") {
      if (state == kAfterData) return false;
      state = kInData;
      layout->idat.emplace_back(data, length);
    } else if (name == "IEND") {
      return length == 0 && state != kBeforeData;
    } else {
      const bool critical = (type[0] & 0x20) == 0;
      if (critical || name == "tRNS") return false;
      if (state == kInData) state = kAfterData;
    }
    at += 12 + std::size_t{length};
  }
  return false;  // no IEND
}

// The zlib stream of the IDAT chunks, inflated whole: exactly `rows` bytes, nothing after the
// stream's end. A 32 KiB window only: libpng decodes with the window the stream declares,
// and libdeflate does not check a smaller one.
bool inflateRows(const Layout& layout, unsigned char* rows, std::size_t size) {
  std::vector<unsigned char> joined;
  std::span<const unsigned char> stream;
  if (layout.idat.size() == 1) {
    stream = layout.idat[0];
  } else {
    std::size_t total = 0;
    for (const auto& c : layout.idat) total += c.size();
    joined.reserve(total);
    for (const auto& c : layout.idat) joined.insert(joined.end(), c.begin(), c.end());
    stream = joined;
  }
  if (stream.size() < 2 || stream[0] != 0x78) return false;  // deflate, 32 KiB window
  std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> inflater(
      libdeflate_alloc_decompressor(), &libdeflate_free_decompressor);
  if (!inflater) throw std::bad_alloc();
  std::size_t in = 0, out = 0;
  const libdeflate_result r = libdeflate_zlib_decompress_ex(inflater.get(), stream.data(),
                                                            stream.size(), rows, size, &in, &out);
  return r == LIBDEFLATE_SUCCESS && in == stream.size() && out == size;
}

// Samples as the image type holds them: floats v / 255 as libpng's path gives them, or the
// bytes themselves; alpha opaque where the file has none.
struct FloatSamples {
  float v[256];
  static constexpr float kOpaque = 1.0f;
  FloatSamples() {
    for (int k = 0; k < 256; ++k) v[k] = static_cast<float>(k / 255.0);
  }
  float operator()(std::uint8_t k) const { return v[k]; }
};

struct ByteSamples {
  static constexpr std::uint8_t kOpaque = 255;
  std::uint8_t operator()(std::uint8_t k) const { return k; }
};

// One unfiltered row into RGBA, grey into R, G and B.
template <int Channels, typename T, typename Samples>
void convertRow(const std::uint8_t* row, T* out, std::uint32_t width, const Samples& sample) {
  for (std::uint32_t x = 0; x < width; ++x, row += Channels, out += 4) {
    if constexpr (Channels <= 2) {
      out[0] = out[1] = out[2] = sample(row[0]);
      out[3] = Channels == 2 ? sample(row[1]) : Samples::kOpaque;
    } else {
      out[0] = sample(row[0]);
      out[1] = sample(row[1]);
      out[2] = sample(row[2]);
      out[3] = Channels == 4 ? sample(row[3]) : Samples::kOpaque;
    }
  }
}

// Row y is unfiltered into one of two row buffers (the other holds row y - 1, its prior) and
// converted into RGBA row y of `out`.
template <int Channels, typename T, typename Samples>
bool unfilterAndConvert(const unsigned char* rows, const Header& h, T* out, const Samples& sample) {
  const std::size_t rowBytes = std::size_t{h.width} * Channels;
  std::vector<std::uint8_t> current(rowBytes), prior(rowBytes, 0);
  for (std::uint32_t y = 0; y < h.height; ++y) {
    const unsigned char* row = rows + y * (rowBytes + 1);
    std::memcpy(current.data(), row + 1, rowBytes);
    if (!unfilterPngRow(row[0], Channels, current.data(), prior.data(), rowBytes)) return false;
    convertRow<Channels>(current.data(), out + std::size_t{y} * h.width * 4, h.width, sample);
    current.swap(prior);
  }
  return true;
}

// The IDAT stream inflated into the end of the image's own buffer (`out`, w h RGBA samples of
// type T) when it fits there, and converted from there: RGBA row y ends at 4 w (y + 1) samples,
// filtered row y + 1 starts at the end less (h - y - 1)(1 + C w) bytes, never before it while
// 1 + C w <= 4 w sizeof(T), so no row is overwritten before it is read and the rows need no
// buffer of their own (50 MB of fresh memory for a 4096x4096 RGB file).
template <typename T, typename Samples>
bool decodeInto(const Layout& layout, T* out, const Samples& sample) {
  const Header& h = layout.header;
  const std::size_t rowBytes = std::size_t{h.width} * h.channels + 1;
  const std::size_t size = std::size_t{h.height} * rowBytes;
  const std::size_t outBytes = std::size_t{h.width} * h.height * 4 * sizeof(T);
  std::unique_ptr<unsigned char[]> own;
  unsigned char* rows = reinterpret_cast<unsigned char*>(out) + outBytes - size;
  if (rowBytes > std::size_t{h.width} * 4 * sizeof(T)) {  // 8-bit RGBA into bytes
    own.reset(new unsigned char[size]);
    adviseHugePages(own.get(), size);
    rows = own.get();
  }
  if (!inflateRows(layout, rows, size)) return false;
  switch (h.channels) {
    case 1:
      return unfilterAndConvert<1>(rows, h, out, sample);
    case 2:
      return unfilterAndConvert<2>(rows, h, out, sample);
    case 3:
      return unfilterAndConvert<3>(rows, h, out, sample);
    default:
      return unfilterAndConvert<4>(rows, h, out, sample);
  }
}

// The chunks checked and the memory budget asked for; false when outside the fast path.
bool prepare(std::string_view bytes, const std::string& path, Layout* layout) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) return false;
  if (!scanChunks(bytes, layout)) return false;
  requirePngDecodeMemory(layout->header.width, layout->header.height, 8, path);
  return true;
}

}  // namespace

std::optional<core::Image> decodePngFast(std::string_view bytes, const std::string& path) {
  Layout layout;
  if (!prepare(bytes, path, &layout)) return std::nullopt;
  core::Image image;
  image.width = static_cast<int>(layout.header.width);
  image.height = static_cast<int>(layout.header.height);
  resizeWithHugePages(image.rgba, std::size_t{layout.header.width} * layout.header.height * 4);
  static const FloatSamples kFloats;
  if (!decodeInto(layout, image.rgba.data(), kFloats)) return std::nullopt;
  return image;
}

std::optional<ByteImage> decodePngFastBytes(std::string_view bytes, const std::string& path) {
  Layout layout;
  if (!prepare(bytes, path, &layout)) return std::nullopt;
  ByteImage image;
  image.width = static_cast<int>(layout.header.width);
  image.height = static_cast<int>(layout.header.height);
  resizeWithHugePages(image.rgba, std::size_t{layout.header.width} * layout.header.height * 4);
  if (!decodeInto(layout, image.rgba.data(), ByteSamples{})) return std::nullopt;
  return image;
}

}  // namespace phongdiff::compare
