// phongdiff regress as a user runs it: suites that pass, goldens that changed, the two
// update flows, shards, outside commands, and bad suites (exit 2, file and JSON pointer).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;

namespace fs = std::filesystem;

const std::string kScene = std::string(PHONGDIFF_SOURCE_DIR) + "/data/scenes/sphere.json";

std::string q(const std::string& s) {
  return "'" + s + "'";
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A suite of three small software and GL cases in a temp dir; goldens in dir/goldens.
class CliRegressTest : public ::testing::Test {
 protected:
  void SetUp() override {
    writeSuite(R"([
      {"name": "phong", "scene": "SCENE", "shader": "phong", "size": "32x32", "tolerance": "exact"},
      {"name": "gouraud", "scene": "SCENE", "shader": "gouraud", "size": "32x32",
       "tolerance": "exact"},
      {"name": "gl_phong", "scene": "SCENE", "renderer": "gl", "size": "32x32",
       "tolerance": "piglit"}])");
  }
  void writeSuite(std::string cases) {
    for (auto at = cases.find("SCENE"); at != std::string::npos; at = cases.find("SCENE"))
      cases.replace(at, 5, kScene);
    suite =
        dir.write("suite.json", R"({"name": "t", "goldens": "goldens", "cases": )" + cases + "}");
  }
  CliResult regress(const std::string& extra = "") const {
    return runPhongdiff("regress " + q(suite) + " --out " + q(out) + " " + extra);
  }
  std::string golden(const std::string& key) const { return dir.file("goldens/" + key + ".exr"); }
  std::string junit() const { return slurp(out + "/junit.xml"); }
  nlohmann::json results() const { return nlohmann::json::parse(slurp(out + "/results.json")); }

  TempDir dir;
  std::string suite;
  std::string out = dir.file("out");
};

