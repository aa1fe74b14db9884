#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/StructuralSimilarity.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "TestImages.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/core/InputError.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

using test::filled;

const std::string kDataDir = std::string(PHONGDIFF_SOURCE_DIR) + "/tests/compare/data/ssim";

// The .bin format of tests/compare/ssim_reference.py: "SSIMRGB1", width and height as
// little-endian uint32, then width x height x 3 little-endian float32. Alpha is set to 1.
core::Image readBin(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  char magic[8];
  std::uint32_t size[2];
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(size), sizeof size);  // the test hosts are little-endian
  if (!in || std::memcmp(magic, "SSIMRGB1", 8) != 0)
    throw std::runtime_error("not an SSIMRGB1 file: " + path);
  core::Image image(static_cast<int>(size[0]), static_cast<int>(size[1]));
  std::vector<float> rgb(static_cast<std::size_t>(size[0]) * size[1] * 3);
  in.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size() * 4));
  if (!in) throw std::runtime_error("truncated: " + path);
  for (std::size_t p = 0; p < rgb.size() / 3; ++p) {
    for (int c = 0; c < 3; ++c) image.rgba[p * 4 + c] = rgb[p * 3 + c];
    image.rgba[p * 4 + 3] = 1.0f;
  }
  return image;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return nlohmann::json::parse(in);
}

// Compares every pair of a reference.json with ours; returns the largest difference.
double checkAgainstReference(const std::string& dir) {
  const nlohmann::json reference = readJson(dir + "/reference.json");
  EXPECT_FALSE(reference["pairs"].empty());
  double max_diff = 0.0;
  for (const nlohmann::json& pair : reference["pairs"]) {
    const std::string name = pair["name"];
    const core::Image a = readBin(dir + "/" + pair["a"].get<std::string>());
    const core::Image b = readBin(dir + "/" + pair["b"].get<std::string>());
    EXPECT_EQ(a.width, pair["width"].get<int>()) << name;
    EXPECT_EQ(a.height, pair["height"].get<int>()) << name;
    const SsimResult ours = structuralSimilarityDetailed(a, b, {.map = true});
    const double expected = pair["ssim"];
    const double diff = std::fabs(ours.ssim - expected);
    max_diff = std::max(max_diff, diff);
    std::printf("  %-24s ours %.12f  scikit-image %.12f  diff %.2e\n", name.c_str(), ours.ssim,
                expected, diff);
    EXPECT_LE(diff, 1e-4) << name;
    for (int c = 0; c < 3; ++c) {
      const double channel = pair["per_channel"][static_cast<std::size_t>(c)];
      const double d = std::fabs(ours.perChannel[static_cast<std::size_t>(c)] - channel);
      max_diff = std::max(max_diff, d);
      EXPECT_LE(d, 1e-4) << name << " channel " << c;
    }
    if (pair.contains("map")) {
      // The map is float: 1e-6 is a few of its rounding steps.
      const nlohmann::json& map = pair["map"];
      EXPECT_EQ(map.size(), ours.map.size()) << name;
      double max_map_diff = 0.0;
      for (std::size_t i = 0; i < std::min(map.size(), ours.map.size()); ++i)
        max_map_diff = std::max(max_map_diff, std::fabs(ours.map[i] - map[i].get<double>()));
      std::printf("  %-24s map of %zu pixels: max diff %.2e\n", name.c_str(), map.size(),
                  max_map_diff);
      EXPECT_LE(max_map_diff, 1e-6) << name;
    }
  }
  return max_diff;
}

core::Image noise(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  core::Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = (i % 4 == 3) ? 1.0f : u(rng);
  return image;
}

// b = 0.6 a + 0.4 noise: correlated with a, so SSIM is well inside (0, 1).
core::Image mixedWithNoise(const core::Image& a, std::uint32_t seed) {
  core::Image b = noise(a.width, a.height, seed);
  for (std::size_t i = 0; i < b.rgba.size(); ++i)
    if (i % 4 != 3) b.rgba[i] = 0.6f * a.rgba[i] + 0.4f * b.rgba[i];
  return b;
}

TEST(StructuralSimilarity, AgreesWithScikitImageOnReferencePairs) {
  const double max_diff = checkAgainstReference(kDataDir);
  std::printf("max |ours - scikit-image| over pairs and channels: %.3e\n", max_diff);
}

