// Library messages never name a command-line flag: the command line puts its own flag
// in front of what the library said (core::OptionError, core::MemoryBudget::setLimitOption).
// The messages are the ones users saw before the flags left the libraries.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSuite = std::string(PHONGDIFF_SOURCE_DIR) + "/data/regress/suite.json";

TEST(CliOptionNames, ABadShardIsSaidWithTheShardFlag) {
  TempDir dir;
  const CliResult r =
      runPhongdiff("regress '" + kSuite + "' --shard 2/1 --out '" + dir.file("out") + "'");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err,
            "phongdiff: --shard: expected I/N with 0 <= I < N (I counts from 0), I must be below "
            "N, got '2/1'\n");
}

TEST(CliOptionNames, AnUnknownCaseIsSaidWithTheCaseFlag) {
  TempDir dir;
  const CliResult r =
      runPhongdiff("regress '" + kSuite + "' --case nope --out '" + dir.file("out") + "'");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, StartsWith("phongdiff: --case: no case 'nope' in " + kSuite +
                                " (its cases: sphere_phong_software, "));
  EXPECT_EQ(r.errLines(), 1) << r.err;
}

TEST(CliOptionNames, AnEmptyOutIsSaidWithTheOutFlag) {
  for (const std::string& command : {std::string("check --size 8x8"), "regress '" + kSuite + "'"}) {
    const CliResult r = runPhongdiff(command + " --out ''");
    EXPECT_EQ(r.exitCode, 2) << command << ": " << r.err;
    EXPECT_EQ(r.err, "phongdiff: --out: expected a directory name, got ''\n") << command;
  }
}

TEST(CliOptionNames, AMemoryRefusalNamesTheMaxMemoryFlag) {
  TempDir dir;
  const CliResult r =
      runPhongdiff("render --size 256x256 --max-memory 64K -o '" + dir.file("x.png") + "'");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(", above the memory limit of 64 KiB (--max-memory)\n"));
  EXPECT_EQ(r.errLines(), 1) << r.err;
}

}  // namespace
}  // namespace phongdiff::test
