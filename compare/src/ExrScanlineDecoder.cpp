#include "ExrScanlineDecoder.hpp"

#include <half.h>
#include <libdeflate.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

namespace {

constexpr int kNoCompression = 0;
constexpr int kZipsCompression = 2;  // one line a chunk
constexpr int kZipCompression = 3;   // 16 lines a chunk

std::uint64_t linesPerChunk(int compression) {
  return compression == kZipCompression ? 16 : 1;
}

std::uint32_t load32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

std::uint64_t load64(const unsigned char* p) {
  return load32(p) | std::uint64_t(load32(p + 4)) << 32;
}

// Where one channel of the file goes in the image.
struct ChannelTarget {
  int pixelType = 0;  // 0 UINT, 1 HALF, 2 FLOAT, as in the file
  int component = 0;  // into rgba; -1: the triangle ids
  bool grey = false;  // Y: into R, G and B
};

// One chunk as the offset table and its own 8 bytes declare it, checked against the file.
struct Chunk {
  std::size_t data = 0;     // offset of its pixel data
  std::uint32_t size = 0;   // declared bytes
  std::uint64_t lines = 0;  // of the data window it holds
};

class ExrScanlineDecoder {
 public:
  ExrScanlineDecoder(std::string_view bytes, const ExrHeader& header, core::Image& image,
                     const std::string& path)
      : bytes_(reinterpret_cast<const unsigned char*>(bytes.data())),
        size_(bytes.size()),
        header_(header),
        image_(image),
        path_(path),
        width_(static_cast<std::size_t>(header.width)),
        lines_(linesPerChunk(header.compression)) {
    // A chunk holds the channels in name order, as OpenEXR reads them whatever the order
    // of the header's list (which writers sort anyway).
    std::vector<ExrChannel> channels = header.channels;
    std::sort(channels.begin(), channels.end(),
              [](const ExrChannel& l, const ExrChannel& r) { return l.name < r.name; });
    for (const ExrChannel& ch : channels) {
      ChannelTarget t;
      t.pixelType = ch.pixelType;
      if (ch.name == kTriangleIdChannel)
        t.component = -1;
      else if (ch.name == "Y")
        t.grey = true;
      else
        t.component = ch.name == "R" ? 0 : ch.name == "G" ? 1 : ch.name == "B" ? 2 : 3;
      hasAlpha_ = hasAlpha_ || ch.name == "A";
      lineBytes_ += width_ * (ch.pixelType == 1 ? 2 : 4);
      targets_.push_back(t);
    }
  }

  void run() {
    readOffsetTable();
    const int chunks = static_cast<int>(chunks_.size());  // at most the height's lines
    std::vector<Buffers> buffers(static_cast<std::size_t>(core::bandThreads(chunks)));
    core::forEachBand(chunks, [&](int chunk, int worker) {
      decode(static_cast<std::size_t>(chunk), buffers[static_cast<std::size_t>(worker)]);
    });
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw core::InputError(path_, "byte " + std::to_string(at), what);
  }

  // Every chunk where the table says, for the lines it must hold, within the file. OpenEXR
  // would rebuild a damaged table by scanning; a file we wrote never needs that.
  void readOffsetTable() {
    const auto height = static_cast<std::uint64_t>(header_.height);
    const std::uint64_t count = (height + lines_ - 1) / lines_;
    const std::size_t table = header_.headerEnd;
    if (count > (size_ - table) / 8)
      fail(table, "expected the chunk offset table of " + std::to_string(count * 8) +
                      " bytes, file ends after " + std::to_string(size_ - table));
    const std::uint64_t firstChunk = table + count * 8;
    chunks_.resize(static_cast<std::size_t>(count));
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::size_t entry = table + static_cast<std::size_t>(i) * 8;
      const std::uint64_t offset = load64(bytes_ + entry);
      if (offset < firstChunk || offset > size_ || size_ - offset < 8)
        fail(entry, "chunk " + std::to_string(i) + " offset " + std::to_string(offset) +
                        " is outside the file's chunks (bytes " + std::to_string(firstChunk) +
                        " to " + std::to_string(size_) + ")");
      const auto at = static_cast<std::size_t>(offset);
      const std::int64_t y = static_cast<std::int32_t>(load32(bytes_ + at));
      const std::int64_t expectedY = header_.yMin + static_cast<std::int64_t>(i * lines_);
      if (y != expectedY)
        fail(at, "chunk " + std::to_string(i) + " is for line " + std::to_string(y) +
                     "; expected line " + std::to_string(expectedY));
      Chunk& c = chunks_[static_cast<std::size_t>(i)];
      c.lines = std::min(lines_, height - i * lines_);
      c.size = load32(bytes_ + at + 4);
      c.data = at + 8;
      const std::uint64_t expected = c.lines * lineBytes_;
      if (c.size > size_ - c.data)
        fail(at + 4, "chunk " + std::to_string(i) + " declares " + std::to_string(c.size) +
                         " bytes, file ends after " + std::to_string(size_ - c.data));
      if (c.size > expected || (header_.compression == kNoCompression && c.size != expected))
        fail(at + 4,
             "chunk " + std::to_string(i) + " declares " + std::to_string(c.size) +
                 " bytes; expected " + (header_.compression == kNoCompression ? "" : "at most ") +
                 std::to_string(expected) + " for its " + std::to_string(c.lines) + " lines");
    }
  }

