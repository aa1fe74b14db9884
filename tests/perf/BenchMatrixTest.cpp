#include <gtest/gtest.h>

#include <algorithm>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/perf/BenchMatrix.hpp"

namespace phongdiff::perf {
namespace {

TEST(BenchMatrix, ReferencesComeFirstAndSeedChoicesAreExtraRows) {
  BenchOptions o;
  o.scenes = {"default"};
  o.threads = 3;
  const std::vector<BenchCase> cases = benchCases(o);
  ASSERT_EQ(cases.size(), 2u);  // phong and gouraud
  const std::vector<RowSpec>& rows = cases[0].rows;
  ASSERT_GE(rows.size(), 3u);
  EXPECT_TRUE(rows[0].isOracle());
  EXPECT_TRUE(rows[1].isLlvmpipe());
  std::vector<std::string> labels;
  for (const RowSpec& r : rows) labels.push_back(r.label());
  for (const char* expected :
       {"oracle 3t", "gl llvmpipe 3t", "software 3t", "software 1t", "software 3t precise",
        "software 1t precise", "software 3t painter (course)", "software 3t affine (course)",
        "gl softpipe"})
    EXPECT_NE(std::find(labels.begin(), labels.end(), expected), labels.end()) << expected;
  // Only the plain rows are references: the course renderer's painter row is not the oracle.
  int references = 0;
  for (const RowSpec& r : rows) references += r.isOracle() + r.isLlvmpipe();
  EXPECT_EQ(references, 2);
}

// On OSMesa the full matrix times the same llvmpipe through EGL beside it; it is no
// reference (the OSMesa row is), and neither the quick matrix nor a bench on EGL has it.
TEST(BenchMatrix, OsmesaMatrixHasAnEglRowBesideIt) {
  BenchOptions o;
  o.scenes = {"default"};
  o.threads = 2;
  const auto labelsOf = [](const BenchOptions& options) {
    std::vector<std::string> labels;
    const std::vector<BenchCase> cases = benchCases(options);
    for (const RowSpec& r : cases[0].rows) labels.push_back(r.label());
    return labels;
  };
  const auto has = [](const std::vector<std::string>& labels, const char* label) {
    return std::find(labels.begin(), labels.end(), label) != labels.end();
  };
  o.glPlatform = "osmesa";
  EXPECT_TRUE(has(labelsOf(o), "gl egl llvmpipe 2t"));
  const std::vector<BenchCase> cases = benchCases(o);
  for (const RowSpec& r : cases[0].rows) {
    if (r.platform == "egl") {
      EXPECT_FALSE(r.isLlvmpipe());
    }
  }
  o.glPlatform = "egl";
  EXPECT_FALSE(has(labelsOf(o), "gl egl llvmpipe 2t"));
  o.glPlatform = "osmesa";
  o.quick = true;
  EXPECT_FALSE(has(labelsOf(o), "gl egl llvmpipe 2t"));
  EXPECT_TRUE(has(labelsOf(o), "gl llvmpipe 2t"));
}

TEST(BenchMatrix, SweepsDoubleTheTrianglesTwiceAndThePixelSide) {
  BenchOptions o;
  o.scaling = true;
  int triangles = 0, pixels = 0;
  for (const BenchCase& c : benchCases(o)) {
    if (c.group == "triangles") ++triangles;
    if (c.group == "pixels") ++pixels;
  }
  EXPECT_EQ(triangles, 6);  // 1024 .. 1048576 by 4
  EXPECT_EQ(pixels, 5);     // 256 .. 4096 by 2
  const scene::Scene s = sweepSphere(17, 32, 64, 32);
  EXPECT_EQ(s.triangleCount(), 1024u);
}

TEST(BenchMatrix, MemoryBoundIsMeshPlusTwoFramebuffersPlus64MiB) {
  const scene::Scene s = sweepSphere(17, 32, 100, 50);
  // 2 + 16 * 32 = 514 vertices of position, normal (24 bytes each; no colours), 1024
  // triangles of 12 bytes; framebuffer 100 * 50 * 20 bytes.
  EXPECT_EQ(meshBytes(s), 514u * 48 + 1024u * 12);
  EXPECT_EQ(framebufferBytes(s), 100u * 50 * 20);
  EXPECT_EQ(memoryBound(s), meshBytes(s) + 2 * 100u * 50 * 20 + (64u << 20));
}

TEST(BenchMatrix, AMissingSceneFailsBeforeAnyRow) {
  BenchOptions o;
  o.scenes = {"/nonexistent/scene.json"};
  EXPECT_THROW(benchCases(o), core::InputError);
}

}  // namespace
}  // namespace phongdiff::perf
