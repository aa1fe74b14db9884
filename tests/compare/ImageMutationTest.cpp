// Mutation fuzzing of the image readers: PNGs of several colour types and bit depths and
// EXRs of several compressions, scan-line and tiled, with bytes flipped, cut, duplicated
// and set to extremes. Each outcome must be an image or one InputError with nothing on
// stderr: never a crash, another exception, a hang or a runaway allocation.
// PHONGDIFF_FUZZ_ITERATIONS runs more.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfTiledOutputFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

int iterations() {
  const char* text = std::getenv("PHONGDIFF_FUZZ_ITERATIONS");
  return text != nullptr ? std::max(1, std::atoi(text)) : 200;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::string exrFile(const std::string& path, Imf::Compression compression, bool tiled) {
  const int w = 7;
  const int h = 5;
  std::vector<float> rgba(static_cast<std::size_t>(w * h * 4));
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<float>(i % 17) / 16.0f;
  Imf::Header header(w, h);
  header.compression() = compression;
  if (tiled) header.setTileDescription(Imf::TileDescription(4, 4));
  Imf::FrameBuffer frame;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rgba.data() + c), 16,
                                      16 * static_cast<std::size_t>(w)));
  }
  if (tiled) {
    Imf::TiledOutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
  } else {
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(h);
  }
  return fileBytes(path);
}

std::vector<std::string> seeds(const phongdiff::test::TempDir& dir) {
  std::vector<std::string> out;
  const int types[] = {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4};
  for (int type : types) {
    cv::Mat m(6, 5, type);
    cv::randu(m, 0, 65535);
    const std::string path = dir.file("seed.png");
    EXPECT_TRUE(cv::imwrite(path, m));
    out.push_back(fileBytes(path));
  }
  for (Imf::Compression c : {Imf::NO_COMPRESSION, Imf::ZIP_COMPRESSION, Imf::PIZ_COMPRESSION,
                             Imf::RLE_COMPRESSION, Imf::B44_COMPRESSION})
    out.push_back(exrFile(dir.file("seed.exr"), c, false));
  out.push_back(exrFile(dir.file("seed.exr"), Imf::ZIP_COMPRESSION, true));
  return out;
}

std::string mutate(std::string s, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n)(rng); };
  const int edits = 1 + static_cast<int>(pick(3));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = pick(s.size() - 1);
    switch (pick(5)) {
      case 0:
        s[at] = static_cast<char>(s[at] ^ (1 << pick(7)));
        break;
      case 1:
        s.resize(std::max<std::size_t>(at, 8));  // keep the signature: reach the decoders
        break;
      case 2:
        if (at + 4 <= s.size()) {
          static const std::uint32_t kExtremes[] = {0xffffffffu, 0x7fffffffu, 0x80000000u,
                                                    0x00010000u, 1000000000u, 0u};
          const std::uint32_t v = kExtremes[pick(5)];
          s.replace(at, 4, reinterpret_cast<const char*>(&v), 4);
        }
        break;
      case 3:
        s.insert(at, s.substr(pick(s.size() - 1), pick(64)));
        break;
      default:
        s[at] = static_cast<char>(pick(255));
        break;
    }
  }
  return s;
}

TEST(ImageMutation, EveryMutatedFileGivesAnImageOrOneQuietInputError) {
  const phongdiff::test::TempDir dir;
  // A run may decode what fits in 256 MiB; a header asking for more is refused up front.
  core::MemoryBudget::setLimit(std::uint64_t(256) << 20);
  std::mt19937 rng(20261215);
  int refused = 0;
  int read = 0;
  const std::vector<std::string> all = seeds(dir);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::string path = dir.file(k < 6 ? "m.png" : "m.exr");
    dir.write(k < 6 ? "m.png" : "m.exr", all[k]);
    ASSERT_NO_THROW(readImage(path)) << "seed " << k << " must be valid before mutation";
    for (int i = 0; i < iterations(); ++i) {
      const std::string bytes = mutate(all[k], rng);
      dir.write(k < 6 ? "m.png" : "m.exr", bytes);
      // On a failure, the input to reproduce it with.
      SCOPED_TRACE("seed " + std::to_string(k) + " mutation " + std::to_string(i) + ": " +
                   ::testing::PrintToString(bytes));
      ::testing::internal::CaptureStderr();
      try {
        const core::Image image = readImage(path);
        ASSERT_EQ(image.rgba.size(), static_cast<std::size_t>(image.width) * image.height * 4);
        ++read;
      } catch (const core::InputError& e) {
        const std::string what = e.what();
        ASSERT_EQ(what.rfind(path + ": ", 0), 0u) << what;
        ASSERT_THAT(what, Not(HasSubstr("\n"))) << what;
        // A library's bad_alloc becomes an error too: a runaway allocation all the same.
        ASSERT_THAT(what, Not(HasSubstr("bad_alloc"))) << what;
        ++refused;
      }
      const std::string printed = ::testing::internal::GetCapturedStderr();
      ASSERT_EQ(printed, "") << "seed " << k << " mutation " << i;
    }
  }
  core::MemoryBudget::setLimit(0);
  EXPECT_GT(refused, 0);
  EXPECT_GT(read, 0);
}

}  // namespace
}  // namespace phongdiff::compare
