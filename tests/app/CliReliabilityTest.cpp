// The reliability promises of the command line (docs/reliability.md): thresholds that
// cannot switch a check off, up-front memory refusal, one-line messages, and outputs
// that are whole or absent — also when a run is interrupted at each write, killed, out
// of disk space or given a read-only directory.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;

namespace fs = std::filesystem;

std::string q(const std::string& path) {
  return "'" + path + "' ";
}

// Every name in `dir`, sorted, hidden ones included.
std::vector<std::string> namesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const std::vector<std::string> kCheckSet = {
    ".phongdiff-output", "gl.exr",     "gl.png",       "heatmap.png",  "metrics.json", "oracle.exr",
    "report.html",       "signed.png", "software.exr", "software.png", "summary.png"};

TEST(CliThresholds, NonFiniteOrOutOfRangeThresholdIsRefused) {
  TempDir d;
  for (const std::string opt :
       {"--min-psnr nan", "--min-psnr -inf", "--min-psnr inf", "--max-error nan", "--max-error inf",
        "--max-error -1", "--max-coverage-mismatch nan", "--max-coverage-mismatch 2",
        "--max-error 1e400"}) {
    const CliResult r = runPhongdiff("check --size 16x16 " + opt + " --out " + q(d.file("o")));
    EXPECT_EQ(r.exitCode, 2) << opt << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << opt << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(opt.substr(0, opt.find(' ')))) << r.err;
    EXPECT_THAT(r.err, HasSubstr("expected a finite number")) << r.err;
  }
  EXPECT_TRUE(d.entries().empty());
}

TEST(CliThresholds, LongNumberIsQuotedShortly) {
  const std::string digits(400, '9');  // 1e400: beyond double
  const CliResult r = runPhongdiff("compare a.exr b.exr --max-error " + digits);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1);
  EXPECT_THAT(r.err, HasSubstr("(400 characters)")) << r.err;
  EXPECT_LT(r.err.size(), 200u) << r.err;
}

TEST(CliUsage, UnknownCommandIsNamed) {
  const CliResult r = runPhongdiff("rendr -o x.png");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1);
  EXPECT_THAT(r.err, HasSubstr("unknown command 'rendr'")) << r.err;
}

TEST(CliUsage, EmptySizeIsRefused) {
  TempDir d;
  const CliResult r = runPhongdiff("render --size '' -o " + q(d.file("o.png")));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--size")) << r.err;
  EXPECT_TRUE(d.entries().empty());
}

TEST(CliUsage, OutputThatIsAnInputIsRefused) {
  TempDir d;
  ASSERT_EQ(runPhongdiff("render --size 16x16 -o " + q(d.file("a.png"))).exitCode, 0);
  ASSERT_EQ(runPhongdiff("render --size 16x16 --shader flat -o " + q(d.file("b.png"))).exitCode, 0);
  const std::string before = slurp(d.file("a.png"));
  fs::create_symlink(d.file("a.png"), d.file("link.png"));
  for (const std::string& heatmap : {d.file("a.png"), d.file("link.png")}) {
    const CliResult r = runPhongdiff("compare " + q(d.file("a.png")) + q(d.file("b.png")) +
                                     "--heatmap " + q(heatmap));
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("is also an input")) << r.err;
  }
  EXPECT_EQ(slurp(d.file("a.png")), before);
  const CliResult acc =
      runPhongdiff("accuracy " + std::string(PHONGDIFF_SOURCE_DIR) +
                   "/data/scenes/single_triangle.json --json " + std::string(PHONGDIFF_SOURCE_DIR) +
                   "/data/scenes/single_triangle.json");
  EXPECT_EQ(acc.exitCode, 2) << acc.err;
  EXPECT_THAT(acc.err, HasSubstr("is also an input")) << acc.err;
}

TEST(CliUsage, OverlongOutputNameGivesTheReason) {
  TempDir d;
  const std::string name(300, 'n');
  for (const std::string& cmd : {"render --size 16x16 -o " + q(d.file(name + ".png")),
                                 "check --size 16x16 --out " + q(d.file(name))}) {
    const CliResult r = runPhongdiff(cmd);
    EXPECT_EQ(r.exitCode, 2) << cmd << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("File name too long")) << r.err;
  }
  EXPECT_TRUE(d.entries().empty());
}

TEST(CliMemory, OversizedRunIsRefusedUpFrontWithNeedAndLimit) {
  TempDir d;
  // 16384^2 needs about 17 GiB in software: beyond a 2 GiB limit, refused before rendering.
  const CliResult r =
      runPhongdiff("render --size 16384x16384 --max-memory 2G -o " + q(d.file("o.exr")));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("16384x16384")) << r.err;
  EXPECT_THAT(r.err, HasSubstr("memory limit of 2.0 GiB (--max-memory)")) << r.err;
  const CliResult check =
      runPhongdiff("check --size 8192x8192 --max-memory 1G --out " + q(d.file("c")));
  EXPECT_EQ(check.exitCode, 2) << check.err;
  EXPECT_THAT(check.err, HasSubstr("8192x8192 check")) << check.err;
  EXPECT_TRUE(d.entries().empty());
  const CliResult bad = runPhongdiff("render --max-memory lots -o " + q(d.file("o.png")));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_THAT(bad.err, HasSubstr("--max-memory: expected a size")) << bad.err;
}

