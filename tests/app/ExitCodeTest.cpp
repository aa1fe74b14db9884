// app/src/ExitCode.cpp prints core::Failure, the one mapping of failures to exit codes:
// misuse is an internal error (4) whichever library it comes from, a GL that cannot run
// here 3, bad input 2, and a library's option error is said with the command line's flag
// in front.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

#include "ExitCode.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::test {
namespace {

struct Reported {
  int code;
  std::string err;
};

Reported report(const std::function<void()>& fail) {
  ::testing::internal::CaptureStderr();
  int code = -1;
  try {
    fail();
  } catch (...) {
    code = app::reportCurrentException();
  }
  return {code, ::testing::internal::GetCapturedStderr()};
}

TEST(ExitCode, MisuseIsAnInternalErrorWhereverItComesFrom) {
  const Reported r =
      report([] { throw std::logic_error("GlRenderer::render() called before prepare()"); });
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(r.err, "phongdiff: internal error: GlRenderer::render() called before prepare()\n");
}

TEST(ExitCode, AGlThatCannotRunHereIsThree) {
  const Reported r = report([] { throw gl_reference::GlError("OSMesaMakeCurrent failed"); });
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err, "phongdiff: GL reference unavailable: OSMesaMakeCurrent failed\n");
}

TEST(ExitCode, BadInputIsTwo) {
  const Reported r = report([] { throw core::InputError("a.json", "/image", "expected a size"); });
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "phongdiff: a.json: /image: expected a size\n");
}

TEST(ExitCode, AnOptionErrorIsTwoAndNamedByTheCommandLinesFlag) {
  const Reported r = report([] { throw core::OptionError("glsl_pow", "expected builtin"); });
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "phongdiff: --glsl-pow: expected builtin\n");
}

}  // namespace
}  // namespace phongdiff::test
