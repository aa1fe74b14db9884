#include "phongdiff/core/Failure.hpp"

#include <filesystem>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/core/RendererUnavailable.hpp"

namespace phongdiff::core {
namespace {

using ::testing::HasSubstr;

template <typename Exception>
Failure failureOf(const Exception& e) {
  try {
    throw e;
  } catch (...) {
    return currentFailure();
  }
}

TEST(Failure, InputErrorIsBadInputWithExitCodeTwo) {
  const Failure f = failureOf(InputError("scene.json", "/lights/0", "expected an object"));
  EXPECT_EQ(f.kind, FailureKind::BadInput);
  EXPECT_EQ(f.exitCode(), 2);
  EXPECT_EQ(f.message, "scene.json: /lights/0: expected an object");
}

// The library's words and its name of the option, apart: each front end says the option
// its own way (the CLI's --shard, a Python keyword).
TEST(Failure, OptionErrorIsBadInputCarryingTheLibrarysOptionName) {
  const Failure f = failureOf(OptionError("shard", "expected I/N, got '3'"));
  EXPECT_EQ(f.kind, FailureKind::BadInput);
  EXPECT_EQ(f.exitCode(), 2);
  EXPECT_EQ(f.message, "expected I/N, got '3'");
  EXPECT_EQ(f.option, "shard");
  EXPECT_EQ(failureOf(InputError("a.json", "", "bad")).option, "");
}

TEST(Failure, RendererUnavailableHasExitCodeThree) {
  const Failure f = failureOf(RendererUnavailable("no GL context"));
  EXPECT_EQ(f.kind, FailureKind::RendererUnavailable);
  EXPECT_EQ(f.exitCode(), 3);
  EXPECT_EQ(f.message, "no GL context");
}

TEST(Failure, MisuseIsAnInternalErrorWithExitCodeFour) {
  const Failure f = failureOf(std::logic_error("render() before prepare()"));
  EXPECT_EQ(f.kind, FailureKind::Internal);
  EXPECT_EQ(f.exitCode(), 4);
  EXPECT_EQ(f.message, "internal error: render() before prepare()");
}

TEST(Failure, APathTheSystemRefusesIsBadInputNamingThePath) {
  const Failure f = failureOf(std::filesystem::filesystem_error(
      "mkdir", std::filesystem::path("out/x"), std::make_error_code(std::errc::filename_too_long)));
  EXPECT_EQ(f.exitCode(), 2);
  EXPECT_THAT(f.message, HasSubstr("out/x: "));
}

TEST(Failure, MessageIsOneLine) {
  const Failure f = failureOf(InputError("a\nb\tc\r\n  "));
  EXPECT_EQ(f.message, "a b c");
}

TEST(Failure, ExitCodesAreTheDocumentedOnes) {
  EXPECT_EQ(kExitOk, 0);
  EXPECT_EQ(kExitOutsideThresholds, 1);
  EXPECT_EQ((Failure{FailureKind::BadInput, ""}.exitCode()), kExitBadInput);
  EXPECT_EQ((Failure{FailureKind::RendererUnavailable, ""}.exitCode()), kExitRendererUnavailable);
  EXPECT_EQ((Failure{FailureKind::Internal, ""}.exitCode()), kExitInternalError);
}

}  // namespace
}  // namespace phongdiff::core