TEST(StructuralSimilarity, AgreesWithScikitImageLiveOnAFreshPair) {
  if (std::system("/usr/bin/python3 -c 'import skimage' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "scikit-image is not installed for /usr/bin/python3";
  phongdiff::test::TempDir dir;
  const auto seed = static_cast<unsigned long>(
      std::chrono::system_clock::now().time_since_epoch().count() % 1000000007);
  const std::string command = "/usr/bin/python3 " + std::string(PHONGDIFF_SOURCE_DIR) +
                              "/tests/compare/ssim_reference.py --live " + dir.path().string() +
                              " " + std::to_string(seed);
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::printf("seed %lu\n", seed);
  const double max_diff = checkAgainstReference(dir.path().string());
  std::printf("max |ours - scikit-image|: %.3e\n", max_diff);
}

TEST(StructuralSimilarity, IdenticalImagesGiveExactlyOne) {
  const core::Image a = noise(40, 30, 1);
  const SsimResult r = structuralSimilarityDetailed(a, a, {.map = true});
  EXPECT_EQ(r.ssim, 1.0);
  for (double c : r.perChannel) EXPECT_EQ(c, 1.0);
  for (float s : r.map) ASSERT_FLOAT_EQ(s, 1.0f);
}

TEST(StructuralSimilarity, IsSymmetric) {
  const core::Image a = noise(33, 21, 2);
  const core::Image b = mixedWithNoise(a, 3);
  const double ab = structuralSimilarity(a, b);
  EXPECT_GT(ab, 0.1);
  EXPECT_LT(ab, 0.99);
  EXPECT_EQ(ab, structuralSimilarity(b, a));
}

TEST(StructuralSimilarity, ConstantImagesFollowTheZeroVarianceFormula) {
  // Zero variance everywhere: the contrast-structure factor is C2 / C2 = 1 and what is left
  // is the luminance factor (2 ma mb + C1) / (ma^2 + mb^2 + C1) per channel.
  const float va[3] = {0.2f, 0.5f, 0.9f};
  const float vb[3] = {0.6f, 0.1f, 0.9f};
  const core::Image a = filled(23, 17, va[0], va[1], va[2]);
  const core::Image b = filled(23, 17, vb[0], vb[1], vb[2]);
  const SsimResult r = structuralSimilarityDetailed(a, b);
  const double c1 = 0.01 * 0.01;
  double mean = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double ma = va[c], mb = vb[c];
    const double expected = (2 * ma * mb + c1) / (ma * ma + mb * mb + c1);
    EXPECT_NEAR(r.perChannel[static_cast<std::size_t>(c)], expected, 1e-12) << c;
    mean += expected / 3.0;
  }
  // By hand: R 0.2401 / 0.4001, G 0.1001 / 0.2601, B 1.
  EXPECT_NEAR(r.perChannel[0], 0.2401 / 0.4001, 1e-7);
  EXPECT_NEAR(r.perChannel[1], 0.1001 / 0.2601, 1e-7);
  EXPECT_NEAR(r.perChannel[2], 1.0, 1e-12);
  EXPECT_NEAR(r.ssim, mean, 1e-12);
}

TEST(StructuralSimilarity, AlphaIsIgnored) {
  const core::Image a = noise(20, 20, 4);
  const core::Image b = mixedWithNoise(a, 5);
  core::Image uncovered = b;
  for (std::size_t i = 3; i < uncovered.rgba.size(); i += 4) uncovered.rgba[i] = 0.0f;
  EXPECT_EQ(structuralSimilarity(a, b), structuralSimilarity(a, uncovered));
}

TEST(StructuralSimilarity, ResultAndMapDoNotDependOnThreadCount) {
  const core::Image a = noise(97, 131, 6);
  const core::Image b = mixedWithNoise(a, 7);
  const SsimResult one = structuralSimilarityDetailed(a, b, {.threads = 1, .map = true});
  for (int threads : {2, 3, 4}) {
    const SsimResult r = structuralSimilarityDetailed(a, b, {.threads = threads, .map = true});
    EXPECT_EQ(r.ssim, one.ssim) << threads;
    EXPECT_EQ(r.perChannel, one.perChannel) << threads;
    EXPECT_EQ(r.map, one.map) << threads;
  }
}

TEST(StructuralSimilarity, MapAveragedOverTheCroppedInteriorIsTheSsim) {
  const int w = 30, h = 25;
  const core::Image a = noise(w, h, 8);
  const core::Image b = mixedWithNoise(a, 9);
  const SsimResult r = structuralSimilarityDetailed(a, b, {.map = true});
  ASSERT_EQ(r.map.size(), static_cast<std::size_t>(w) * h);
  double sum = 0.0;
  for (int y = 5; y < h - 5; ++y)
    for (int x = 5; x < w - 5; ++x) sum += r.map[static_cast<std::size_t>(y) * w + x];
  EXPECT_NEAR(sum / ((w - 10) * (h - 10)), r.ssim, 1e-6);
  EXPECT_TRUE(structuralSimilarityDetailed(a, b).map.empty());
}

TEST(StructuralSimilarity, RefusesImagesWithASideBelowEleven) {
  const core::Image small = filled(10, 40, 0.5f, 0.5f, 0.5f);
  try {
    structuralSimilarity(small, small);
    FAIL() << "no exception";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "SSIM needs images of at least 11x11 pixels (its Gaussian window), "
                 "got 10x40");
  }
  const core::Image flat = filled(40, 10, 0.5f, 0.5f, 0.5f);
  EXPECT_THROW(structuralSimilarity(flat, flat), core::InputError);
  const core::Image smallest = filled(11, 11, 0.5f, 0.5f, 0.5f);
  EXPECT_EQ(structuralSimilarity(smallest, smallest), 1.0);
}

