// Our scan-line EXR decoder (NONE, ZIPS, ZIP) against OpenEXR on the same files: every
// pixel's bits the same, and every damaged chunk refused with one line.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <half.h>
#include <libdeflate.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "TestImages.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::string readError(const std::string& path) {
  try {
    readImage(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no InputError";
}

struct ExrCase {
  std::vector<std::string> names;  // colour channels
  Imf::PixelType type;
  Imf::Compression compression;
  bool ids;
  int width, height, yMin;
};

// Random bits in every channel (NaNs, infinities, subnormals and all), ids up to 2^31.
void writeRandomExr(const std::string& path, const ExrCase& c, unsigned seed) {
  std::mt19937 random(seed);
  const auto n = static_cast<std::size_t>(c.width) * c.height;
  Imf::Header header(Imath::Box2i({0, 0}, {c.width - 1, c.height - 1}),
                     Imath::Box2i({0, c.yMin}, {c.width - 1, c.yMin + c.height - 1}));
  header.compression() = c.compression;
  Imf::FrameBuffer frame;
  const Imath::Box2i window = header.dataWindow();
  std::vector<std::vector<std::uint32_t>> planes;
  const std::size_t size = c.type == Imf::HALF ? 2 : 4;
  for (const std::string& name : c.names) {
    planes.emplace_back(n);
    for (std::uint32_t& v : planes.back()) v = static_cast<std::uint32_t>(random());
    std::vector<std::uint32_t>& plane = planes.back();
    if (c.type == Imf::HALF)  // the low 16 bits of each word, packed
      for (std::size_t i = 0; i < n; ++i)
        reinterpret_cast<std::uint16_t*>(plane.data())[i] = static_cast<std::uint16_t>(plane[i]);
    header.channels().insert(name, Imf::Channel(c.type));
    frame.insert(name, Imf::Slice::Make(c.type, plane.data(), window, size,
                                        size * static_cast<std::size_t>(c.width)));
  }
  if (c.ids) {
    planes.emplace_back(n);
    for (std::uint32_t& v : planes.back())
      v = static_cast<std::uint32_t>(random() % 4 == 0 ? 0u : random() % (2147483648u + 1u));
    header.channels().insert(kTriangleIdChannel, Imf::Channel(Imf::UINT));
    frame.insert(kTriangleIdChannel, Imf::Slice::Make(Imf::UINT, planes.back().data(), window, 4,
                                                      4 * static_cast<std::size_t>(c.width)));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(c.height);
}

// The file as OpenEXR reads it into our layout, the way ExrCodec asks it to.
core::Image readWithOpenExr(const std::string& path) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i window = file.header().dataWindow();
  const bool grey = file.header().channels().findChannel("Y") != nullptr;
  core::Image image(window.max.x - window.min.x + 1, window.max.y - window.min.y + 1);
  Imf::FrameBuffer frame;
  const std::size_t xStride = 4 * sizeof(float);
  const std::size_t yStride = xStride * static_cast<std::size_t>(image.width);
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    if (grey && c > 0 && c < 3) continue;
    frame.insert(grey && c == 0 ? "Y" : names[c],
                 Imf::Slice::Make(Imf::FLOAT, image.rgba.data() + c, window, xStride, yStride, 1, 1,
                                  c == 3 ? 1.0 : 0.0));
  }
  std::vector<std::uint32_t> ids(image.rgba.size() / 4);
  const bool hasIds = file.header().channels().findChannel(kTriangleIdChannel) != nullptr;
  if (hasIds)
    frame.insert(kTriangleIdChannel, Imf::Slice::Make(Imf::UINT, ids.data(), window, 4,
                                                      4 * static_cast<std::size_t>(image.width)));
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  if (grey)
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
      image.rgba[i + 1] = image.rgba[i + 2] = image.rgba[i];
  if (hasIds)
    for (std::uint32_t v : ids) image.primitive.push_back(static_cast<std::int32_t>(v - 1u));
  return image;
}

void expectSameBits(const core::Image& ours, const core::Image& openexr, const std::string& what) {
  ASSERT_EQ(ours.width, openexr.width) << what;
  ASSERT_EQ(ours.height, openexr.height) << what;
  ASSERT_EQ(ours.rgba.size(), openexr.rgba.size()) << what;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < ours.rgba.size(); ++i)
    differing += std::memcmp(&ours.rgba[i], &openexr.rgba[i], sizeof(float)) != 0;
  EXPECT_EQ(differing, 0u) << what;
  EXPECT_EQ(ours.primitive, openexr.primitive) << what;
}

TEST(ExrScanlineDecoder, EveryLayoutAndCompressionReadsTheBitsOpenExrReads) {
  const phongdiff::test::TempDir dir;
  int k = 0;
  for (const Imf::Compression compression :
       {Imf::NO_COMPRESSION, Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION})
    for (const Imf::PixelType type : {Imf::HALF, Imf::FLOAT})
      for (const bool ids : {false, true})
        for (const std::vector<std::string>& names :
             {std::vector<std::string>{"R", "G", "B", "A"}, {"R", "G", "B"}, {"Y"}, {"Y", "A"}}) {
          // 37 lines: a last ZIP chunk of 5; lines from 3, as chunks name them.
          const ExrCase c{names, type, compression, ids, 29, 37, k % 2 == 0 ? 0 : 3};
          const std::string path = dir.file("case" + std::to_string(k) + ".exr");
          writeRandomExr(path, c, static_cast<unsigned>(k++));
          expectSameBits(readImage(path), readWithOpenExr(path), path);
        }
}

