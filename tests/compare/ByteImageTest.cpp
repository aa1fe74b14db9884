// Two 8-bit images compared as bytes give, bit for bit, what their float images give: every
// figure, the JSON, the error map, SSIM; and readComparisonInputs keeps bytes only when both
// files are such PNGs.
#include "phongdiff/compare/ByteImage.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>
#include <random>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ComparisonInputs.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/StructuralSimilarity.hpp"
#include "phongdiff/core/InputError.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

// Smooth shading with noise and a coverage edge: shading, quantization, background, coverage
// and equal pixels all occur.
ByteImage render(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  ByteImage im{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      const bool inside = (x - w / 2) * (x - w / 2) + (y - h / 2) * (y - h / 2) < w * h / 5;
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(inside ? (x * 3 + y * 2 + 40 * c) % 256 : 20);
      if (inside && rng() % 3 == 0) p[rng() % 3] ^= static_cast<std::uint8_t>(rng() % 4);
      p[3] = inside ? 255 : 0;
      if (rng() % 97 == 0) p[3] = static_cast<std::uint8_t>(rng());
    }
  return im;
}

TEST(ByteImage, ComparedAsBytesGivesTheFloatImagesFiguresBitForBit) {
  for (const auto& [w, h] : {std::pair{7, 5}, std::pair{64, 48}, std::pair{301, 97}}) {
    const ByteImage a = render(w, h, 1), b = render(w, h, 2);
    const core::Image fa = toImage(a), fb = toImage(b);
    for (const double threshold : {kHalfStep, 0.05}) {
      const CompareOptions options{.overThreshold = threshold};
      const Comparison bytes = compare(a, b, options);
      const Comparison floats = compare(fa, fb, options);
      EXPECT_EQ(bytes.toJson().dump(), floats.toJson().dump()) << w << "x" << h;
      EXPECT_EQ(bytes.errors.error, floats.errors.error);
      EXPECT_EQ(bytes.errors.flags, floats.errors.flags);
      if (w >= kSsimMinSide && h >= kSsimMinSide) {
        ASSERT_TRUE(bytes.metrics.ssim.has_value());
        EXPECT_EQ(std::memcmp(&*bytes.metrics.ssim, &*floats.metrics.ssim, sizeof(double)), 0);
      }
    }
  }
}

TEST(ByteImage, SsimOfBytesIsSsimOfTheirFloats) {
  const ByteImage a = render(130, 90, 3), b = render(130, 90, 4);
  const SsimResult bytes = structuralSimilarityDetailed(a, b, {.map = true});
  const SsimResult floats = structuralSimilarityDetailed(toImage(a), toImage(b), {.map = true});
  EXPECT_EQ(bytes.perChannel, floats.perChannel);
  EXPECT_EQ(bytes.map, floats.map);
}

// Files of more than 16 KiB of rows: below that our encoder, as libpng, declares a smaller zlib
// window, which the fast path leaves to libpng (PngFastDecoder.hpp).
TEST(ByteImage, ReadIsReadImageOfTheSameFile) {
  test::TempDir dir;
  const core::Image written = toImage(render(120, 80, 5));
  core::Image opaque = written;
  for (std::size_t i = 3; i < opaque.rgba.size(); i += 4) opaque.rgba[i] = 1.0f;
  writeImage(dir.file("x.png"), opaque);
  const std::optional<ByteImage> bytes = readByteImage(dir.file("x.png"));
  ASSERT_TRUE(bytes.has_value());
  EXPECT_EQ(toImage(*bytes).rgba, readImage(dir.file("x.png")).rgba);
  writeImage(dir.file("x.exr"), opaque);
  EXPECT_FALSE(readByteImage(dir.file("x.exr")).has_value());
}

// A FIFO is refused as readImage refuses it, at once (opening it to read would wait for a
// writer).
TEST(ByteImage, FifoIsRefusedWithoutWaiting) {
  test::TempDir dir;
  ASSERT_EQ(::mkfifo(dir.file("pipe.png").c_str(), 0600), 0);
  EXPECT_THROW((void)readByteImage(dir.file("pipe.png")), core::InputError);
}

TEST(ByteImage, InputsAreBytesOnlyWhenBothFilesArePngsAndNoFloatsAreAsked) {
  test::TempDir dir;
  const core::Image image = toImage(render(120, 80, 6));
  writeImage(dir.file("a.png"), image);
  writeImage(dir.file("b.png"), image);
  writeImage(dir.file("b.exr"), image);
  const ComparisonInputs both = readComparisonInputs(dir.file("a.png"), dir.file("b.png"), false);
  EXPECT_TRUE(both.asBytes());
  EXPECT_EQ(both.a.width, 120);
  EXPECT_TRUE(both.a.rgba.empty());
  const ComparisonInputs mixed = readComparisonInputs(dir.file("a.png"), dir.file("b.exr"), false);
  EXPECT_FALSE(mixed.asBytes());
  EXPECT_EQ(mixed.a.rgba, readImage(dir.file("a.png")).rgba);
  EXPECT_EQ(mixed.b.rgba, readImage(dir.file("b.exr")).rgba);
  const ComparisonInputs floats = readComparisonInputs(dir.file("a.png"), dir.file("b.png"), true);
  EXPECT_FALSE(floats.asBytes());
  EXPECT_EQ(floats.compareWith({}).toJson(), both.compareWith({}).toJson());
}

}  // namespace
}  // namespace phongdiff::compare
