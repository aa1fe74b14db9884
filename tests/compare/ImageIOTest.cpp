#include "phongdiff/compare/ImageIO.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "TestImages.hpp"
#include "phongdiff/core/InputError.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

core::Image varied(int w, int h) {
  core::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = image.pixel(x, y);
      p[0] = static_cast<float>(x) / static_cast<float>(w) + 1e-7f * static_cast<float>(y);
      p[1] = static_cast<float>(y) / 3.0f;                     // up to > 1
      p[2] = std::sin(static_cast<float>(x * 7 + y)) * 0.37f;  // negative too
      p[3] = (x + y) % 3 == 0 ? 0.0f : 1.0f;
    }
  return image;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(ImageIO, ExrRoundTripIsBitExactRgba) {
  phongdiff::test::TempDir dir;
  const core::Image image = varied(13, 7);
  writeImage(dir.file("x.exr"), image);
  const core::Image back = readImage(dir.file("x.exr"));
  ASSERT_EQ(back.width, 13);
  ASSERT_EQ(back.height, 7);
  ASSERT_EQ(back.rgba.size(), image.rgba.size());
  EXPECT_EQ(std::memcmp(back.rgba.data(), image.rgba.data(), image.rgba.size() * sizeof(float)), 0);
}

// `varied` with a triangle id per pixel: background (-1) where alpha is 0, and the
// extremes of what Image::primitive can hold elsewhere.
core::Image variedWithIds(int w, int h) {
  core::Image image = varied(w, h);
  image.primitive.resize(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < image.primitive.size(); ++i)
    image.primitive[i] = image.rgba[i * 4 + 3] == 0.0f ? -1
                         : i % 5 == 1                  ? std::numeric_limits<std::int32_t>::max()
                                                       : static_cast<std::int32_t>(i * 7919 % 1000);
  return image;
}

TEST(ImageIO, ExrRoundTripKeepsTriangleIdsBitExact) {
  phongdiff::test::TempDir dir;
  const core::Image image = variedWithIds(13, 7);
  writeImage(dir.file("ids.exr"), image);
  const core::Image back = readImage(dir.file("ids.exr"));
  EXPECT_EQ(back.primitive, image.primitive);
  ASSERT_EQ(back.rgba.size(), image.rgba.size());
  EXPECT_EQ(std::memcmp(back.rgba.data(), image.rgba.data(), image.rgba.size() * sizeof(float)), 0);
}

TEST(ImageIO, ExrWithoutIdsReadsBackWithoutIds) {
  phongdiff::test::TempDir dir;
  writeImage(dir.file("plain.exr"), varied(5, 4));
  EXPECT_TRUE(readImage(dir.file("plain.exr")).primitive.empty());
}

