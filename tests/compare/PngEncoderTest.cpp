// The PNG pictures' encoder (PngEncoder.cpp): one strip gives the bytes libpng gave through
// OpenCV's encoder; many strips, compressed on every core, decode (with libpng) to the same
// pixels.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "PngCodec.hpp"

namespace phongdiff::compare {
namespace {

// Smooth ramps, flat runs and noise: every kind of row the RLE strategy meets.
cv::Mat picture(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat bgr(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
      const int kind = (y / 7) % 3;
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<unsigned char>(kind == 0   ? (x + 3 * y + 50 * c) / 4
                                          : kind == 1 ? 40 * c
                                                      : rng());
    }
  return bgr;
}

std::vector<unsigned char> ours(const cv::Mat& bgr) {
  return encodeBgr8Png(bgr.data, bgr.cols, bgr.rows, bgr.step[0], "x.png");
}

TEST(PngEncoder, OneStripGivesLibpngsBytes) {
  // Sizes from one pixel through libpng's small-window cases to just under one strip (2 MiB).
  const std::pair<int, int> sizes[] = {{1, 1},    {2, 1},     {1, 7},     {3, 3},
                                       {17, 5},   {40, 40},   {73, 74},   {100, 53},
                                       {301, 97}, {640, 480}, {998, 404}, {1000, 698}};
  for (const auto& [w, h] : sizes) {
    const cv::Mat bgr = picture(w, h, static_cast<unsigned>(w * 131 + h));
    std::vector<unsigned char> theirs;
    ASSERT_TRUE(cv::imencode(".png", bgr, theirs));
    EXPECT_EQ(ours(bgr), theirs) << w << "x" << h;
  }
}

// A non-contiguous picture (a view with a stride) is read row by row.
TEST(PngEncoder, StrideIsHonoured) {
  const cv::Mat big = picture(90, 30, 5);
  const cv::Mat view = big(cv::Rect(7, 3, 61, 20));
  std::vector<unsigned char> theirs;
  ASSERT_TRUE(cv::imencode(".png", view.clone(), theirs));
  EXPECT_EQ(ours(view), theirs);
}

TEST(PngEncoder, ManyStripsDecodeToTheSamePixels) {
  const std::pair<int, int> sizes[] = {{1000, 699}, {1000, 2101}, {4096, 600}, {1, 900000}};
  for (const auto& [w, h] : sizes) {
    const cv::Mat bgr = picture(w, h, static_cast<unsigned>(w + h));
    const std::vector<unsigned char> png = ours(bgr);
    // libpng checks every CRC and the stream's Adler-32 as it reads.
    const core::Image back = decodePngWithLibpng(
        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), "x.png");
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    long wrong = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          wrong +=
              back.pixel(x, y)[c] != static_cast<float>(bgr.at<cv::Vec3b>(y, x)[2 - c] / 255.0);
    EXPECT_EQ(wrong, 0) << w << "x" << h;
    std::vector<unsigned char> theirs;
    ASSERT_TRUE(cv::imencode(".png", bgr, theirs));
    // The strips restart the RLE state: a few bytes each, no more.
    EXPECT_LT(png.size(), theirs.size() + theirs.size() / 100 + 64) << w << "x" << h;
  }
}

}  // namespace
}  // namespace phongdiff::compare
