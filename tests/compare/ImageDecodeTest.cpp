// The PNG and EXR decoders on files other writers make and on bad files: what each
// layout reads as, and that every fault is one InputError and nothing on stderr.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <half.h>
#include <png.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "TestImages.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// The InputError's message, and whatever was printed on stderr meanwhile.
struct Outcome {
  std::string error;
  std::string printed;
};

Outcome readFault(const std::string& path) {
  Outcome o;
  ::testing::internal::CaptureStderr();
  try {
    readImage(path);
    o.error = "no InputError";
  } catch (const core::InputError& e) {
    o.error = e.what();
  }
  o.printed = ::testing::internal::GetCapturedStderr();
  return o;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// A limit the messages can name exactly, restored by the destructor.
struct BudgetOfOneGiB {
  BudgetOfOneGiB() { core::MemoryBudget::setLimit(std::uint64_t(1) << 30); }
  ~BudgetOfOneGiB() { core::MemoryBudget::setLimit(0); }
};

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string bigEndian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return bigEndian(static_cast<std::uint32_t>(data.size())) + type + data +
         bigEndian(crc32(type + data));
}

TEST(ImageDecode, PngLargerThanTheMemoryBudgetIsRefusedBeforeDecoding) {
  // A 30000x30000 RGB header and the start of its pixels: was decoded to 2.7 GB for 28 s.
  const phongdiff::test::TempDir dir;
  const std::string ihdr = bigEndian(30000) + bigEndian(30000) + std::string("\x08\x02\0\0\0", 5);
  const std::string path = dir.write(
      "huge.png", "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) + chunk("IDAT", std::string(64, 'x')));
  const BudgetOfOneGiB budget;
  const Outcome o = readFault(path);
  // 9e8 pixels x (4 bytes of RGBA8 + 16 of float RGBA).
  EXPECT_EQ(o.error, path +
                         ": needs 17 GiB for decoding 30000x30000 pixels (20 bytes each), "
                         "above the memory limit of 1.0 GiB");
  EXPECT_EQ(o.printed, "");
}

TEST(ImageDecode, TruncatedPngPrintsNothingButOurError) {
  // libpng used to print "libpng error: ..." before our line.
  const phongdiff::test::TempDir dir;
  writeImage(dir.file("full.png"), test::filled(32, 32, 0.3f, 0.6f, 0.9f));
  const std::string bytes = fileBytes(dir.file("full.png"));
  const std::string path = dir.write("cut.png", bytes.substr(0, bytes.size() / 2));
  const Outcome o = readFault(path);
  EXPECT_EQ(o.error, path + ": cannot decode image (libpng: file ends early (truncated?))");
  EXPECT_EQ(o.printed, "");
}

TEST(ImageDecode, PngWithABadChecksumNamesLibpngsReason) {
  const phongdiff::test::TempDir dir;
  writeImage(dir.file("full.png"), test::filled(8, 8, 0.3f, 0.6f, 0.9f));
  std::string bytes = fileBytes(dir.file("full.png"));
  const std::size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const auto byte = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]));
  };
  const std::uint32_t length =
      byte(idat - 4) << 24 | byte(idat - 3) << 16 | byte(idat - 2) << 8 | byte(idat - 1);
  bytes[idat + 4 + length] = static_cast<char>(bytes[idat + 4 + length] ^ 0x55);  // its CRC
  const std::string path = dir.write("crc.png", bytes);
  const Outcome o = readFault(path);
  EXPECT_EQ(o.error, path + ": cannot decode image (libpng: IDAT: CRC error)");
  EXPECT_EQ(o.printed, "");
}

// Written by libpng's simplified API, which makes the palette and tRNS chunks itself.
void writeSimplePng(const std::string& path, png_uint_32 format, int w, int h,
                    const std::vector<unsigned char>& pixels,
                    const std::vector<unsigned char>& colormap = {}) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(w);
  image.height = static_cast<png_uint_32>(h);
  image.format = format;
  image.colormap_entries = static_cast<png_uint_32>(colormap.size() / 4);
  ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, pixels.data(), 0,
                                      colormap.empty() ? nullptr : colormap.data()))
      << image.message;
}

