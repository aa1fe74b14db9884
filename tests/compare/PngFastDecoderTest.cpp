// Our PNG fast path (PngFastDecoder.hpp) against libpng on the same files: every filter type,
// every 8-bit colour type it takes, odd widths, one-pixel images, several zlib settings; the
// same bits in every float. Files outside the fast path are declined and decoded by libpng.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "PngCodec.hpp"
#include "PngFastDecoder.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::compare {
namespace {

using Bytes = std::vector<unsigned char>;

void put32(Bytes& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(v >> s));
}

void chunk(Bytes& out, const char* type, const Bytes& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  Bytes body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put32(out, static_cast<std::uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
}

// The spec's forward filter of one row (the inverse of what the decoder undoes).
Bytes filterRow(int type, const unsigned char* row, const unsigned char* prior, std::size_t n,
                int bpp) {
  Bytes out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int a = i >= static_cast<std::size_t>(bpp) ? row[i - bpp] : 0;
    const int b = prior[i];
    const int c = i >= static_cast<std::size_t>(bpp) ? prior[i - bpp] : 0;
    int predicted = 0;
    if (type == 1) predicted = a;
    if (type == 2) predicted = b;
    if (type == 3) predicted = (a + b) / 2;
    if (type == 4) {
      const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
      predicted = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }
    out[i] = static_cast<unsigned char>(row[i] - predicted);
  }
  return out;
}

struct PngSpec {
  std::uint32_t width = 1, height = 1;
  int colour = 2;   // PNG colour type
  int filter = -1;  // every row this filter, or -1: row y takes filter y % 5
  int level = 6;    // zlib level
  int strategy = Z_DEFAULT_STRATEGY;
  std::size_t idatSize = 0;  // the stream split into IDAT chunks of this size (0: one)
  unsigned seed = 1;
};

int channelsOf(int colour) {
  return colour == 0 ? 1 : colour == 2 ? 3 : colour == 4 ? 2 : 4;
}

// Random pixels with runs and smooth stretches, so that every filter sees both.
Bytes makePixels(const PngSpec& s) {
  std::mt19937 rng(s.seed);
  const std::size_t n = std::size_t{s.width} * s.height * channelsOf(s.colour);
  Bytes px(n);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned r = rng() % 4;
    px[i] = r == 0 ? static_cast<unsigned char>(rng()) : i > 0 ? px[i - 1] : 7;
    if (r == 1) px[i] = static_cast<unsigned char>(px[i] + 1);
  }
  return px;
}

Bytes encodePng(const PngSpec& s, const Bytes& px) {
  const int bpp = channelsOf(s.colour);
  const std::size_t rowBytes = std::size_t{s.width} * bpp;
  Bytes raw;
  const Bytes zeros(rowBytes, 0);
  for (std::uint32_t y = 0; y < s.height; ++y) {
    const int type = s.filter >= 0 ? s.filter : static_cast<int>(y % 5);
    const unsigned char* row = px.data() + y * rowBytes;
    const unsigned char* prior = y > 0 ? row - rowBytes : zeros.data();
    raw.push_back(static_cast<unsigned char>(type));
    const Bytes f = filterRow(type, row, prior, rowBytes, bpp);
    raw.insert(raw.end(), f.begin(), f.end());
  }
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, s.level, Z_DEFLATED, 15, 8, s.strategy), Z_OK);
  Bytes stream(deflateBound(&z, static_cast<uLong>(raw.size())));
  z.next_in = raw.data();
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = stream.data();
  z.avail_out = static_cast<uInt>(stream.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  stream.resize(z.total_out);
  deflateEnd(&z);

  Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Bytes ihdr;
  put32(ihdr, s.width);
  put32(ihdr, s.height);
  ihdr.insert(ihdr.end(), {8, static_cast<unsigned char>(s.colour), 0, 0, 0});
  chunk(out, "IHDR", ihdr);
  chunk(out, "tEXt", Bytes{'k', 0, 'v'});
  const std::size_t step = s.idatSize > 0 ? s.idatSize : stream.size();
  for (std::size_t at = 0; at < stream.size(); at += step)
    chunk(out, "IDAT",
          Bytes(stream.begin() + at, stream.begin() + std::min(stream.size(), at + step)));
  chunk(out, "IEND", {});
  return out;
}

