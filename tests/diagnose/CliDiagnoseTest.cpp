// phongdiff diagnose as a user runs it: the printed ranking and headline, the JSON, the
// --out set, the exit codes.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/CliRun.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;

namespace fs = std::filesystem;

TEST(CliDiagnose, OwnRenderOfTheDefaultSceneIsCorrect) {
  TempDir dir;
  const std::string png = (dir.path() / "mine.png").string();
  ASSERT_EQ(runPhongdiff("render --size 96x72 -o '" + png + "'").exitCode, 0);
  const std::string json = (dir.path() / "d.json").string();
  const std::string out = (dir.path() / "diag").string();
  const CliResult r =
      runPhongdiff("diagnose default '" + png + "' --json '" + json + "' --out '" + out + "'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("best: your image matches the scene as it should be (correct)"))
      << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["best"], "correct");
  EXPECT_EQ(j["finding"], "correct");
  EXPECT_EQ(j["ranking"][0]["name"], "correct");
  for (const char* name : {"user.png", "best.png", "correct.png", "residual.png",
                           "correct_heatmap.png", "summary.png", "diagnosis.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / name)) << name;
}

TEST(CliDiagnose, CourseRenderUpsideDownExitsOne) {
  const std::string python = COURSE_PYTHON;
  if (python.empty()) GTEST_SKIP() << "no Python 3 with numpy for the course renderer";
  TempDir dir;
  const std::string scene = PHONGDIFF_SOURCE_DIR "/tests/diagnose/scenes/course.json";
  const std::string png = (dir.path() / "theirs.png").string();
  ASSERT_EQ(std::system((python + " " PHONGDIFF_SOURCE_DIR "/tests/diagnose/course_renderer.py '" +
                         scene + "' '" + png + "' --size 96x72 --mistake flip_y")
                            .c_str()),
            0);
  const std::string json = (dir.path() / "d.json").string();
  const CliResult r = runPhongdiff("diagnose '" + scene + "' '" + png + "' --json '" + json + "'");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("best: your image matches the scene upside down (flip_y)")) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["best"], "flip_y");
  EXPECT_EQ(j["ranking"][0]["name"], "flip_y");
  // flip_y+unclamped is the same image (a tie, ranked after it); correct is far behind.
  EXPECT_EQ(j["ranking"][1]["name"], "flip_y+unclamped");
  for (const nlohmann::json& v : j["ranking"])
    if (v["name"] == "correct") {
      EXPECT_GT(j["ranking"][0]["psnr_db"].get<double>(), v["psnr_db"].get<double>() + 10.0);
    }
}

TEST(CliDiagnose, BadInputIsOneLineAndExitTwo) {
  TempDir dir;
  const CliResult missing =
      runPhongdiff("diagnose default '" + (dir.path() / "no.png").string() + "'");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_EQ(missing.errLines(), 1) << missing.err;
  const std::string png = (dir.path() / "mine.png").string();
  ASSERT_EQ(runPhongdiff("render --size 32x24 -o '" + png + "'").exitCode, 0);
  const CliResult size = runPhongdiff("diagnose default '" + png + "' --size 64x48");
  EXPECT_EQ(size.exitCode, 2);
  EXPECT_THAT(size.err, HasSubstr("--size 64x48")) << size.err;
}

}  // namespace
}  // namespace phongdiff::test