TEST(ImageDecode, PalettePngWithTransparencyReadsItsColoursAndAlpha) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.file("palette.png");
  writeSimplePng(path, PNG_FORMAT_RGBA_COLORMAP, 2, 1, {0, 1},
                 {255, 0, 0, 255, /**/ 0, 51, 102, 0});
  const core::Image image = readImage(path);
  ASSERT_EQ(image.width, 2);
  EXPECT_EQ(std::vector<float>(image.rgba.begin(), image.rgba.end()),
            (std::vector<float>{1, 0, 0, 1, 0, 0.2f, 0.4f, 0}));
}

TEST(ImageDecode, GreyAlphaPngIsGreyWithItsAlpha) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.file("ga.png");
  writeSimplePng(path, PNG_FORMAT_GA, 2, 1, {51, 255, 204, 0});
  const core::Image image = readImage(path);
  EXPECT_EQ(std::vector<float>(image.rgba.begin(), image.rgba.end()),
            (std::vector<float>{0.2f, 0.2f, 0.2f, 1, 0.8f, 0.8f, 0.8f, 0}));
}

TEST(ImageDecode, SixteenBitRgbaPngIsOver65535) {
  const phongdiff::test::TempDir dir;
  cv::Mat bgra(1, 1, CV_16UC4, cv::Scalar(13107, 0, 65535, 26214));  // B G R A
  ASSERT_TRUE(cv::imwrite(dir.file("rgba16.png"), bgra));
  const core::Image image = readImage(dir.file("rgba16.png"));
  EXPECT_EQ(std::vector<float>(image.rgba.begin(), image.rgba.end()),
            (std::vector<float>{1, 0, 0.2f, 0.4f}));
}

// An EXR with the given channels of one type, every sample `value`.
void writeExr(const std::string& path, const std::vector<std::string>& names, Imf::PixelType type,
              float value, int w = 2, int h = 1,
              Imf::Compression compression = Imf::ZIP_COMPRESSION) {
  Imf::Header header(w, h);
  header.compression() = compression;
  Imf::FrameBuffer frame;
  static std::vector<float> floats;
  static std::vector<half> halves;
  static std::vector<unsigned> uints;
  floats.assign(static_cast<std::size_t>(w * h), value);
  halves.assign(static_cast<std::size_t>(w * h), half(value));
  uints.assign(static_cast<std::size_t>(w * h), static_cast<unsigned>(value));
  char* base = type == Imf::UINT   ? reinterpret_cast<char*>(uints.data())
               : type == Imf::HALF ? reinterpret_cast<char*>(halves.data())
                                   : reinterpret_cast<char*>(floats.data());
  const std::size_t size = type == Imf::HALF ? 2 : 4;
  for (const std::string& name : names) {
    header.channels().insert(name, Imf::Channel(type));
    frame.insert(name, Imf::Slice(type, base, size, size * static_cast<std::size_t>(w)));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(h);
}

TEST(ImageDecode, LuminanceExrIsGreyAndWithoutAlphaCovered) {
  const phongdiff::test::TempDir dir;
  writeExr(dir.file("y.exr"), {"Y"}, Imf::HALF, 0.25f);
  const core::Image y = readImage(dir.file("y.exr"));
  EXPECT_EQ(std::vector<float>(y.rgba.begin(), y.rgba.begin() + 4),
            (std::vector<float>{0.25f, 0.25f, 0.25f, 1}));
  writeExr(dir.file("ya.exr"), {"Y", "A"}, Imf::FLOAT, 0.5f);
  const core::Image ya = readImage(dir.file("ya.exr"));
  EXPECT_EQ(std::vector<float>(ya.rgba.begin(), ya.rgba.begin() + 4),
            (std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f}));
}

TEST(ImageDecode, HalfRgbExrIsReadAsIs) {
  const phongdiff::test::TempDir dir;
  writeExr(dir.file("rgb.exr"), {"R", "G", "B"}, Imf::HALF, 0.375f);
  const core::Image image = readImage(dir.file("rgb.exr"));
  EXPECT_EQ(std::vector<float>(image.rgba.begin(), image.rgba.begin() + 4),
            (std::vector<float>{0.375f, 0.375f, 0.375f, 1}));
}

