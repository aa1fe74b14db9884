// Triangle ids travel with the image: each renderer's ids survive an EXR written and
// read back, and `render` writes them (docs/metrics.md, "Input").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "CliRun.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::test {
namespace {

constexpr int kWidth = 96;
constexpr int kHeight = 72;

std::unique_ptr<scene::Renderer> rendererNamed(const std::string& name) {
  if (name == "gl") return std::make_unique<gl_reference::GlRenderer>();
  return std::make_unique<software::SoftwareRenderer>(
      name == "oracle" ? software::Precision::Double : software::Precision::Float);
}

// The default scene at kWidth x kHeight, as `render --size` renders it.
core::Image renderDefault(const std::string& name) {
  scene::Scene s = scene::defaultScene();
  scene::setImageSize(s, kWidth, kHeight);
  auto renderer = rendererNamed(name);
  renderer->prepare(s, {});
  return renderer->render();
}

void expectSameImage(const core::Image& back, const core::Image& image) {
  ASSERT_EQ(back.width, image.width);
  ASSERT_EQ(back.height, image.height);
  EXPECT_EQ(back.primitive, image.primitive);
  ASSERT_EQ(back.rgba.size(), image.rgba.size());
  EXPECT_EQ(std::memcmp(back.rgba.data(), image.rgba.data(), image.rgba.size() * sizeof(float)), 0);
}

class ExrTriangleIds : public ::testing::TestWithParam<std::string> {};

TEST_P(ExrTriangleIds, RendersIdsSurviveAnExrRoundTripBitExact) {
  const core::Image image = renderDefault(GetParam());
  ASSERT_EQ(image.primitive.size(), static_cast<std::size_t>(kWidth) * kHeight);
  // Both background and several triangles, so the test sees the encoding of each.
  EXPECT_GT(std::count(image.primitive.begin(), image.primitive.end(), -1), 0);
  EXPECT_GT(*std::max_element(image.primitive.begin(), image.primitive.end()), 100);
  TempDir dir;
  compare::writeImage(dir.file("ids.exr"), image);
  expectSameImage(compare::readImage(dir.file("ids.exr")), image);
}

TEST_P(ExrTriangleIds, RenderCommandWritesTheRenderersIds) {
  TempDir dir;
  const CliResult r = runPhongdiff("render --renderer " + GetParam() + " --size 96x72 -o '" +
                                   dir.file("out.exr") + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectSameImage(compare::readImage(dir.file("out.exr")), renderDefault(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(EachRenderer, ExrTriangleIds,
                         ::testing::Values("software", "gl", "oracle"));

}  // namespace
}  // namespace phongdiff::test