TEST(ExrScanlineDecoder, PhongdiffsOwnFilesReadBackBitForBit) {
  const phongdiff::test::TempDir dir;
  core::Image image = test::withIds(test::leftCovered(33, 50, 20), 7);
  image.pixel(3, 4)[1] = -0.0f;
  image.pixel(30, 49)[2] = 1e-42f;  // subnormal
  for (const bool ids : {false, true}) {
    core::Image written = image;
    if (!ids) written.primitive.clear();
    const std::string path = dir.file(ids ? "ids.exr" : "plain.exr");
    writeImage(path, written);
    const core::Image ours = readImage(path);
    expectSameBits(ours, readWithOpenExr(path), path);
    EXPECT_EQ(std::memcmp(ours.rgba.data(), written.rgba.data(), 4 * ours.rgba.size()), 0);
    EXPECT_EQ(ours.primitive, written.primitive);
  }
}

// Where the offset-table entry of a one-chunk file is: the 8 bytes just before the chunk
// they point to.
std::size_t onlyTableEntry(const std::string& bytes) {
  for (std::size_t at = 0; at + 8 <= bytes.size(); ++at) {
    std::uint64_t offset = 0;
    std::memcpy(&offset, bytes.data() + at, 8);
    if (offset == at + 8) return at;
  }
  return 0;
}

// A one-chunk ZIP file (16 lines) whose chunk data is replaced by `data`, declared as its size.
std::string withChunk(const std::string& bytes, const std::string& data) {
  std::string out = bytes.substr(0, onlyTableEntry(bytes) + 8 + 4);  // through the chunk's y
  const auto size = static_cast<std::uint32_t>(data.size());
  out.append(reinterpret_cast<const char*>(&size), 4);
  return out + data;
}

std::string zlib(const std::string& raw) {
  libdeflate_compressor* c = libdeflate_alloc_compressor(6);
  std::string out(libdeflate_zlib_compress_bound(c, raw.size()), '\0');
  out.resize(libdeflate_zlib_compress(c, raw.data(), raw.size(), out.data(), out.size()));
  libdeflate_free_compressor(c);
  return out;
}

class DamagedExr : public ::testing::Test {
 protected:
  void SetUp() override {
    writeImage(dir.file("good.exr"), test::leftCovered(8, 16, 3));  // one chunk of 16 lines
    good = fileBytes(dir.file("good.exr"));
  }
  phongdiff::test::TempDir dir;
  std::string good;
  static constexpr std::size_t kLineBytes = 8 * 4 * 4;  // R, G, B, A as float
};

TEST_F(DamagedExr, ChunkThatInflatesShortIsRefused) {
  const std::string path =
      dir.write("short.exr", withChunk(good, zlib(std::string(16 * kLineBytes - 4, '\x80'))));
  EXPECT_THAT(readError(path), StartsWith(path + ": byte "));
  EXPECT_THAT(readError(path), HasSubstr(": ZIP chunk 0 inflates to 2044 bytes; expected 2048 for "
                                         "its 16 lines"));
}

TEST_F(DamagedExr, ChunkThatInflatesLongOrIsNotZlibIsRefused) {
  const std::string longer =
      dir.write("long.exr", withChunk(good, zlib(std::string(16 * kLineBytes + 1, '\x80'))));
  EXPECT_THAT(readError(longer),
              HasSubstr(": ZIP chunk 0 inflates to more than the 2048 bytes of its 16 lines"));
  const std::string garbage = dir.write("garbage.exr", withChunk(good, std::string(40, 'x')));
  EXPECT_THAT(readError(garbage),
              HasSubstr(": ZIP chunk 0 of 40 bytes is not a valid zlib stream"));
}

TEST_F(DamagedExr, TruncatedChunkIsRefusedNamingWhatIsLeft) {
  const std::string path = dir.write("cut.exr", good.substr(0, good.size() - 3));
  const std::string error = readError(path);
  EXPECT_THAT(error, StartsWith(path + ": byte "));
  EXPECT_THAT(error, HasSubstr(": chunk 0 declares "));
  EXPECT_THAT(error, HasSubstr(" bytes, file ends after "));
}

TEST_F(DamagedExr, OffsetOutsideTheChunksOrForAnotherLineIsRefused) {
  const std::size_t entry = onlyTableEntry(good);
  ASSERT_GT(entry, 0u);
  std::string beyond = good;
  const std::uint64_t far = 1u << 30;
  std::memcpy(beyond.data() + entry, &far, 8);
  const std::string path = dir.write("beyond.exr", beyond);
  EXPECT_EQ(readError(path), path + ": byte " + std::to_string(entry) +
                                 ": chunk 0 offset 1073741824 is outside the file's chunks "
                                 "(bytes " +
                                 std::to_string(entry + 8) + " to " + std::to_string(good.size()) +
                                 ")");
  std::string otherLine = good;
  const std::int32_t y = 16;
  std::memcpy(otherLine.data() + entry + 8, &y, 4);
  const std::string moved = dir.write("moved.exr", otherLine);
  EXPECT_EQ(readError(moved), moved + ": byte " + std::to_string(entry + 8) +
                                  ": chunk 0 is for line 16; expected line 0");
}

}  // namespace
}  // namespace phongdiff::compare