TEST_F(CliRegressTest, SuitePassesAgainstItsOwnGoldens) {
  ASSERT_EQ(regress("--update-missing").exitCode, 0);
  const CliResult r = regress();
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(count(junit(), "<testcase "), 3);
  EXPECT_EQ(count(junit(), "<failure"), 0);
  const nlohmann::json j = results();
  EXPECT_EQ(j["suite"]["name"], "t");
  ASSERT_EQ(j["cases"].size(), 3u);
  EXPECT_EQ(j["cases"][0]["golden"]["key"], "phong.software");
  EXPECT_EQ(j["cases"][2]["golden"]["key"], "gl_phong.gl");
  EXPECT_EQ(j["cases"][0]["golden"]["path"], golden("phong.software"));
  EXPECT_TRUE(j["cases"][0]["metrics"]["identical"].get<bool>());
  EXPECT_EQ(j["cases"][0]["tolerance"]["preset"], "exact");
  EXPECT_EQ(j["cases"][0]["verdict"]["outcome"], "PASS");
  for (const char* f : {"phong.rendered.exr", "phong.rendered.png", "phong.golden.png",
                        "phong.heatmap.png", "phong.signed.png", "gl_phong.heatmap.png"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  // The HTML report shows each case with its images.
  const std::string html = slurp(out + "/report.html");
  EXPECT_THAT(html, HasSubstr("gl_phong.heatmap.png"));
  EXPECT_THAT(html, HasSubstr("phong.golden.png"));
  // The golden's metadata says what made it.
  const auto meta = nlohmann::json::parse(slurp(dir.file("goldens/gl_phong.gl.json")));
  EXPECT_EQ(meta["renderer"], "gl");
  EXPECT_THAT(meta["description"].get<std::string>(), HasSubstr("Mesa")) << meta;
}

TEST_F(CliRegressTest, MissingGoldenFailsTheCaseAndSaysHowToMakeIt) {
  const CliResult r = regress();
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(count(junit(), "<failure"), 3);
  EXPECT_THAT(junit(), HasSubstr("no golden: run with --update-missing")) << junit();
  EXPECT_FALSE(fs::exists(golden("phong.software")));  // a plain run writes no golden
}

TEST_F(CliRegressTest, ChangedGoldenFailsThatCaseOnlyAndUpdateRewritesOnlyIt) {
  ASSERT_EQ(regress("--update-missing").exitCode, 0);
  // The gouraud case's golden becomes a flat-shaded render.
  ASSERT_EQ(runPhongdiff("render " + q(kScene) + " --shader flat --size 32x32 -o " +
                         q(golden("gouraud.software")))
                .exitCode,
            0);
  const std::string phongBytes = slurp(golden("phong.software"));
  const auto phongTime = fs::last_write_time(golden("phong.software"));
  const std::string glBytes = slurp(golden("gl_phong.gl"));

  const CliResult r = regress();
  EXPECT_EQ(r.exitCode, 1) << r.out;
  const std::string x = junit();
  EXPECT_EQ(count(x, "<failure"), 1) << x;
  const auto at = x.find("name=\"gouraud\"");
  ASSERT_NE(at, std::string::npos);
  const std::string failure = x.substr(at, x.find("</testcase>", at) - at);
  EXPECT_THAT(failure, HasSubstr("<failure message=\"PSNR ")) << failure;
  EXPECT_THAT(failure, HasSubstr("max error ")) << failure;
  EXPECT_THAT(failure, HasSubstr("--case &#39;gouraud&#39; --update")) << failure;
  EXPECT_EQ(results()["cases"][1]["verdict"]["outcome"], "FAIL");

  const CliResult u = regress("--update");
  EXPECT_EQ(u.exitCode, 0) << u.out << u.err;
  EXPECT_THAT(u.out, HasSubstr("golden rewritten: " + golden("gouraud.software"))) << u.out;
  EXPECT_EQ(count(u.out, "golden "), 1) << u.out;
  EXPECT_EQ(slurp(golden("phong.software")), phongBytes);
  EXPECT_EQ(fs::last_write_time(golden("phong.software")), phongTime);
  EXPECT_EQ(slurp(golden("gl_phong.gl")), glBytes);
  EXPECT_EQ(results()["cases"][1]["golden"]["update"], "rewritten");
  EXPECT_EQ(regress().exitCode, 0);
}

TEST_F(CliRegressTest, UpdateMissingWritesOnlyAbsentGoldens) {
  ASSERT_EQ(regress("--update-missing").exitCode, 0);
  ASSERT_EQ(runPhongdiff("render " + q(kScene) + " --shader flat --size 32x32 -o " +
                         q(golden("gouraud.software")))
                .exitCode,
            0);
  const std::string changed = slurp(golden("gouraud.software"));
  fs::remove(golden("phong.software"));
  const CliResult r = regress("--update-missing");
  EXPECT_EQ(r.exitCode, 1) << r.out;  // the changed golden still fails
  EXPECT_TRUE(fs::exists(golden("phong.software")));
  EXPECT_EQ(slurp(golden("gouraud.software")), changed);
  EXPECT_EQ(count(junit(), "<failure"), 1);
  EXPECT_THAT(r.out, HasSubstr("golden written: " + golden("phong.software"))) << r.out;
}

TEST_F(CliRegressTest, TwoShardsRunEveryCaseOnce) {
  ASSERT_EQ(regress("--update-missing").exitCode, 0);
  std::multiset<std::string> names;
  for (const char* shard : {"0/2", "1/2"}) {
    ASSERT_EQ(regress(std::string("--shard ") + shard).exitCode, 0);
    const nlohmann::json j = results();
    for (const auto& c : j["cases"]) names.insert(c["name"].get<std::string>());
    EXPECT_EQ(count(junit(), "<testcase "), static_cast<int>(j["cases"].size()));
  }
  EXPECT_EQ(names, (std::multiset<std::string>{"phong", "gouraud", "gl_phong"}));
}

TEST_F(CliRegressTest, CaseOptionRunsOneCase) {
  ASSERT_EQ(regress("--update-missing --case gouraud").exitCode, 0);
  EXPECT_TRUE(fs::exists(golden("gouraud.software")));
  EXPECT_FALSE(fs::exists(golden("phong.software")));
  EXPECT_EQ(count(junit(), "<testcase "), 1);
  const CliResult r = regress("--case nope");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.err, HasSubstr("--case: no case 'nope'")) << r.err;
}

TEST_F(CliRegressTest, OutsideCommandIsComparedWithTheGoldenRenderersImage) {
  // A stand-in for a user's renderer: phongdiff render itself, as EXR.
  writeSuite(std::string(R"([{"name": "outside", "scene": "SCENE", "size": "32x24",
      "tolerance": "exact", "golden_renderer": "software", "out_format": "exr",
      "command": "')") +
             PHONGDIFF_EXE +
             R"(' render {scene} --size {width}x{height} -o {out}"},
      {"name": "broken", "scene": "SCENE", "size": "32x24", "tolerance": "exact",
       "command": "echo 'renderer crashed' >&2; exit 3; {out}"}])");
  const CliResult r = regress("--update-missing");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  const nlohmann::json j = results();
  EXPECT_EQ(j["cases"][0]["pass"], true) << j["cases"][0];
  EXPECT_TRUE(j["cases"][0]["metrics"]["identical"].get<bool>());
  EXPECT_EQ(j["cases"][0]["golden"]["key"], "outside.software");
  EXPECT_EQ(j["cases"][1]["pass"], false);
  EXPECT_EQ(j["cases"][1]["error"], "the command exited with status 3: renderer crashed");
  EXPECT_THAT(junit(), HasSubstr("exited with status 3: renderer crashed"));
  // broken's golden is GL's (the default golden_renderer): written though the command failed.
  EXPECT_TRUE(fs::exists(golden("broken.gl")));
}