TEST(CliOutputs, CheckRefusesToReplaceAUsersDirectory) {
  TempDir d;
  d.write("notes.txt", "mine");
  const CliResult r = runPhongdiff("check --size 16x16 --out " + q(d.path().string()));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is not a phongdiff output directory")) << r.err;
  EXPECT_EQ(d.entries(), std::vector<std::string>{"notes.txt"});
}

// A previous run's set in d/out, its metrics.json kept to compare with afterwards.
struct PreviousRun {
  TempDir d;
  std::string out = d.file("out");
  std::string metrics;
  PreviousRun() {
    const CliResult r = runPhongdiff("check --size 24x16 --out " + q(out));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    metrics = slurp(out + "/metrics.json");
  }
  void expectUnchanged() const {
    EXPECT_EQ(namesIn(out), kCheckSet);
    EXPECT_EQ(slurp(out + "/metrics.json"), metrics) << "the previous set was changed";
    EXPECT_EQ(namesIn(d.path().string()), std::vector<std::string>{"out"})
        << "a staging directory or temporary file was left";
  }
};

TEST(CliOutputs, SecondCheckReplacesTheWholeSet) {
  PreviousRun before;
  const CliResult r = runPhongdiff("check --size 32x20 --out " + q(before.out));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(namesIn(before.out), kCheckSet);
  const auto m = nlohmann::json::parse(slurp(before.out + "/metrics.json"));
  EXPECT_EQ(m.at("scene").at("width").get<int>(), 32);
  EXPECT_EQ(namesIn(before.d.path().string()), std::vector<std::string>{"out"});
}

class CheckInterrupted : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

// Paused at each write point of a check that replaces an earlier set, then stopped by
// SIGINT or SIGTERM: the earlier set stays whole and nothing else is left.
TEST_P(CheckInterrupted, LeavesThePreviousSetWholeAndNothingElse) {
  const auto [point, sig] = GetParam();
  PreviousRun before;
  const std::string ready = before.d.file("../ready-" + std::to_string(::getpid()));
  fs::remove(ready);
  RunningPhongdiff run(
      "PHONGDIFF_FAULT='pause@" + std::string(point) + "' PHONGDIFF_FAULT_READY=" + q(ready),
      "check --size 32x20 --out " + q(before.out));
  ASSERT_TRUE(run.waitForFile(ready, 60)) << "never reached " << point << ": " << run.err();
  run.signal(sig);
  EXPECT_EQ(run.wait(), 128 + sig) << run.err();
  fs::remove(ready);
  before.expectUnchanged();
}

INSTANTIATE_TEST_SUITE_P(
    EachWritePoint, CheckInterrupted,
    ::testing::Combine(::testing::Values("write:software.exr", "rename:gl.exr", "write:heatmap.png",
                                         "write:signed.png", "rename:metrics.json", "commit:out"),
                       ::testing::Values(SIGINT, SIGTERM)),
    [](const auto& info) {
      std::string name = std::get<0>(info.param);
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name + (std::get<1>(info.param) == SIGINT ? "_SIGINT" : "_SIGTERM");
    });

TEST(CliOutputs, InterruptAfterReplacingLeavesTheNewSetWhole) {
  PreviousRun before;
  const std::string ready = before.d.file("../ready-r-" + std::to_string(::getpid()));
  RunningPhongdiff run("PHONGDIFF_FAULT=pause@replace:out PHONGDIFF_FAULT_READY=" + q(ready),
                       "check --size 32x20 --out " + q(before.out));
  ASSERT_TRUE(run.waitForFile(ready, 60)) << run.err();
  run.signal(SIGTERM);
  EXPECT_EQ(run.wait(), 128 + SIGTERM);
  fs::remove(ready);
  EXPECT_EQ(namesIn(before.out), kCheckSet);
  const auto m = nlohmann::json::parse(slurp(before.out + "/metrics.json"));
  EXPECT_EQ(m.at("scene").at("width").get<int>(), 32);
  EXPECT_EQ(namesIn(before.d.path().string()), std::vector<std::string>{"out"});
}

TEST(CliOutputs, KilledCheckLeavesThePreviousSetAndTheNextRunCleansUp) {
  PreviousRun before;
  RunningPhongdiff run("PHONGDIFF_FAULT=kill@commit:out",
                       "check --size 32x20 --out " + q(before.out));
  EXPECT_EQ(run.wait(), 128 + SIGKILL);
  EXPECT_EQ(namesIn(before.out), kCheckSet);
  EXPECT_EQ(slurp(before.out + "/metrics.json"), before.metrics);
  EXPECT_EQ(namesIn(before.d.path().string()).size(), 2u) << "the killed run's staging directory";
  ASSERT_EQ(runPhongdiff("check --size 32x20 --out " + q(before.out)).exitCode, 0);
  EXPECT_EQ(namesIn(before.d.path().string()), std::vector<std::string>{"out"});
}

