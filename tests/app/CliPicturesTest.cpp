// compare --out and the picture options (docs/pictures.md, docs/cli.md) as a user runs them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "compare/TestImages.hpp"
#include "phongdiff/compare/Colormap.hpp"
#include "phongdiff/compare/ComparisonPictures.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ImageIO.hpp"

namespace phongdiff::test {
namespace {

using compare::test::grey;
using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

// 20x16 EXRs, grey 0.5; B lacks (3, 4) and is white there (error 0.5, a coverage
// mismatch and the all-pixel maximum), and differs in shading by 0.25 at (15, 12)
// (the largest error covered in both) and 0.125 at (2, 13).
struct Pair {
  TempDir dir;
  std::string a, b;
  Pair() {
    const core::Image ia = grey(20, 16, 0.5f);
    core::Image ib = ia;
    float* p = ib.pixel(3, 4);
    p[0] = p[1] = p[2] = 1.0f;
    p[3] = 0.0f;
    ib.pixel(15, 12)[1] = 0.75f;
    ib.pixel(2, 13)[2] = 0.375f;
    a = dir.file("left.exr");
    b = dir.file("right.exr");
    compare::writeImage(a, ia);
    compare::writeImage(b, ib);
  }
  std::string args(const std::string& more) const {
    return "compare '" + a + "' '" + b + "' " + more;
  }
};

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool whiteAt(const core::Image& im, int x, int y) {
  const float* p = im.pixel(x, y);
  return p[0] > 0.95f && p[1] > 0.95f && p[2] > 0.95f;
}

TEST(CliPictures, CompareOutWritesExactlyThePictureSet) {
  Pair p;
  const std::string out = p.dir.file("set");
  const CliResult r = runPhongdiff(p.args("--out '" + out + "'"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(entries(out),
            (std::vector<std::string>{".phongdiff-output", "a.png", "b.png", "comparison.json",
                                      "heatmap.png", "report.html", "signed.png", "summary.png"}));
  const auto j = nlohmann::json::parse(std::ifstream(out + "/comparison.json"));
  EXPECT_EQ(j.at("width").get<int>(), 20);
  EXPECT_EQ(j.at("coverage_mismatch").get<long>(), 1);
  EXPECT_DOUBLE_EQ(j.at("max_abs_error").get<double>(), 0.5);
  // The same JSON as --json: the figures with the verdict.
  EXPECT_EQ(j.at("verdict").at("outcome"), "PASS");
  // a.png is A in 8 bits: 0.5 -> 128.
  const core::Image a = compare::readImage(out + "/a.png");
  ASSERT_EQ(a.width, 20);
  EXPECT_FLOAT_EQ(a.pixel(0, 0)[0], 128.0f / 255.0f);
  const compare::HeatmapLayout l = compare::heatmapLayout(20, 16);
  const core::Image heat = compare::readImage(out + "/heatmap.png");
  EXPECT_EQ(heat.width, l.width);
  EXPECT_EQ(heat.height, l.height);
  const core::Image sign = compare::readImage(out + "/signed.png");
  EXPECT_EQ(sign.width, l.width);
  // An earlier set is replaced as a whole.
  EXPECT_EQ(runPhongdiff(p.args("--out '" + out + "' --scale linear")).exitCode, 0);
  EXPECT_EQ(entries(out).size(), 8u);
}

TEST(CliPictures, CropOutsideTheImageExitsTwoNamingItsSizeAndWritesNothing) {
  Pair p;
  const std::string out = p.dir.file("set"), heat = p.dir.file("h.png"),
                    json = p.dir.file("m.json");
  const CliResult r = runPhongdiff(p.args("--out '" + out + "' --heatmap '" + heat + "' --json '" +
                                          json + "' --crop 15,10,8,8 --zoom 4"));
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("20x16")) << r.err;
  EXPECT_THAT(r.err, HasSubstr("15,10,8,8")) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(heat));
  EXPECT_FALSE(fs::exists(json));
}

// Layout (docs/pictures.md): the map is W*K x H*K at the top left, the legend panel
// (190 wide) to its right, height max(H*K, 360); the strip puts A and B (W*K x H*K)
// before the heatmap, margins of 10, a 34-pixel caption band above.
TEST(CliPictures, ZoomedCropIsWTimesKByHTimesK) {
  Pair p;
  const std::string out = p.dir.file("set");
  const CliResult r = runPhongdiff(p.args("--out '" + out + "' --crop 12,9,6,5 --zoom 10"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* name : {"heatmap.png", "signed.png"}) {
    const core::Image im = compare::readImage(out + "/" + name);
    EXPECT_EQ(im.width, 60 + compare::kHeatmapPanelWidth) << name;
    EXPECT_EQ(im.height, compare::kHeatmapMinHeight) << name;
  }
  const core::Image strip = compare::readImage(out + "/summary.png");
  EXPECT_EQ(strip.width, 10 * 4 + 60 * 2 + 60 + compare::kHeatmapPanelWidth);
  EXPECT_EQ(strip.height, 34 + compare::kHeatmapMinHeight + 10);
  // The crop holds the worst pixel (15, 12): its ring is at (3, 3) of the crop.
  const core::Image heat = compare::readImage(out + "/heatmap.png");
  const int rad = compare::markRadius(10), cx = 3 * 10 + 5, cy = 3 * 10 + 5;
  EXPECT_TRUE(whiteAt(heat, cx + rad, cy) && whiteAt(heat, cx, cy - rad));
  // a.png and b.png stay whole.
  EXPECT_EQ(compare::readImage(out + "/a.png").width, 20);
}

TEST(CliPictures, MarkedWorstPixelIsTheShadingErrorNotTheCoverageMismatch) {
  Pair p;
  const std::string heat = p.dir.file("h.png");
  const CliResult r = runPhongdiff(p.args("--heatmap '" + heat + "'"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The headline leads with the largest error covered in both, (15, 12); the coverage
  // pixel's larger error is only in the all-pixel line ...
  EXPECT_THAT(r.out, HasSubstr("covered in both): max 0.25 at (15, 12)")) << r.out;
  EXPECT_THAT(r.out, HasSubstr("all pixels (320 px): max 0.5 at (3, 4)")) << r.out;
  // ... and the ring marks the headline's pixel.
  const core::Image im = compare::readImage(heat);
  const compare::HeatmapLayout l = compare::heatmapLayout(20, 16);
  const int rad = compare::markRadius(l.zoom);
  const auto ringed = [&](int x, int y) {
    const int cx = x * l.zoom + l.zoom / 2, cy = y * l.zoom + l.zoom / 2;
    return whiteAt(im, cx + rad, cy) && whiteAt(im, cx - rad, cy) && whiteAt(im, cx, cy + rad) &&
           whiteAt(im, cx, cy - rad);
  };
  EXPECT_TRUE(ringed(15, 12));
  EXPECT_TRUE(ringed(2, 13));
  EXPECT_FALSE(ringed(3, 4));
}

TEST(CliPictures, ColormapOptionChoosesTheColours) {
  Pair p;
  const std::string heat = p.dir.file("h.png");
  ASSERT_EQ(runPhongdiff(p.args("--heatmap '" + heat + "' --colormap viridis")).exitCode, 0);
  const core::Image im = compare::readImage(heat);
  const compare::HeatmapLayout l = compare::heatmapLayout(20, 16);
  const float* px = im.pixel(15 * l.zoom + l.zoom / 2, 12 * l.zoom + l.zoom / 2);
  const compare::Rgb8 top = compare::colormapTable(compare::Colormap::Viridis)[255];
  EXPECT_FLOAT_EQ(px[0], top.r / 255.0f);
  EXPECT_FLOAT_EQ(px[1], top.g / 255.0f);
  EXPECT_FLOAT_EQ(px[2], top.b / 255.0f);
}

TEST(CliPictures, BadPictureOptionsExitTwoWithOneLine) {
  Pair p;
  const std::string out = p.dir.file("set");
  for (const char* bad : {"--colormap jet", "--scale cubic", "--zoom 0", "--zoom 65",
                          "--crop 1,2,3", "--crop 1,2,3,0", "--crop a,b,c,d", "--crop 1,2,3,4,5"}) {
    const CliResult r = runPhongdiff(p.args("--out '" + out + "' " + bad));
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_EQ(r.errLines(), 1) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

TEST(CliPictures, CheckRefusesACropOutsideTheSceneImageBeforeRendering) {
  TempDir dir;
  const std::string out = dir.file("check");
  const CliResult r = runPhongdiff("check --size 64x48 --crop 60,0,10,10 --out '" + out + "'");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("64x48")) << r.err;
  EXPECT_THAT(r.out, Not(HasSubstr("PSNR"))) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace phongdiff::test
