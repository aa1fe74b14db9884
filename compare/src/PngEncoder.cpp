// encodeBgr8Png (PngCodec.hpp): filter Sub, zlib level 1 with the RLE strategy, as OpenCV's
// encoder through libpng wrote them, in strips compressed on every core.
//
// A strip is an independent raw deflate stream (no match reaches into the strip before),
// ended by a sync flush (byte-aligned, not final) except the last; the strips one after the
// other, behind one zlib header and before the Adler-32 of all the filtered rows
// (adler32_combine), are one valid zlib stream. A picture of at most kStripBytes of rows is
// one strip, compressed as libpng compresses it (its window size for small images, its 8 KiB
// IDAT chunks): the same bytes as before, which the tests check against libpng's.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "PngCodec.hpp"
#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

namespace {

// Rows per strip: as many as fit in 2 MiB of filtered rows. Small enough that a 4096x4096
// heatmap (50 MB) is 26 strips for the cores to share, large enough that the restart of the
// RLE state at each strip costs nothing measurable in size.
constexpr std::size_t kStripBytes = std::size_t{2} << 20;
constexpr std::size_t kIdatBytes = 8192;  // libpng's IDAT size (PNG_ZBUF_SIZE)

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

void putChunk(std::vector<unsigned char>& out, const char* type, const unsigned char* data,
              std::size_t n) {
  put32(out, static_cast<std::uint32_t>(n));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + n);
  put32(out, static_cast<std::uint32_t>(
                 crc32(0, out.data() + start, static_cast<uInt>(out.size() - start))));
}

// libpng's window for a stream of `bytes` filtered bytes (png_deflate_claim): 32 KiB, halved
// while the data and 262 bytes fit in half of it, never below 512 bytes.
int libpngWindowBits(std::size_t bytes) {
  int bits = 15;
  if (bytes <= 16384) {
    std::size_t half = std::size_t{1} << (bits - 1);
    while (bytes + 262 <= half) {
      half >>= 1;
      --bits;
    }
  }
  return bits == 8 ? 9 : bits;
}

// The zlib header libpng writes for level 1 (FLEVEL 0): its window field made as small as
// `bytes` of data allow (libpng's optimize_cmf, which applies below 16 KiB), the check bits
// recomputed.
std::array<unsigned char, 2> zlibHeader(std::size_t bytes) {
  unsigned cinfo = 7;
  if (bytes <= 16384) {
    unsigned half = 1u << (cinfo + 7);
    while (cinfo > 0 && bytes <= half) {
      half >>= 1;
      --cinfo;
    }
  }
  const unsigned cmf = cinfo << 4 | Z_DEFLATED;
  const unsigned flg = 0x1f - (cmf << 8) % 0x1f;
  return {static_cast<unsigned char>(cmf), static_cast<unsigned char>(flg)};
}

struct Picture {
  const unsigned char* bgr;
  int width;
  int height;
  std::size_t stride;
};

// Rows [y0, y1) filtered (type Sub, RGB order) into `raw`, 1 + 3 width bytes a row. A row of
// one pixel has nothing to its left: libpng writes it as type None (the same bytes).
void filterRows(const Picture& p, int y0, int y1, unsigned char* raw) {
  const std::size_t rowBytes = 3 * static_cast<std::size_t>(p.width);
  for (int y = y0; y < y1; ++y, raw += rowBytes + 1) {
    const unsigned char* in = p.bgr + static_cast<std::size_t>(y) * p.stride;
    raw[0] = p.width == 1 ? 0 : 1;
    unsigned char* out = raw + 1;
    unsigned char prev[3] = {0, 0, 0};
    for (int x = 0; x < p.width; ++x, in += 3, out += 3) {
      const unsigned char rgb[3] = {in[2], in[1], in[0]};
      for (int c = 0; c < 3; ++c) {
        out[c] = static_cast<unsigned char>(rgb[c] - prev[c]);
        prev[c] = rgb[c];
      }
    }
  }
}

struct Strip {
  std::vector<unsigned char> deflated;
  uLong adler = 1;
  std::size_t rawBytes = 0;
  const char* failure = nullptr;  // set when the strip could not be compressed
};

// A worker's buffers, kept from strip to strip and never zero-filled: fresh memory costs more
// here than the compression (docs/compare-speed.md).
struct Scratch {
  std::unique_ptr<unsigned char[]> raw, out;
  std::size_t rawSize = 0, outSize = 0;
};