TEST(ImageIO, PngDropsTriangleIds) {
  phongdiff::test::TempDir dir;
  writeImage(dir.file("ids.png"), variedWithIds(5, 4));
  const cv::Mat m = cv::imread(dir.file("ids.png"), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(m.type(), CV_8UC3);
  EXPECT_TRUE(readImage(dir.file("ids.png")).primitive.empty());
}

TEST(ImageIO, InconsistentTriangleIdsAreRefusedAndWriteNothing) {
  phongdiff::test::TempDir dir;
  core::Image shortIds = variedWithIds(4, 4);
  shortIds.primitive.pop_back();
  EXPECT_THROW(writeImage(dir.file("short.exr"), shortIds), std::invalid_argument);
  core::Image belowBackground = variedWithIds(4, 4);
  belowBackground.primitive[3] = -2;
  EXPECT_THROW(writeImage(dir.file("below.exr"), belowBackground), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageIO, PngRoundTripIsWithinHalfAQuantisationStep) {
  phongdiff::test::TempDir dir;
  core::Image image = varied(9, 5);
  writeImage(dir.file("x.png"), image);
  const core::Image back = readImage(dir.file("x.png"));
  ASSERT_EQ(back.width, 9);
  ASSERT_EQ(back.height, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 9; ++x)
      for (int c = 0; c < 3; ++c) {
        const float v = std::clamp(image.pixel(x, y)[c], 0.0f, 1.0f);
        EXPECT_NEAR(back.pixel(x, y)[c], v, 0.5 / 255.0 + 1e-6) << x << "," << y << "," << c;
      }
  for (int i = 0; i < 45; ++i) EXPECT_EQ(back.rgba[i * 4 + 3], 1.0f);  // PNG is RGB: alpha 1
}

TEST(ImageIO, PngChannelsAreRgbNotBgr) {
  phongdiff::test::TempDir dir;
  writeImage(dir.file("red.png"), test::filled(2, 2, 1.0f, 0.0f, 0.0f));
  const cv::Mat m = cv::imread(dir.file("red.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(m.type(), CV_8UC3);
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));  // OpenCV's BGR: red last
}

// PNG is encoded by libpng with OpenCV's settings (PngCodec.hpp): the same bytes as
// cv::imencode, on a picture large enough for many IDAT chunks and every kind of run.
TEST(ImageIO, PngBytesAreOpenCvsBytes) {
  phongdiff::test::TempDir dir;
  const int w = 301, h = 97;
  core::Image image = varied(w, h);
  for (int y = 40; y < 60; ++y)  // a flat patch: long runs for the RLE strategy
    for (int x = 0; x < w; ++x) std::fill(image.pixel(x, y), image.pixel(x, y) + 3, 0.25f);
  writeImage(dir.file("x.png"), image);
  std::ifstream in(dir.file("x.png"), std::ios::binary);
  const std::vector<unsigned char> ours((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  cv::Mat bgr(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const float v = std::clamp(image.pixel(x, y)[2 - c], 0.0f, 1.0f);
        bgr.at<cv::Vec3b>(y, x)[c] = static_cast<unsigned char>(std::lround(v * 255.0f));
      }
  std::vector<unsigned char> theirs;
  ASSERT_TRUE(cv::imencode(".png", bgr, theirs));
  EXPECT_GT(ours.size(), 8u);
  EXPECT_EQ(ours, theirs);
}

TEST(ImageIO, ReadsPngAlphaAndTopRowFirst) {
  phongdiff::test::TempDir dir;
  cv::Mat bgra(2, 3, CV_8UC4, cv::Scalar(0, 0, 0, 255));
  bgra.at<cv::Vec4b>(0, 2) = cv::Vec4b(10, 20, 30, 0);  // top row, right column
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), bgra));
  const core::Image image = readImage(dir.file("a.png"));
  const float* p = image.pixel(2, 0);
  EXPECT_FLOAT_EQ(p[0], 30.0f / 255.0f);
  EXPECT_FLOAT_EQ(p[1], 20.0f / 255.0f);
  EXPECT_FLOAT_EQ(p[2], 10.0f / 255.0f);
  EXPECT_EQ(p[3], 0.0f);
  EXPECT_EQ(image.pixel(0, 1)[3], 1.0f);
}

TEST(ImageIO, ReadsSixteenBitGreyPngAndRgbExr) {
  phongdiff::test::TempDir dir;
  cv::Mat grey(1, 2, CV_16UC1);
  grey.at<unsigned short>(0, 0) = 65535;
  grey.at<unsigned short>(0, 1) = 13107;  // 0.2 of 65535
  ASSERT_TRUE(cv::imwrite(dir.file("g.png"), grey));
  const core::Image g = readImage(dir.file("g.png"));
  EXPECT_FLOAT_EQ(g.pixel(0, 0)[1], 1.0f);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(g.pixel(1, 0)[c], 0.2f);
  EXPECT_EQ(g.pixel(1, 0)[3], 1.0f);

  ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 1);  // OpenCV writes EXR only when asked to
  cv::Mat bgr(1, 1, CV_32FC3, cv::Scalar(0.25, 0.5, 2.0));
  ASSERT_TRUE(cv::imwrite(dir.file("rgb.exr"), bgr));
  const core::Image e = readImage(dir.file("rgb.exr"));
  EXPECT_EQ(e.pixel(0, 0)[0], 2.0f);
  EXPECT_EQ(e.pixel(0, 0)[1], 0.5f);
  EXPECT_EQ(e.pixel(0, 0)[2], 0.25f);
  EXPECT_EQ(e.pixel(0, 0)[3], 1.0f);  // no alpha channel: covered
}