std::string_view view(const Bytes& b) {
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

// The fast path takes the file and gives libpng's floats, bit for bit.
void expectSameAsLibpng(const Bytes& file, const std::string& what) {
  const std::optional<core::Image> fast = decodePngFast(view(file), "f.png");
  ASSERT_TRUE(fast.has_value()) << what << ": declined";
  const core::Image ref = decodePngWithLibpng(view(file), "f.png");
  ASSERT_EQ(fast->width, ref.width) << what;
  ASSERT_EQ(fast->height, ref.height) << what;
  ASSERT_EQ(fast->rgba.size(), ref.rgba.size()) << what;
  EXPECT_EQ(std::memcmp(fast->rgba.data(), ref.rgba.data(), ref.rgba.size() * sizeof(float)), 0)
      << what;
  EXPECT_TRUE(fast->primitive.empty());
}

TEST(PngFastDecoder, EveryFilterAndColourTypeGivesLibpngsFloats) {
  for (int colour : {0, 2, 4, 6})
    for (int filter : {0, 1, 2, 3, 4, -1})
      for (std::uint32_t width : {1u, 2u, 3u, 5u, 6u, 7u, 16u, 17u, 31u, 64u, 101u}) {
        PngSpec s;
        s.width = width;
        s.height = width == 1 ? 1 : 9;
        s.colour = colour;
        s.filter = filter;
        s.seed = width * 31 + colour * 7 + static_cast<unsigned>(filter + 1);
        expectSameAsLibpng(encodePng(s, makePixels(s)), "colour " + std::to_string(colour) +
                                                            " filter " + std::to_string(filter) +
                                                            " width " + std::to_string(width));
      }
}

TEST(PngFastDecoder, EveryZlibSettingAndIdatSplitGivesLibpngsFloats) {
  const int strategies[] = {Z_DEFAULT_STRATEGY, Z_RLE, Z_FIXED, Z_HUFFMAN_ONLY, Z_FILTERED};
  for (int level : {0, 1, 6, 9})
    for (int strategy : strategies)
      for (std::size_t idat : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8192}}) {
        PngSpec s;
        s.width = 300;
        s.height = 40;
        s.level = level;
        s.strategy = strategy;
        s.idatSize = idat;
        expectSameAsLibpng(encodePng(s, makePixels(s)),
                           "level " + std::to_string(level) + " strategy " +
                               std::to_string(strategy) + " idat " + std::to_string(idat));
      }
}

TEST(PngFastDecoder, OnePixelImagesOfEveryValue) {
  for (int colour : {0, 2, 4, 6})
    for (int v = 0; v < 256; v += 5) {
      PngSpec s;
      s.colour = colour;
      s.filter = v % 5;
      Bytes px(static_cast<std::size_t>(channelsOf(colour)), static_cast<unsigned char>(v));
      px.back() = static_cast<unsigned char>(255 - v);
      expectSameAsLibpng(encodePng(s, px), "value " + std::to_string(v));
    }
}

TEST(PngFastDecoder, EveryByteValueIsDividedBy255AsLibpngDoes) {
  PngSpec s;
  s.width = 256;
  s.colour = 0;
  s.filter = 0;
  Bytes px(256);
  for (int v = 0; v < 256; ++v) px[static_cast<std::size_t>(v)] = static_cast<unsigned char>(v);
  const Bytes file = encodePng(s, px);
  expectSameAsLibpng(file, "all values");
  const core::Image image = *decodePngFast(view(file), "f.png");
  for (int v = 0; v < 256; ++v) {
    EXPECT_EQ(image.pixel(v, 0)[0], static_cast<float>(v / 255.0));
    EXPECT_EQ(image.pixel(v, 0)[3], 1.0f);
  }
}

// Files the fast path leaves to libpng: decodePng still gives libpng's pixels or its error.
TEST(PngFastDecoder, DeclinesWhatItDoesNotHandle) {
  PngSpec s;
  s.width = 20;
  s.height = 5;
  const Bytes good = encodePng(s, makePixels(s));
  ASSERT_TRUE(decodePngFast(view(good), "f.png").has_value());
  const auto declined = [](Bytes file, const std::string& what) {
    EXPECT_FALSE(decodePngFast(view(file), "f.png").has_value()) << what;
    std::string fast, ref;
    try {
      (void)decodePng(view(file), "f.png");
    } catch (const core::InputError& e) {
      fast = e.what();
    }
    try {
      (void)decodePngWithLibpng(view(file), "f.png");
    } catch (const core::InputError& e) {
      ref = e.what();
    }
    EXPECT_EQ(fast, ref) << what;
  };
  const std::size_t ihdr = 8, idat = 8 + 25 + 15;  // after the signature; after IHDR, tEXt
  Bytes b = good;
  b[ihdr + 8 + 8] = 16;  // bit depth 16 (the CRC then fails too)
  declined(b, "16-bit header");
  b = good;
  b[idat + 8 + 4] ^= 1;  // a byte of the stream: the CRC no longer matches
  declined(b, "IDAT CRC");
  b = good;
  b.resize(b.size() - 12);  // no IEND
  declined(b, "truncated");
  b = good;
  b[idat + 8] = 0x48;  // CMF: a 4 KiB window
  declined(b, "small window");
  s.filter = 5;  // not a filter type: libpng's error, not ours
  declined(encodePng(s, makePixels(s)), "filter type 5");
  declined(Bytes(good.begin(), good.begin() + 8), "signature only");
}

}  // namespace
}  // namespace phongdiff::compare