// A command case calls the phongdiff that runs the suite, through {phongdiff} or the
// PHONGDIFF variable, with no phongdiff on PATH and none in the caller's environment.
TEST_F(CliRegressTest, CommandCasesCallTheRunningPhongdiff) {
  writeSuite(R"([{"name": "placeholder", "scene": "SCENE", "size": "32x24",
      "tolerance": "exact", "golden_renderer": "oracle", "out_format": "exr",
      "command": "{phongdiff} render {scene} --renderer oracle --size {width}x{height} -o {out}"},
    {"name": "variable", "scene": "SCENE", "size": "32x24",
      "tolerance": "exact", "golden_renderer": "software", "out_format": "exr",
      "command": "test \"$PHONGDIFF\" = {phongdiff} && \"$PHONGDIFF\" render {scene} --size {width}x{height} -o {out}"}])");
  const std::string env = "-u PHONGDIFF PATH=/usr/bin:/bin";
  const CliResult first =
      runPhongdiff("regress " + q(suite) + " --out " + q(out) + " --update-missing", env);
  ASSERT_EQ(first.exitCode, 0) << first.out << first.err;
  const nlohmann::json j = results();
  for (const auto& c : j["cases"]) {
    EXPECT_EQ(c["pass"], true) << c;
    EXPECT_TRUE(c["metrics"]["identical"].get<bool>()) << c;
  }
  // The command as run names the executable, shell-quoted.
  EXPECT_THAT(j["cases"][0]["command"].get<std::string>(),
              HasSubstr("'" + std::string(PHONGDIFF_EXE) + "' render "))
      << j["cases"][0];
}

// docs/regress.md: the project's suite, run from a checkout, passes; its command case
// finds phongdiff through PHONGDIFF, which regress sets.
TEST(CliRegressSuite, TheProjectSuitePassesWithoutPhongdiffOnPath) {
  TempDir dir;
  const CliResult r = runPhongdiff("regress '" + std::string(PHONGDIFF_SOURCE_DIR) +
                                       "/data/regress/suite.json' --out " + q(dir.file("out")),
                                   "-u PHONGDIFF PATH=/usr/bin:/bin");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("PASS outside_sphere")) << r.out;
}

TEST_F(CliRegressTest, CommandWithoutItsImageFailsTheCase) {
  writeSuite(R"([{"name": "lazy", "scene": "SCENE", "size": "16x16", "tolerance": "exact",
      "golden_renderer": "software", "command": "true {out}"}])");
  const CliResult r = regress("--update-missing");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(results()["cases"][0]["error"].get<std::string>(), HasSubstr("wrote no {out} image"));
}