  // One thread's inflater and buffers, made when its first ZIP chunk comes.
  struct Buffers {
    std::unique_ptr<libdeflate_decompressor, decltype(&libdeflate_free_decompressor)> inflater{
        nullptr, libdeflate_free_decompressor};
    std::vector<unsigned char> inflated, reordered;
  };

  // Chunks are taken in order, so every chunk below a failed one is decoded too and the
  // error reported is the first chunk's, whatever the thread count.
  void decode(std::size_t i, Buffers& b) {
    if (i >= failedChunk_.load()) return;
    try {
      const unsigned char* pixels = bytes_ + chunks_[i].data;
      const std::size_t expected = chunks_[i].lines * lineBytes_;
      if (chunks_[i].size < expected) {
        if (!b.inflater) {
          b.inflater.reset(libdeflate_alloc_decompressor());
          if (!b.inflater) throw std::bad_alloc();
        }
        b.inflated.resize(expected);
        b.reordered.resize(expected);
        inflate(*b.inflater, i, b.inflated.data(), expected);
        unpredict(b.inflated.data(), b.reordered.data(), expected);
        pixels = b.reordered.data();
      }
      scatter(i, pixels);
    } catch (...) {
      const std::lock_guard lock(failureMutex_);
      if (i < failedChunk_.load()) {
        failedChunk_.store(i);
        failure_ = std::current_exception();
      }
    }
  }

  void inflate(libdeflate_decompressor& inflater, std::size_t i, unsigned char* out,
               std::size_t expected) const {
    const Chunk& c = chunks_[i];
    std::size_t actual = 0;
    const libdeflate_result r =
        libdeflate_zlib_decompress(&inflater, bytes_ + c.data, c.size, out, expected, &actual);
    const std::string chunk = "ZIP chunk " + std::to_string(i);
    if (r == LIBDEFLATE_INSUFFICIENT_SPACE)
      fail(c.data, chunk + " inflates to more than the " + std::to_string(expected) +
                       " bytes of its " + std::to_string(c.lines) + " lines");
    if (r != LIBDEFLATE_SUCCESS)
      fail(c.data, chunk + " of " + std::to_string(c.size) +
                       " bytes is not a valid zlib stream (libdeflate: bad data)");
    if (actual != expected)
      fail(c.data, chunk + " inflates to " + std::to_string(actual) + " bytes; expected " +
                       std::to_string(expected) + " for its " + std::to_string(c.lines) + " lines");
  }

  // OpenEXR's ZIP filter undone: a running sum of the byte deltas, then the two halves
  // (the even and the odd bytes) interleaved again.
  static void unpredict(unsigned char* in, unsigned char* out, std::size_t n) {
    runningSum(in, n);
    const unsigned char* even = in;
    const unsigned char* odd = in + (n + 1) / 2;
    for (std::size_t i = 0; i + 1 < n; i += 2) {
      out[i] = *even++;
      out[i + 1] = *odd++;
    }
    if (n % 2 != 0) out[n - 1] = *even;
  }