TEST(ImageIO, WriteLeavesNoTempFile) {
  phongdiff::test::TempDir dir;
  writeImage(dir.file("out.exr"), varied(4, 4));
  writeImage(dir.file("out.PNG"), varied(4, 4));  // extension case does not matter
  auto names = dir.entries();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"out.PNG", "out.exr"}));
}

TEST(ImageIO, FailedWriteLeavesNeitherTempFileNorOutput) {
  phongdiff::test::TempDir dir;
  // A directory in the way: rename must fail (even for root, unlike chmod).
  std::filesystem::create_directory(dir.file("taken.png"));
  const std::string msg = errorOf([&] { writeImage(dir.file("taken.png"), varied(4, 4)); });
  EXPECT_TRUE(contains(msg, dir.file("taken.png") + ": cannot write"));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.png"});
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("taken.png")));
}

TEST(ImageIO, WriteIntoMissingDirectoryThrowsInputError) {
  phongdiff::test::TempDir dir;
  const std::string path = dir.file("no/such/dir/x.png");
  EXPECT_TRUE(contains(errorOf([&] { writeImage(path, varied(4, 4)); }), path + ": cannot write"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("no")));
}

TEST(ImageIO, FailedWriteKeepsThePreviousFile) {
  phongdiff::test::TempDir dir;
  const std::string path = dir.file("keep.png");
  writeImage(path, test::filled(3, 3, 1, 0, 0));
  EXPECT_THROW(writeImage(path, core::Image()), std::invalid_argument);
  EXPECT_EQ(readImage(path).width, 3);
}

TEST(ImageIO, UnknownExtensionThrowsAndWritesNothing) {
  phongdiff::test::TempDir dir;
  EXPECT_TRUE(contains(errorOf([&] { writeImage(dir.file("x.jpg"), varied(2, 2)); }),
                       "x.jpg: unknown image extension '.jpg'"));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageIO, MissingFileThrowsNamingIt) {
  phongdiff::test::TempDir dir;
  const std::string path = dir.file("absent.exr");
  EXPECT_EQ(errorOf([&] { readImage(path); }), path + ": cannot read: No such file or directory");
}

TEST(ImageIO, DirectoryThrowsNamingIt) {
  phongdiff::test::TempDir dir;
  std::filesystem::create_directory(dir.file("d.exr"));
  EXPECT_EQ(errorOf([&] { readImage(dir.file("d.exr")); }),
            dir.file("d.exr") + ": is a directory, expected a PNG or EXR file");
}

TEST(ImageIO, NonImageThrowsNamingIt) {
  phongdiff::test::TempDir dir;
  const std::string path = dir.file("scene.png");
  std::ofstream(path) << "{\"not\": \"an image\"}\n";
  EXPECT_EQ(errorOf([&] { readImage(path); }), path + ": not a PNG or EXR image");
}

TEST(ImageIO, TruncatedPngThrowsNamingIt) {
  phongdiff::test::TempDir dir;
  writeImage(dir.file("full.png"), varied(32, 32));
  std::ifstream in(dir.file("full.png"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::string path = dir.file("cut.png");
  std::ofstream(path, std::ios::binary) << bytes.substr(0, 40);
  EXPECT_TRUE(contains(errorOf([&] { readImage(path); }), path + ": cannot decode image"));
}

}  // namespace
}  // namespace phongdiff::compare
