// The OSMesa context and the once-per-process backend choice (docs/gl_reference.md).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "SoftpipeAmbient.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "support/TestScenes.hpp"

namespace phongdiff::gl_reference {
namespace {
using ::testing::HasSubstr;

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(GlContext, ReportsLlvmpipeCoreProfile) {
  const GlRenderer r;
  EXPECT_TRUE(startsWith(r.glRenderer(), "llvmpipe")) << r.glRenderer();
  EXPECT_THAT(r.glVersion(), HasSubstr("Core Profile")) << r.glVersion();
  EXPECT_EQ(r.description(), r.glRenderer() + " / " + r.glVersion());
}

TEST(GlContext, SecondBackendInSameProcessThrows) {
  const GlRenderer first(GlBackend::Llvmpipe);
  try {
    const GlRenderer second(GlBackend::Softpipe);
    FAIL() << "a second backend in one process must throw GlError";
  } catch (const GlError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("separate process")) << e.what();
  }
  const GlRenderer same(GlBackend::Llvmpipe);  // the first backend still works
  EXPECT_TRUE(startsWith(same.glRenderer(), "llvmpipe"));
}

TEST(GlContext, TwoRenderersInOneProcessKeepTheirOwnScenes) {
  scene::Scene small = test::emptyScene(8, 6);
  test::addTriangles(small, {{-2, -2, 0}, {2, -2, 0}, {0, 2, 0}}, glm::dvec3(1, 0, 0));
  scene::Scene large = test::emptyScene(16, 16);
  GlRenderer a;
  GlRenderer b;
  a.prepare(small, {});
  b.prepare(large, {});
  const core::Image ia = a.render();
  const core::Image ib = b.render();
  EXPECT_EQ(ia.width, 8);
  EXPECT_EQ(ia.height, 6);
  EXPECT_EQ(ib.width, 16);
  EXPECT_EQ(test::triangleAt(ia, test::pixelOf(small, {0, 0, 0})), 0);
  EXPECT_EQ(test::triangleAt(ib, {8, 8}), -1);  // no objects
  EXPECT_EQ(a.render().rgba, ia.rgba);          // rendering again changes nothing
}

// The child's side: exit code 0 when softpipe draws the ambient colour.
[[noreturn]] void renderOnSoftpipeAndExit() {
  GlRenderer r(GlBackend::Softpipe);
  if (!startsWith(r.glRenderer(), "softpipe")) std::exit(2);
  const std::string problem = test::softpipeAmbientProblem(r);
  if (!problem.empty()) std::fprintf(stderr, "%s\n", problem.c_str());
  std::exit(problem.empty() ? 0 : 3);
}

// Mesa picks the gallium driver once per process, so softpipe runs in a fresh
// process: the threadsafe death-test style re-executes this binary for the child.
TEST(GlSoftpipeDeathTest, RendersInAFreshProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(renderOnSoftpipeAndExit(), testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace phongdiff::gl_reference