  // p[i] = p[i - 1] + p[i] - 128, mod 256. Bytes add mod 256 associatively, so 16 at a time
  // (a prefix sum in 4 shifted adds, then the carry of the bytes before) gives the same bytes
  // as one at a time, which is a chain of dependent adds and was three quarters of decoding.
  static void runningSum(unsigned char* p, std::size_t n) {
    std::size_t i = 1;
#ifdef __SSE2__
    if (n > 16) {
      const __m128i bias = _mm_set1_epi8(static_cast<char>(0x80));
      __m128i carry = _mm_set1_epi8(static_cast<char>(p[0]));
      for (; i + 16 <= n; i += 16) {
        __m128i v = _mm_sub_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i)), bias);
        v = _mm_add_epi8(v, _mm_slli_si128(v, 1));
        v = _mm_add_epi8(v, _mm_slli_si128(v, 2));
        v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
        v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
        v = _mm_add_epi8(v, carry);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i), v);
        carry = _mm_set1_epi8(static_cast<char>(p[i + 15]));
      }
    }
#endif
    for (; i < n; ++i) p[i] = static_cast<unsigned char>(p[i - 1] + p[i] - 128);
  }

  // The chunk's lines, each channel after the other in the file's order, into the image.
  void scatter(std::size_t i, const unsigned char* p) const {
    const std::uint64_t firstLine = i * lines_;
    for (std::uint64_t line = 0; line < chunks_[i].lines; ++line) {
      const std::size_t y = static_cast<std::size_t>(firstLine + line);
      float* row = image_.rgba.data() + y * width_ * 4;
      for (const ChannelTarget& t : targets_) {
        if (t.component < 0) {
          decodeIds(p, y);
          p += width_ * 4;
        } else if (t.pixelType == 1) {
          for (std::size_t x = 0; x < width_; ++x, p += 2)
            put(row + 4 * x, t,
                imath_half_to_float(static_cast<imath_half_bits_t>(p[0] | p[1] << 8)));
        } else {
          for (std::size_t x = 0; x < width_; ++x, p += 4) {
            float v;
            const std::uint32_t bits = load32(p);
            std::memcpy(&v, &bits, sizeof v);
            put(row + 4 * x, t, v);
          }
        }
      }
      if (!hasAlpha_)
        for (std::size_t x = 0; x < width_; ++x) row[4 * x + 3] = 1.0f;
    }
  }

  static void put(float* pixel, const ChannelTarget& t, float v) {
    if (t.grey) {
      pixel[0] = pixel[1] = pixel[2] = v;
    } else {
      pixel[t.component] = v;
    }
  }

  // File value v is id + 1 (0: no triangle), so v - 1 must fit Image::primitive's int32.
  void decodeIds(const unsigned char* p, std::size_t y) const {
    constexpr std::uint32_t kMax = std::uint32_t(std::numeric_limits<std::int32_t>::max()) + 1;
    std::int32_t* ids = image_.primitive.data() + y * width_;
    for (std::size_t x = 0; x < width_; ++x, p += 4) {
      const std::uint32_t v = load32(p);
      if (v > kMax)
        throw core::InputError(path_, "channel " + std::string(kTriangleIdChannel),
                               "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                   ") holds " + std::to_string(v) +
                                   "; expected a triangle id + 1 of at most " +
                                   std::to_string(kMax) + " (0: no triangle)");
      ids[x] = static_cast<std::int32_t>(v - 1u);  // 0 -> -1, 2^31 -> INT32_MAX
    }
  }

  const unsigned char* bytes_;
  std::size_t size_;
  const ExrHeader& header_;
  core::Image& image_;
  const std::string& path_;
  std::size_t width_;
  std::uint64_t lines_;
  std::uint64_t lineBytes_ = 0;
  bool hasAlpha_ = false;
  std::vector<ChannelTarget> targets_;
  std::vector<Chunk> chunks_;
  std::atomic<std::size_t> failedChunk_{std::numeric_limits<std::size_t>::max()};
  std::mutex failureMutex_;
  std::exception_ptr failure_;
};

}  // namespace

bool decodesExrScanlines(const ExrHeader& header) {
  return !header.tiled &&
         (header.compression == kNoCompression || header.compression == kZipsCompression ||
          header.compression == kZipCompression);
}

void decodeExrScanlines(std::string_view bytes, const ExrHeader& header, core::Image& image,
                        const std::string& path) {
  ExrScanlineDecoder(bytes, header, image, path).run();
}

}  // namespace phongdiff::compare