TEST(ImageDecode, ExrWithUintOrOtherChannelsIsRefusedNamingThem) {
  const phongdiff::test::TempDir dir;
  const std::string uint = dir.file("uint.exr");
  writeExr(uint, {"R", "G", "B"}, Imf::UINT, 7);
  EXPECT_EQ(readFault(uint).error,
            uint + ": channel B: is 32-bit unsigned integer (UINT); expected HALF or FLOAT");
  const std::string rg = dir.file("rg.exr");
  writeExr(rg, {"R", "G"}, Imf::FLOAT, 1);
  EXPECT_EQ(readFault(rg).error, rg + ": channels: found G, R; expected R, G, B [, A] or Y [, A], "
                                      "and optionally phongdiff.triangle");
  const std::string extra = dir.file("extra.exr");
  writeExr(extra, {"R", "G", "B", "Z"}, Imf::FLOAT, 1);
  EXPECT_EQ(readFault(extra).error,
            extra +
                ": channels: found B, G, R, Z; expected R, G, B [, A] or Y [, A], and "
                "optionally phongdiff.triangle");
}

// One channel of an EXR written by OpenEXR itself: its name, type, sampling and one
// value per sample (row-major over the samples), cast to the type.
struct ChannelSpec {
  std::string name;
  Imf::PixelType type;
  std::vector<double> values;
  int sampling = 1;
};

void writeExrChannels(const std::string& path, int w, int h,
                      const std::vector<ChannelSpec>& channels) {
  Imf::Header header(w, h);
  header.compression() = Imf::ZIP_COMPRESSION;
  Imf::FrameBuffer frame;
  std::vector<std::vector<char>> buffers;
  for (const ChannelSpec& ch : channels) {
    const std::size_t size = ch.type == Imf::HALF ? 2 : 4;
    std::vector<char>& buffer = buffers.emplace_back(ch.values.size() * size);
    for (std::size_t i = 0; i < ch.values.size(); ++i) {
      char* at = buffer.data() + i * size;
      if (ch.type == Imf::UINT) {
        const auto v = static_cast<std::uint32_t>(ch.values[i]);
        std::memcpy(at, &v, size);
      } else if (ch.type == Imf::HALF) {
        const half v(static_cast<float>(ch.values[i]));
        std::memcpy(at, &v, size);
      } else {
        const auto v = static_cast<float>(ch.values[i]);
        std::memcpy(at, &v, size);
      }
    }
    const std::size_t rowSamples = static_cast<std::size_t>(w / ch.sampling);
    header.channels().insert(ch.name, Imf::Channel(ch.type, ch.sampling, ch.sampling));
    frame.insert(ch.name, Imf::Slice(ch.type, buffer.data(), size, size * rowSamples, ch.sampling,
                                     ch.sampling));
  }
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(h);
}

std::vector<ChannelSpec> rgb(float value, std::size_t pixels) {
  const std::vector<double> v(pixels, value);
  return {{"R", Imf::FLOAT, v}, {"G", Imf::FLOAT, v}, {"B", Imf::FLOAT, v}};
}

TEST(ImageDecode, ExrTriangleChannelHoldsIdPlusOneWithZeroForNone) {
  // Written by OpenEXR, not by us: the encoding is the file's, docs/metrics.md "Input".
  const phongdiff::test::TempDir dir;
  std::vector<ChannelSpec> channels = rgb(0.5f, 4);
  channels.push_back({"phongdiff.triangle", Imf::UINT, {0, 1, 1000, 2147483648.0}});
  writeExrChannels(dir.file("ids.exr"), 2, 2, channels);
  const core::Image image = readImage(dir.file("ids.exr"));
  EXPECT_EQ(image.primitive, (std::vector<std::int32_t>{-1, 0, 999, 2147483647}));
  EXPECT_EQ(image.pixel(1, 1)[0], 0.5f);
  EXPECT_EQ(image.pixel(1, 1)[3], 1.0f);
}

TEST(ImageDecode, LuminanceExrWithTriangleChannelKeepsItsIds) {
  const phongdiff::test::TempDir dir;
  writeExrChannels(dir.file("y.exr"), 2, 1,
                   {{"Y", Imf::HALF, {0.25, 0.75}},
                    {"A", Imf::HALF, {1, 0}},
                    {"phongdiff.triangle", Imf::UINT, {8, 0}}});
  const core::Image image = readImage(dir.file("y.exr"));
  EXPECT_EQ(image.primitive, (std::vector<std::int32_t>{7, -1}));
  EXPECT_EQ(image.pixel(1, 0)[2], 0.75f);
}