TEST_F(CliRegressTest, GoldenOfAnEarlierSceneFileIsMarkedStale) {
  const std::string scene = dir.write("ball.json", slurp(kScene));
  writeSuite(R"([{"name": "ball", "scene": ")" + scene +
             R"(", "size": "16x16", "tolerance": "exact"}])");
  ASSERT_EQ(regress("--update-missing").exitCode, 0);
  EXPECT_EQ(results()["cases"][0]["golden"]["stale"], false);
  dir.write("ball.json", slurp(kScene) + "\n");  // same scene, other bytes
  const CliResult r = regress();
  EXPECT_EQ(r.exitCode, 0);  // judged by its image, which has not changed
  EXPECT_EQ(results()["cases"][0]["golden"]["stale"], true);
  EXPECT_THAT(r.out, HasSubstr("the golden was made from another version of the scene file"))
      << r.out;
}

TEST_F(CliRegressTest, UpdateOfACommandCaseRerendersTheGoldenNotTheCommandsImage) {
  // The "user's renderer" draws flat shading; the golden is the software phong render.
  writeSuite(std::string(R"([{"name": "outside", "scene": "SCENE", "size": "32x24",
      "tolerance": "exact", "golden_renderer": "software", "out_format": "exr",
      "command": "')") +
             PHONGDIFF_EXE +
             R"(' render {scene} --shader flat --size {width}x{height} -o {out}"}])");
  ASSERT_EQ(regress("--update-missing").exitCode, 1);
  const std::string goldenBytes = slurp(golden("outside.software"));
  const CliResult u = regress("--update");
  EXPECT_EQ(u.exitCode, 1) << u.out;  // the command's image still differs from the reference
  EXPECT_EQ(slurp(golden("outside.software")), goldenBytes);
  EXPECT_EQ(results()["cases"][0]["golden"]["update"], "rewritten");
}

struct BadSuite {
  const char* what;
  std::string cases;
  std::string extra;
  std::string expected;  // after "suite.json: " (or the whole line for options)
};

TEST_F(CliRegressTest, BadSuitesExit2NamingFileAndPointer) {
  const std::vector<BadSuite> bad = {
      {"unknown key", R"([{"name": "a", "scene": "SCENE", "tolerance": "exact", "colour": 1}])", "",
       "suite.json: /cases/0/colour: unknown key"},
      {"missing scene", R"([{"name": "a", "scene": "nope.json", "tolerance": "exact"}])", "",
       "suite.json: /cases/0/scene: no such scene file"},
      {"unknown preset", R"([{"name": "a", "scene": "SCENE", "tolerance": "nope"}])", "",
       "suite.json: /cases/0/tolerance"},
      {"bad shard", R"([{"name": "a", "scene": "SCENE", "tolerance": "exact"}])", "--shard 2/2",
       "--shard: expected I/N with 0 <= I < N"},
      {"both updates", R"([{"name": "a", "scene": "SCENE", "tolerance": "exact"}])",
       "--update --update-missing", "--update and --update-missing"},
  };
  for (const BadSuite& b : bad) {
    writeSuite(b.cases);
    const CliResult r = regress(b.extra);
    EXPECT_EQ(r.exitCode, 2) << b.what << ": " << r.out << r.err;
    EXPECT_EQ(r.errLines(), 1) << b.what << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(b.expected)) << b.what << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << b.what;
    EXPECT_FALSE(fs::exists(dir.file("goldens"))) << b.what;
  }
}

TEST_F(CliRegressTest, CaseAboveTheMemoryLimitIsRefusedBeforeAnythingRuns) {
  writeSuite(R"([{"name": "a", "scene": "SCENE", "size": "16x16", "tolerance": "exact"},
                 {"name": "big", "scene": "SCENE", "size": "4096x4096", "tolerance": "exact"}])");
  const CliResult r = regress("--update-missing --max-memory 64M");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("4096x4096 regress case")) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--max-memory")) << r.err;
  EXPECT_FALSE(fs::exists(golden("a.software")));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliRegressTest, BadSceneOfOneCaseWritesNothing) {
  const std::string broken = dir.write("broken.json", R"({"name": "x"})");
  writeSuite(R"([{"name": "a", "scene": "SCENE", "tolerance": "exact"},
                 {"name": "b", "scene": ")" +
             broken + R"(", "tolerance": "exact"}])");
  const CliResult r = regress("--update-missing");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("broken.json")) << r.err;
  EXPECT_FALSE(fs::exists(golden("a.software")));  // the good case's golden is not written either
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace phongdiff::test
