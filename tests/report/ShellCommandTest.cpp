// Outside commands: substitutions are quoted so that any path reaches the command as one
// word, and a command's status, stderr and time-out are reported.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "phongdiff/report/ShellCommand.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {
using ::testing::HasSubstr;

TEST(ShellCommandTest, SubstitutedValuesReachTheCommandAsOneWordEach) {
  test::TempDir dir;
  const std::string weird = "it's a \"path\" with $HOME `ls` and spaces";
  const std::string out = dir.file("out.txt");
  const std::string cmd = substitutePlaceholders(
      "printf '%s|' {scene} {width} > {out}; "
      "echo ${NOT_A_PLACEHOLDER:-kept} >> {out}",
      {{"scene", weird}, {"width", "96"}, {"out", out}});
  const CommandOutcome r = runShellCommand(cmd, dir.path().string(), 10);
  ASSERT_TRUE(r.ok()) << r.describe();
  std::FILE* f = std::fopen(out.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf, n), weird + "|96|kept\n");
}

TEST(ShellCommandTest, ExitStatusAndLastStderrLineAreReported) {
  test::TempDir dir;
  const CommandOutcome r = runShellCommand("echo first >&2; echo 'the real reason' >&2; exit 3",
                                           dir.path().string(), 10);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.exitStatus, 3);
  EXPECT_EQ(r.stderrLastLine, "the real reason");
  EXPECT_EQ(r.describe(), "exited with status 3: the real reason");
}

TEST(ShellCommandTest, RunsInTheGivenDirectory) {
  test::TempDir dir;
  dir.write("here.txt", "x");
  EXPECT_TRUE(runShellCommand("test -f here.txt", dir.path().string(), 10).ok());
  EXPECT_FALSE(runShellCommand("test -f here.txt", "/", 10).ok());
}

TEST(ShellCommandTest, TimeOutKillsTheCommandAndItsChildren) {
  test::TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  const CommandOutcome r = runShellCommand("sleep 30 & sleep 30; wait", dir.path().string(), 0.3);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(r.timedOut);
  EXPECT_FALSE(r.ok());
  EXPECT_LT(s, 10.0);
  EXPECT_THAT(r.describe(), HasSubstr("timed out"));
}

}  // namespace
}  // namespace phongdiff::report
