// Model files as scenes (framed, lit by the default rig): software and GL draw the same
// triangles at every pixel, concave polygons included, which the fan used to fold over
// themselves (coplanar overlapping triangles that z-fought differently in each renderer).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"
#include "support/TempDir.hpp"

namespace phongdiff {
namespace {

// A prism over a five-pointed star, its caps written as one concave 10-gon each, beside
// a comb-shaped concave 16-gon (a standing wall) and a square with a bridged square hole.
std::string concaveModel() {
  std::ostringstream obj;
  int v = 0;
  std::vector<int> bottom, top;
  for (int k = 0; k < 10; ++k) {
    const double a = std::numbers::pi * k / 5, r = k % 2 == 0 ? 1.0 : 0.4;
    obj << "v " << r * std::cos(a) << " 0 " << -r * std::sin(a) << "\n";
    bottom.push_back(++v);
  }
  for (int k = 0; k < 10; ++k) {
    const double a = std::numbers::pi * k / 5, r = k % 2 == 0 ? 1.0 : 0.4;
    obj << "v " << r * std::cos(a) << " 0.5 " << -r * std::sin(a) << "\n";
    top.push_back(++v);
  }
  obj << "f";
  for (int k = 9; k >= 0; --k) obj << " " << bottom[k];  // facing down
  obj << "\nf";
  for (int k = 0; k < 10; ++k) obj << " " << top[k];
  obj << "\n";
  for (int k = 0; k < 10; ++k)
    obj << "f " << bottom[k] << " " << bottom[(k + 1) % 10] << " " << top[(k + 1) % 10] << " "
        << top[k] << "\n";
  const int comb[16][2] = {{0, 0}, {7, 0}, {7, 3}, {6, 3}, {6, 1}, {5, 1}, {5, 3}, {4, 3},
                           {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  for (const auto& p : comb) {
    obj << "v " << 1.5 + 0.2 * p[0] << " " << 0.2 * p[1] << " -1\n";
    ++v;
  }
  obj << "f";
  for (int k = 0; k < 16; ++k) obj << " " << v - 15 + k;
  obj << "\n";
  const int square[8][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3, 3}, {3, 1}};
  for (const auto& p : square) obj << "v " << -2.5 + 0.3 * p[0] << " 0.3 " << 0.3 * p[1] << "\n";
  const int s = v + 1;
  obj << "f " << s << " " << s + 1 << " " << s + 2 << " " << s + 3 << " " << s << " " << s + 4
      << " " << s + 5 << " " << s + 6 << " " << s + 7 << " " << s + 4 << "\n";
  return obj.str();
}

// Software (with each of `kernels`) and GL draw the same triangle at every pixel of the
// model at `path`, framed from each of `views` at `size`, in phong and gouraud, and the
// model covers more than `minCovered` pixels.
void expectSameTriangleEverywhere(const std::string& path, std::initializer_list<scene::View> views,
                                  std::pair<int, int> size,
                                  std::initializer_list<software::SimdKernel> kernels,
                                  int minCovered) {
  gl_reference::GlRenderer gl(gl_reference::GlBackend::Llvmpipe);
  for (const scene::View view : views) {
    scene::SceneDefaults d;
    d.view = view;
    d.size = size;
    const scene::Scene s = scene::loadScene(path, d);
    for (const scene::Shading shading : {scene::Shading::Phong, scene::Shading::Gouraud}) {
      scene::RenderOptions options;
      options.shading = shading;
      for (const software::SimdKernel kernel : kernels) {
        software::SoftwareRenderer sw(software::Precision::Float, kernel);
        sw.prepare(s, options);
        gl.prepare(s, options);
        const compare::Metrics m = compare::compare(sw.render(), gl.render()).metrics;
        ASSERT_TRUE(m.classes.ids);
        EXPECT_EQ(m.classes.visibility.pixels, 0) << scene::viewName(view);
        EXPECT_EQ(m.classes.coverage.pixels, 0) << scene::viewName(view);
        EXPECT_GT(m.classes.coveredBoth.pixels, minCovered) << scene::viewName(view);
      }
    }
  }
}

TEST(ModelFiles, ConcavePolygonsRenderWithoutVisibilityOrCoverageMismatch) {
  const test::TempDir dir;
  const std::string path = dir.write("concave.obj", concaveModel());
  const scene::Scene s = scene::loadScene(path);
  EXPECT_EQ(s.imported.fallbacks, 0u);
  EXPECT_EQ(s.imported.polygons, 14u);  // 2 caps, 10 sides, the comb, the holed square
  expectSameTriangleEverywhere(path, {scene::View::Iso, scene::View::Top, scene::View::Front},
                               {160, 120}, {software::defaultSimdKernel()}, 160 * 120 / 100);
}

// A bumpy height field whose every triangle is in the file three times: as written, with
// its corners rotated (the same winding, another first vertex) and reversed (the other
// winding, drawn from behind too). The copies' depth planes differ only in their last
// bits; the LESS test must pick the same copy at every pixel in both renderers, as it
// does when the software renderer rounds the viewport and the planes as llvmpipe does
// (fused multiply-adds; with a rounded viewport this model had 696 such pixels).
std::string triplicatedFaces() {
  std::ostringstream obj;
  constexpr int kN = 24;
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) {
      const double x = -1.0 + 2.0 * i / kN, z = -1.0 + 2.0 * j / kN;
      obj << "v " << x << " " << 0.15 * std::sin(3.1 * x) * std::cos(2.3 * z) << " " << z << "\n";
    }
  auto at = [&](int i, int j) { return j * (kN + 1) + i + 1; };
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const int q[2][3] = {{at(i, j), at(i, j + 1), at(i + 1, j)},
                           {at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)}};
      for (const auto& t : q) {
        obj << "f " << t[0] << " " << t[1] << " " << t[2] << "\n";
        obj << "f " << t[1] << " " << t[2] << " " << t[0] << "\n";
        obj << "f " << t[2] << " " << t[1] << " " << t[0] << "\n";
      }
    }
  return obj.str();
}

TEST(ModelFiles, DuplicateFacesResolveTheirDepthTiesAsGl) {
  const test::TempDir dir;
  const std::string path = dir.write("triplicated.obj", triplicatedFaces());
  expectSameTriangleEverywhere(
      path, {scene::View::Iso, scene::View::Top, scene::View::Bottom}, {200, 150},
      {software::SimdKernel::Scalar, software::usableSimdKernel(software::SimdKernel::Avx2)},
      200 * 150 / 10);
}

}  // namespace
}  // namespace phongdiff