TEST(ImageDecode, ExrWrittenByUsHoldsIdsAsUintIdPlusOne) {
  const phongdiff::test::TempDir dir;
  core::Image image = test::filled(3, 1, 0.1f, 0.2f, 0.3f);
  image.primitive = {-1, 0, 41};
  writeImage(dir.file("ours.exr"), image);
  Imf::InputFile file(dir.file("ours.exr").c_str());
  const Imf::Channel* ch = file.header().channels().findChannel("phongdiff.triangle");
  ASSERT_NE(ch, nullptr);
  EXPECT_EQ(ch->type, Imf::UINT);
  std::vector<std::uint32_t> values(3);
  Imf::FrameBuffer frame;
  frame.insert("phongdiff.triangle", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(values.data()),
                                                sizeof(std::uint32_t), 3 * sizeof(std::uint32_t)));
  file.setFrameBuffer(frame);
  file.readPixels(0, 0);
  EXPECT_EQ(values, (std::vector<std::uint32_t>{0, 1, 42}));
}

TEST(ImageDecode, ExrTriangleChannelNotUintIsRefused) {
  const phongdiff::test::TempDir dir;
  for (const Imf::PixelType type : {Imf::HALF, Imf::FLOAT}) {
    std::vector<ChannelSpec> channels = rgb(0.5f, 2);
    channels.push_back({"phongdiff.triangle", type, {1, 2}});
    const std::string path = dir.file(type == Imf::HALF ? "half.exr" : "float.exr");
    writeExrChannels(path, 2, 1, channels);
    const Outcome o = readFault(path);
    EXPECT_EQ(o.error, path + ": channel phongdiff.triangle: is " +
                           (type == Imf::HALF ? "HALF" : "FLOAT") +
                           "; expected UINT (triangle id + 1, 0 for none)");
    EXPECT_EQ(o.printed, "");
  }
}

TEST(ImageDecode, SubsampledExrTriangleChannelIsRefused) {
  const phongdiff::test::TempDir dir;
  std::vector<ChannelSpec> channels = rgb(0.5f, 4);
  channels.push_back({"phongdiff.triangle", Imf::UINT, {1}, 2});
  writeExrChannels(dir.file("sub.exr"), 2, 2, channels);
  EXPECT_EQ(readFault(dir.file("sub.exr")).error,
            dir.file("sub.exr") +
                ": channel phongdiff.triangle: is subsampled; expected one sample per pixel");
}

TEST(ImageDecode, ExrTriangleIdBeyondInt32IsRefusedNamingThePixel) {
  const phongdiff::test::TempDir dir;
  std::vector<ChannelSpec> channels = rgb(0.5f, 4);
  channels.push_back({"phongdiff.triangle", Imf::UINT, {1, 2, 2147483649.0, 4294967295.0}});
  writeExrChannels(dir.file("big.exr"), 2, 2, channels);
  const Outcome o = readFault(dir.file("big.exr"));
  EXPECT_EQ(o.error, dir.file("big.exr") +
                         ": channel phongdiff.triangle: pixel (0, 1) holds 2147483649; expected a "
                         "triangle id + 1 of at most 2147483648 (0: no triangle)");
  EXPECT_EQ(o.printed, "");
}

TEST(ImageDecode, ExrWithAnotherUintChannelBesideTheIdsIsStillRefused) {
  const phongdiff::test::TempDir dir;
  std::vector<ChannelSpec> channels = rgb(0.5f, 2);
  channels.push_back({"phongdiff.triangle", Imf::UINT, {1, 2}});
  channels.push_back({"id", Imf::UINT, {1, 2}});
  writeExrChannels(dir.file("two.exr"), 2, 1, channels);
  EXPECT_EQ(readFault(dir.file("two.exr")).error,
            dir.file("two.exr") +
                ": channels: found B, G, R, id, phongdiff.triangle; expected R, G, B [, A] or Y "
                "[, A], and optionally phongdiff.triangle");
  const std::string uint = dir.file("uint.exr");
  writeExrChannels(uint, 2, 1,
                   {{"R", Imf::UINT, {1, 1}},
                    {"G", Imf::FLOAT, {1, 1}},
                    {"B", Imf::FLOAT, {1, 1}},
                    {"phongdiff.triangle", Imf::UINT, {1, 2}}});
  EXPECT_EQ(readFault(uint).error,
            uint + ": channel R: is 32-bit unsigned integer (UINT); expected HALF or FLOAT");
}

