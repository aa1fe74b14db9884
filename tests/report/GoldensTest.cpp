// Goldens: where a case's golden lives, what its metadata records, and that a write
// leaves the EXR and the metadata complete.
#include <gtest/gtest.h>

#include <filesystem>

#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/report/Goldens.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {

using test::TempDir;

SuiteCase caseIn(const TempDir& dir) {
  SuiteCase c;
  c.name = "ball";
  c.renderer = scene::RendererKind::Gl;
  c.scene = dir.write("scene.json", "{\"a\": 1}");
  c.golden = (dir.path() / "goldens" / (c.goldenKey() + ".exr")).string();
  c.options.shading = scene::Shading::Gouraud;
  c.size = std::make_pair(8, 6);
  return c;
}

TEST(GoldensTest, MetadataSitsBesideTheGoldenAndRecordsWhatMadeIt) {
  TempDir dir;
  const SuiteCase c = caseIn(dir);
  EXPECT_EQ(Goldens::metadataPath(c), (dir.path() / "goldens" / "ball.gl.json").string());
  const nlohmann::json m = Goldens::metadata(c, "llvmpipe (LLVM 15)", "0.1.0");
  EXPECT_EQ(m["key"], "ball.gl");
  EXPECT_EQ(m["renderer"], "gl");
  EXPECT_EQ(m["description"], "llvmpipe (LLVM 15)");
  EXPECT_EQ(m["options"]["shader"], "gouraud");
  EXPECT_EQ(m["size"], "8x6");
  EXPECT_EQ(m["phongdiff_version"], "0.1.0");
  EXPECT_EQ(m["scene_fnv1a64"], Goldens::fileHash(c.scene));
}

TEST(GoldensTest, WriteCreatesTheDirectoryAndBothFiles) {
  TempDir dir;
  const SuiteCase c = caseIn(dir);
  EXPECT_FALSE(Goldens::exists(c));
  core::Image im(8, 6);
  im.pixel(3, 2)[0] = 0.5f;
  Goldens::write(c, im, Goldens::metadata(c, "d", "v"));
  ASSERT_TRUE(Goldens::exists(c));
  EXPECT_EQ(compare::readImage(c.golden).rgba, im.rgba);
  const auto m = Goldens::readMetadata(c);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ((*m)["description"], "d");
}

TEST(GoldensTest, FileHashFollowsTheBytes) {
  TempDir dir;
  const std::string a = dir.write("a", "scene one");
  const std::string b = dir.write("b", "scene two");
  const std::string a2 = dir.write("a2", "scene one");
  EXPECT_EQ(Goldens::fileHash(a), Goldens::fileHash(a2));
  EXPECT_NE(Goldens::fileHash(a), Goldens::fileHash(b));
  EXPECT_EQ(Goldens::fileHash(a).size(), 16u);
  // FNV-1a 64 of the empty input is its offset basis.
  EXPECT_EQ(Goldens::fileHash(dir.write("empty", "")), "cbf29ce484222325");
}

}  // namespace
}  // namespace phongdiff::report