unsigned char* room(std::unique_ptr<unsigned char[]>& buffer, std::size_t& size, std::size_t n) {
  if (size < n) {
    buffer.reset(new unsigned char[n]);
    size = n;
  }
  return buffer.get();
}

// One strip's raw deflate stream: level 1, RLE, libpng's memory level.
void deflateStrip(const Picture& p, int y0, int y1, bool last, int windowBits, Scratch& scratch,
                  Strip& s) {
  try {
    const std::size_t rowBytes = 3 * static_cast<std::size_t>(p.width) + 1;
    s.rawBytes = rowBytes * static_cast<std::size_t>(y1 - y0);
    unsigned char* raw = room(scratch.raw, scratch.rawSize, s.rawBytes);
    filterRows(p, y0, y1, raw);
    s.adler = adler32(1, raw, static_cast<uInt>(s.rawBytes));
    z_stream z{};
    if (deflateInit2(&z, Z_BEST_SPEED, Z_DEFLATED, -windowBits, 8, Z_RLE) != Z_OK) {
      s.failure = "deflateInit2 failed";
      return;
    }
    const std::size_t bound = deflateBound(&z, static_cast<uLong>(s.rawBytes)) + 16;
    unsigned char* out = room(scratch.out, scratch.outSize, bound);
    z.next_in = raw;
    z.avail_in = static_cast<uInt>(s.rawBytes);
    z.next_out = out;
    z.avail_out = static_cast<uInt>(bound);
    const int r = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
    const bool done = (last ? r == Z_STREAM_END : r == Z_OK && z.avail_in == 0) && z.avail_out > 0;
    s.deflated.assign(out, out + z.total_out);
    deflateEnd(&z);
    if (!done) s.failure = "deflate did not finish";
  } catch (const std::bad_alloc&) {
    s.failure = "out of memory";
  }
}

}  // namespace

std::vector<unsigned char> encodeBgr8Png(const unsigned char* bgr, int width, int height,
                                         std::size_t stride, const std::string& path) {
  if (width <= 0 || height <= 0) throw std::runtime_error(path + ": cannot encode an empty PNG");
  const Picture p{bgr, width, height, stride};
  const std::size_t rowBytes = 3 * static_cast<std::size_t>(width) + 1;
  const int rowsPerStrip =
      static_cast<int>(std::clamp<std::size_t>(kStripBytes / rowBytes, 1, height));
  const int strips = (height + rowsPerStrip - 1) / rowsPerStrip;
  const int windowBits =
      strips == 1 ? libpngWindowBits(rowBytes * static_cast<std::size_t>(height)) : 15;
  std::vector<Strip> parts(static_cast<std::size_t>(strips));
  std::vector<Scratch> scratch(static_cast<std::size_t>(core::bandThreads(strips)));
  core::forEachBand(strips, [&](int k, int worker) {
    const int y0 = k * rowsPerStrip;
    deflateStrip(p, y0, std::min(height, y0 + rowsPerStrip), k == strips - 1, windowBits,
                 scratch[static_cast<std::size_t>(worker)], parts[static_cast<std::size_t>(k)]);
  });
  std::vector<unsigned char> stream;
  std::size_t total = 6;
  for (const Strip& s : parts) {
    if (s.failure) throw std::runtime_error(path + ": cannot encode PNG (zlib: " + s.failure + ")");
    total += s.deflated.size();
  }
  stream.reserve(total);
  const std::array<unsigned char, 2> header =
      zlibHeader(strips == 1 ? rowBytes * static_cast<std::size_t>(height) : kStripBytes + 1);
  stream.insert(stream.end(), header.begin(), header.end());
  uLong adler = 1;
  for (const Strip& s : parts) {
    stream.insert(stream.end(), s.deflated.begin(), s.deflated.end());
    adler = adler32_combine(adler, s.adler, static_cast<z_off_t>(s.rawBytes));
  }
  put32(stream, static_cast<std::uint32_t>(adler));

  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  png.reserve(stream.size() + (stream.size() / kIdatBytes + 1) * 12 + 64);
  std::vector<unsigned char> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, static_cast<std::uint32_t>(height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive, not interlaced
  putChunk(png, "IHDR", ihdr.data(), ihdr.size());
  for (std::size_t at = 0; at < stream.size(); at += kIdatBytes)
    putChunk(png, "IDAT", stream.data() + at, std::min(kIdatBytes, stream.size() - at));
  putChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace phongdiff::compare