TEST(ImageDecode, ExrIdsCountInTheMemoryBudget) {
  // The ids are 4 more decoded bytes a pixel than float RGBA.
  const phongdiff::test::TempDir dir;
  core::Image image = test::filled(1, 1, 1, 0, 0);
  image.primitive = {0};
  writeImage(dir.file("one.exr"), image);
  std::string bytes = fileBytes(dir.file("one.exr"));
  const std::string key("dataWindow\0box2i\0", 17);
  const std::size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::int32_t box[4] = {0, 0, 0, 999999999};
  bytes.replace(at + key.size() + 4, 16, reinterpret_cast<const char*>(box), 16);
  const std::string path = dir.write("lying.exr", bytes);
  const BudgetOfOneGiB budget;
  const std::string error = readFault(path).error;
  EXPECT_THAT(error, StartsWith(path + ": needs "));
  EXPECT_THAT(error, HasSubstr(" for decoding 1x1000000000 pixels (20 bytes each, and OpenEXR's "
                               "buffers), above the memory limit"));
}

TEST(ImageDecode, ExrWithALyingDataWindowIsRefusedBeforeAllocating) {
  // A 1x1 file whose header claims 10^9 x 10^9 pixels.
  const phongdiff::test::TempDir dir;
  writeImage(dir.file("one.exr"), test::filled(1, 1, 1, 0, 0));
  std::string bytes = fileBytes(dir.file("one.exr"));
  const std::string key("dataWindow\0box2i\0", 17);
  const std::size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::int32_t box[4] = {0, 0, 999999999, 999999999};
  bytes.replace(at + key.size() + 4, 16, reinterpret_cast<const char*>(box), 16);
  const std::string path = dir.write("lying.exr", bytes);
  const BudgetOfOneGiB budget;
  const Outcome o = readFault(path);
  EXPECT_EQ(o.error, path +
                         ": needs 14 EiB for decoding 1000000000x1000000000 pixels (16 bytes "
                         "each, and OpenEXR's buffers), above the memory limit of 1.0 GiB");
  EXPECT_EQ(o.printed, "");
}

TEST(ImageDecode, ExrAttributeWhoseSizeDisagreesWithItsTypeIsRefused) {
  // Found by fuzzing: OpenEXR reads a v2f as 8 bytes whatever its size field says, so a
  // v2f declaring 24 made it read the rest as the next attribute and allocate 1.6 GB.
  const phongdiff::test::TempDir dir;
  writeImage(dir.file("one.exr"), test::filled(1, 1, 1, 0, 0));
  std::string bytes = fileBytes(dir.file("one.exr"));
  const std::string key("screenWindowCenter\0v2f\0", 23);
  const std::size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes[at + key.size()], 8);
  bytes[at + key.size()] = 24;
  const std::string path = dir.write("v2f.exr", bytes);
  const Outcome o = readFault(path);
  EXPECT_EQ(o.error, path + ": byte " + std::to_string(at + key.size() + 4) +
                         ": attribute 'screenWindowCenter' of type 'v2f' has size 24; expected 8");
  EXPECT_EQ(o.printed, "");
}

TEST(ImageDecode, ExrChannelListNotFillingItsSizeIsRefusedWhateverItsName) {
  // OpenEXR reads every chlist to its null name, so one under another name is checked too.
  const phongdiff::test::TempDir dir;
  const std::string header(
      "\x76\x2f\x31\x01\x02\0\0\0"
      "extra\0chlist\0\x03\0\0\0"
      "\0\0\0",
      28);
  const std::string path = dir.write("chlist.exr", header);
  EXPECT_THAT(readFault(path).error, HasSubstr("expected the channel list to fill its attribute"));
}

TEST(ImageDecode, ExrNamesInMessagesCannotBreakTheLine) {
  // Found by ImageMutation: an attribute name with a newline went into the message as is.
  const phongdiff::test::TempDir dir;
  const std::string header("\x76\x2f\x31\x01\x02\0\0\0a\nb\0int\0\xe8\x03\0\0", 20);
  const std::string path = dir.write("name.exr", header);
  EXPECT_EQ(readFault(path).error,
            path + ": byte 20: expected attribute 'a\\x0ab' of 1000 bytes, file ends after 0");
}

