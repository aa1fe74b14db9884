#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::test {
namespace {

using ::testing::HasSubstr;

const char* const kQuadObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 0.3 0\nv 0 1 0\nf 1 2 3 4 5\n";

TEST(CliModelFile, CheckTakesAModelFileAndWritesTheTermsGrid) {
  const TempDir dir;
  const std::string obj = dir.write("dart.OBJ", kQuadObj);
  const std::string out = dir.file("out");
  const CliResult r =
      runPhongdiff("check '" + obj + "' --view front --size 64x48 --terms-grid --out '" + out +
                   "' --scene-out '" + dir.file("kept.json") + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("phongdiff check: dart, phong shading, 64x48"));
  EXPECT_THAT(r.out, HasSubstr("  model: 1 polygon triangulated\n"));
  const nlohmann::json terms = nlohmann::json::parse(slurp(dir / "out/terms.json"));
  ASSERT_EQ(terms["cells"].size(), 8u);
  for (const auto& cell : terms["cells"]) {
    EXPECT_EQ(cell["coverage_mismatch"], 0);
    EXPECT_EQ(cell["visibility_mismatch"], 0);
  }
  EXPECT_FALSE(slurp(dir / "out/terms.png").empty());
  const nlohmann::json metrics = nlohmann::json::parse(slurp(dir / "out/metrics.json"));
  EXPECT_EQ(metrics["scene"]["imported"]["polygons_triangulated"], 1);
  // The kept scene renders the same picture.
  const CliResult again =
      runPhongdiff("check '" + dir.file("kept.json") + "' --out '" + dir.file("again") + "'");
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(slurp(dir / "again/software.png"), slurp(dir / "out/software.png"));
}

TEST(CliModelFile, TermsGridAboveTheMemoryLimitIsRefusedBeforeAnythingIsWritten) {
  // At 1024 x 1024 the check itself fits in 400 MiB, its terms figure does not.
  const TempDir dir;
  const std::string obj = dir.write("dart.obj", kQuadObj);
  const std::string out = dir.file("out");
  const CliResult plain = runPhongdiff(
      "check '" + obj + "' --size 1024x1024 --max-memory 400M --out '" + dir.file("plain") + "'");
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  const CliResult r = runPhongdiff(
      "check '" + obj + "' --size 1024x1024 --max-memory 400M --terms-grid --out '" + out + "'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.err, HasSubstr("for the terms figure of a 1024x1024 scene"));
  EXPECT_THAT(r.err, HasSubstr("above the memory limit of 400 MiB (--max-memory)"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliModelFile, BadModelIsOneLineExitTwoAndNothingWritten) {
  const TempDir dir;
  const std::string obj = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  const CliResult r = runPhongdiff("check '" + obj + "' --out '" + dir.file("out") + "'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(obj + ": line 3"));
  EXPECT_EQ(slurp(dir / "out/metrics.json"), "");
}

TEST(CliModelFile, SceneOutNeedsAModelFileAndViewAName) {
  const TempDir dir;
  const std::string obj = dir.write("m.obj", kQuadObj);
  const CliResult view =
      runPhongdiff("render '" + obj + "' --view sideways -o '" + dir.file("m.png") + "'");
  EXPECT_EQ(view.exitCode, 2);
  EXPECT_THAT(view.err,
              HasSubstr("--view: expected front, back, left, right, top, bottom, iso or auto"));
  const CliResult out = runPhongdiff("render --scene-out '" + dir.file("s.json") + "' -o '" +
                                     dir.file("m.png") + "'");
  EXPECT_EQ(out.exitCode, 2);
  EXPECT_THAT(out.err, HasSubstr("--scene-out: expected a model file"));
}

}  // namespace
}  // namespace phongdiff::test