TEST(StructuralSimilarity, SizeMismatchThrowsNamingBothSizes) {
  try {
    structuralSimilarity(filled(20, 20, 0, 0, 0), filled(20, 21, 0, 0, 0));
    FAIL() << "no exception";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "image sizes differ: 20x20 vs 20x21");
  }
}

TEST(StructuralSimilarity, NonFiniteValueMakesTheResultNaN) {
  const core::Image a = noise(20, 20, 10);
  core::Image b = a;
  b.pixel(10, 10)[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isnan(structuralSimilarity(a, b)));
}

TEST(StructuralSimilarity, MetricsCarryItAsTopLevelSsim) {
  const core::Image a = noise(24, 19, 13);
  const core::Image b = mixedWithNoise(a, 14);
  const Metrics m = compare(a, b).metrics;
  ASSERT_TRUE(m.ssim.has_value());
  EXPECT_EQ(*m.ssim, structuralSimilarity(a, b));
  EXPECT_EQ(m.toJson()["ssim"].get<double>(), *m.ssim);
}

TEST(StructuralSimilarity, MetricsHaveNullSsimBelowElevenOrWithNaN) {
  const core::Image small = filled(10, 30, 0.5f, 0.5f, 0.5f);
  const Metrics m = compare(small, small).metrics;
  EXPECT_FALSE(m.ssim.has_value());
  EXPECT_TRUE(m.toJson()["ssim"].is_null());
  const core::Image a = noise(20, 20, 15);
  core::Image b = a;
  b.pixel(3, 4)[2] = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(compare(a, b).metrics.toJson()["ssim"].is_null());
}

// Run by hand: compare_tests --gtest_also_run_disabled_tests --gtest_filter='*Speed*'
// Prints wall time and the process's CPU time (the machine may be shared: CPU time shows the
// cost, wall time the speed-up).
TEST(StructuralSimilarity, DISABLED_Speed4096) {
  const core::Image a = noise(4096, 4096, 11);
  const core::Image b = mixedWithNoise(a, 12);
  for (int threads : {1, 2}) {
    double best_wall = 1e30, best_cpu = 1e30, value = 0.0;
    for (int run = 0; run < 5; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      value = structuralSimilarity(a, b, {.threads = threads});
      const std::clock_t c1 = std::clock();
      const auto t1 = std::chrono::steady_clock::now();
      best_wall = std::min(best_wall, std::chrono::duration<double, std::milli>(t1 - t0).count());
      best_cpu = std::min(best_cpu, 1000.0 * static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
    }
    std::printf("4096x4096, %d thread(s): wall %.0f ms, cpu %.0f ms (best of 5), ssim %.17g\n",
                threads, best_wall, best_cpu, value);
    EXPECT_GT(value, 0.5);
  }
}

}  // namespace
}  // namespace phongdiff::compare