TEST(ImageDecode, UncompressedExrWhoseChunksDoNotFillTheDataWindowIsRefused) {
  // Found by ImageMutation: the data window widened from 7 to 12807 columns in the header
  // made OpenEXR 3.1 read past the 84-byte lines (SIGSEGV).
  const phongdiff::test::TempDir dir;
  writeExr(dir.file("flat.exr"), {"R", "G", "B"}, Imf::FLOAT, 0.5f, 7, 2, Imf::NO_COMPRESSION);
  EXPECT_EQ(readImage(dir.file("flat.exr")).pixel(6, 1)[2], 0.5f);
  std::string bytes = fileBytes(dir.file("flat.exr"));
  const std::string key("dataWindow\0box2i\0", 17);
  const std::size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::int32_t box[4] = {0, 0, 12806, 1};
  bytes.replace(at + key.size() + 4, 16, reinterpret_cast<const char*>(box), 16);
  const std::string path = dir.write("wide.exr", bytes);
  const Outcome o = readFault(path);
  EXPECT_THAT(o.error, HasSubstr(": uncompressed chunk 0 declares 84 bytes; expected 153684 for "
                                 "a line of the data window"));
  EXPECT_THAT(o.error, StartsWith(path + ": byte "));
  EXPECT_EQ(o.printed, "");
}

TEST(ImageDecode, ExrBuffersCountInTheMemoryBudget) {
  // Found by ImageMutation: a PIZ file 786439 pixels wide and 5 high, 63 MB of pixels, was
  // let through a 256 MiB budget while OpenEXR's line buffers (a chunk of 32 lines even
  // for 5, 2 per thread, 3 copies) take over twenty times as much.
  const phongdiff::test::TempDir dir;
  writeExr(dir.file("wide.exr"), {"R", "G", "B", "A"}, Imf::FLOAT, 0.5f, 786439, 5,
           Imf::PIZ_COMPRESSION);
  core::MemoryBudget::setLimit(std::uint64_t(256) << 20);
  const Outcome o = readFault(dir.file("wide.exr"));
  core::MemoryBudget::setLimit(0);
  EXPECT_THAT(o.error, StartsWith(dir.file("wide.exr") + ": needs "));
  EXPECT_THAT(o.error, HasSubstr(" for decoding 786439x5 pixels (16 bytes each, and OpenEXR's "
                                 "buffers), above the memory limit of 256 MiB"));
  EXPECT_EQ(o.printed, "");
}

TEST(ImageDecode, TruncatedExrPrintsNothingButOurError) {
  const phongdiff::test::TempDir dir;
  writeImage(dir.file("full.exr"), test::filled(64, 64, 0.1f, 0.2f, 0.3f));
  const std::string bytes = fileBytes(dir.file("full.exr"));
  const std::string path = dir.write("cut.exr", bytes.substr(0, bytes.size() / 2));
  const Outcome o = readFault(path);
  EXPECT_THAT(o.error, StartsWith(path + ": byte "));
  EXPECT_THAT(o.error, HasSubstr(" bytes, file ends after "));
  EXPECT_EQ(o.printed, "");
  const std::string header = dir.write("header.exr", bytes.substr(0, 40));
  EXPECT_THAT(readFault(header).error, StartsWith(header + ": byte "));
}

TEST(ImageDecode, ExrWrittenByUsIsFloatRgbaAsOpenCvReadsIt) {
  // The same channels as when OpenCV wrote our EXRs, so old and new files compare alike;
  // the id channel is one other readers pass over.
  ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 1);
  const phongdiff::test::TempDir dir;
  core::Image image = test::filled(1, 1, 0.25f, 0.5f, 2.0f, 0.0f);
  writeImage(dir.file("ours.exr"), image);
  image.primitive = {-1};
  writeImage(dir.file("ids.exr"), image);
  for (const char* name : {"ours.exr", "ids.exr"}) {
    const cv::Mat m = cv::imread(dir.file(name), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(m.type(), CV_32FC4) << name;
    EXPECT_EQ(m.at<cv::Vec4f>(0, 0), cv::Vec4f(2.0f, 0.5f, 0.25f, 0.0f)) << name;  // BGRA
  }
}

TEST(ImageDecode, SymlinkLoopIsReportedWithItsErrno) {
  // Was "cannot open file".
  const phongdiff::test::TempDir dir;
  std::filesystem::create_symlink(dir.file("b.png"), dir.file("a.png"));
  std::filesystem::create_symlink(dir.file("a.png"), dir.file("b.png"));
  EXPECT_EQ(readFault(dir.file("a.png")).error,
            dir.file("a.png") + ": cannot read: Too many levels of symbolic links");
}

}  // namespace
}  // namespace phongdiff::compare