TEST(CliOutputs, FailedWriteLeavesThePreviousSetAndSaysWhy) {
  PreviousRun before;
  const CliResult r = runPhongdiff("check --size 32x20 --out " + q(before.out),
                                   "PHONGDIFF_FAULT=fail@rename:heatmap.png");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("heatmap.png: cannot write: No space left on device")) << r.err;
  before.expectUnchanged();
}

class RenderInterrupted : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(RenderInterrupted, LeavesNoTemporaryFileAndNoOutput) {
  const auto [point, sig] = GetParam();
  TempDir d;
  const std::string ready = d.file("../ready-render-" + std::to_string(::getpid()));
  RunningPhongdiff run(
      "PHONGDIFF_FAULT='pause@" + std::string(point) + "' PHONGDIFF_FAULT_READY=" + q(ready),
      "render --size 64x64 -o " + q(d.file("o.exr")));
  ASSERT_TRUE(run.waitForFile(ready, 60)) << run.err();
  EXPECT_EQ(namesIn(d.path().string()).size(), 1u) << "the temporary file exists while paused";
  run.signal(sig);
  EXPECT_EQ(run.wait(), 128 + sig);
  fs::remove(ready);
  EXPECT_TRUE(d.entries().empty()) << d.entries().front();
}

INSTANTIATE_TEST_SUITE_P(EachWritePoint, RenderInterrupted,
                         ::testing::Combine(::testing::Values(std::string("write:o.exr"),
                                                              std::string("rename:o.exr")),
                                            ::testing::Values(SIGINT, SIGTERM)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)).substr(0, 5) +
                                  (std::get<1>(info.param) == SIGINT ? "_SIGINT" : "_SIGTERM");
                         });

// A small file system of its own (root may mount; elsewhere the test is skipped).
class TinyMount {
 public:
  TinyMount(const std::string& dir, const std::string& options) : dir_(dir) {
    fs::create_directories(dir);
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~TinyMount() {
    if (mounted_) ::umount(dir_.c_str());
  }
  bool mounted() const { return mounted_; }
  void remountReadOnly() { ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, ""); }

 private:
  std::string dir_;
  bool mounted_ = false;
};

TEST(CliOutputs, FullDiskGivesEnospcAndLeavesNothing) {
  TempDir d;
  TinyMount disk(d.file("disk"), "size=64k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here";
  for (const std::string& cmd : {"render --size 256x256 -o " + q(d.file("disk/o.exr")),
                                 "check --size 256x256 --out " + q(d.file("disk/c"))}) {
    const CliResult r = runPhongdiff(cmd);
    EXPECT_EQ(r.exitCode, 2) << cmd << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("No space left on device")) << r.err;
    EXPECT_TRUE(namesIn(d.file("disk")).empty());
  }
}

TEST(CliOutputs, ReadOnlyDirectoryGivesTheReasonAndLeavesNothing) {
  TempDir d;
  TinyMount disk(d.file("ro"), "size=1m");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here";
  disk.remountReadOnly();
  for (const std::string& cmd : {"render --size 16x16 -o " + q(d.file("ro/o.png")),
                                 "check --size 16x16 --out " + q(d.file("ro/c"))}) {
    const CliResult r = runPhongdiff(cmd);
    EXPECT_EQ(r.exitCode, 2) << cmd << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("Read-only file system")) << r.err;
  }
  EXPECT_TRUE(namesIn(d.file("ro")).empty());
}

TEST(CliOutputs, ConcurrentChecksIntoOneDirectoryEndAsOneWholeSet) {
  TempDir d;
  const std::string out = d.file("out");
  RunningPhongdiff a("PHONGDIFF_UNUSED=1", "check --size 40x24 --out " + q(out));
  RunningPhongdiff b("PHONGDIFF_UNUSED=1", "check --size 24x40 --out " + q(out));
  EXPECT_EQ(a.wait(), 0) << a.err();
  EXPECT_EQ(b.wait(), 0) << b.err();
  EXPECT_EQ(namesIn(out), kCheckSet);
  const auto m = nlohmann::json::parse(slurp(out + "/metrics.json"));
  const int width = m.at("scene").at("width").get<int>();
  // The images are of the run that wrote metrics.json: PNG width at bytes 16..19.
  for (const char* png : {"software.png", "gl.png"}) {
    const std::string bytes = slurp(out + "/" + png);
    ASSERT_GT(bytes.size(), 24u);
    const int w =
        (static_cast<unsigned char>(bytes[18]) << 8) | static_cast<unsigned char>(bytes[19]);
    EXPECT_EQ(w, width) << png;
  }
  EXPECT_EQ(namesIn(d.path().string()), std::vector<std::string>{"out"});
}

}  // namespace
}  // namespace phongdiff::test
