// The image mistakes on tiny hand-made images: values worked out by hand.
#include <gtest/gtest.h>

#include "phongdiff/diagnose/ImageMistakes.hpp"
#include "phongdiff/diagnose/Variant.hpp"
#include "phongdiff/diagnose/VariantSet.hpp"

namespace phongdiff::diagnose {
namespace {

core::Image twoByTwo() {
  core::Image im(2, 2);
  for (int i = 0; i < 4; ++i) {
    float* p = &im.rgba[i * 4];
    p[0] = 0.1f * i;
    p[1] = 0.5f;
    p[2] = 1.0f - 0.1f * i;
    p[3] = i == 0 ? 0.0f : 1.0f;
  }
  im.primitive = {-1, 1, 2, 3};
  return im;
}

TEST(ImageMistakes, MirrorAndFlipMovePixelsCoverageAndIds) {
  core::Image m = twoByTwo();
  mirrorX(m);
  EXPECT_EQ(m.primitive, (std::vector<std::int32_t>{1, -1, 3, 2}));
  EXPECT_FLOAT_EQ(m.pixel(0, 0)[0], 0.1f);
  EXPECT_FLOAT_EQ(m.pixel(1, 0)[3], 0.0f);
  core::Image f = twoByTwo();
  flipY(f);
  EXPECT_EQ(f.primitive, (std::vector<std::int32_t>{2, 3, -1, 1}));
  EXPECT_FLOAT_EQ(f.pixel(0, 1)[3], 0.0f);
}

TEST(ImageMistakes, SwapRbSwapsTheOuterChannels) {
  core::Image im = twoByTwo();
  swapRb(im);
  EXPECT_FLOAT_EQ(im.pixel(1, 1)[0], 0.7f);
  EXPECT_FLOAT_EQ(im.pixel(1, 1)[2], 0.3f);
  EXPECT_FLOAT_EQ(im.pixel(1, 1)[1], 0.5f);
}

TEST(ImageMistakes, WrapTakesTheEightBitValueModulo256) {
  core::Image im(1, 1);
  im.rgba = {1.2f, 0.5f, -0.3f, 1.0f};
  wrapEightBit(im);
  // 1.2 * 255 = 306 -> 306 - 256 = 50; 0.5 * 255 = 127.5 -> 128; negative -> 0.
  EXPECT_FLOAT_EQ(im.rgba[0], 50.0f / 255.0f);
  EXPECT_FLOAT_EQ(im.rgba[1], 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(im.rgba[2], 0.0f);
  core::Image s(1, 1);
  s.rgba = {1.2f, 0.5f, -0.3f, 1.0f};
  saturate(s);
  EXPECT_EQ(s.rgba, (std::vector<float>{1.0f, 0.5f, 0.0f, 1.0f}));
}

TEST(ImageMistakes, GammaIsTheSrgbCurve) {
  core::Image im(1, 1);
  im.rgba = {0.5f, 0.002f, 1.0f, 1.0f};
  gammaEncode(im);
  EXPECT_NEAR(im.rgba[0], 0.735357, 1e-6);  // 1.055 * 0.5^(1/2.4) - 0.055
  EXPECT_NEAR(im.rgba[1], 0.02584, 1e-6);   // 12.92 * 0.002
  EXPECT_NEAR(im.rgba[2], 1.0, 1e-6);
}

TEST(VariantSet, StandardHasEveryMistakeOnceAndCheapPairs) {
  const VariantSet standard = VariantSet::standard();
  const auto& v = standard.variants();
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].name(), "correct");
  for (const Mistake m : allMistakes()) {
    int alone = 0;
    for (const Variant& x : v) alone += x.mistakes() == std::vector<Mistake>{m} ? 1 : 0;
    EXPECT_EQ(alone, 1) << mistakeName(m);
  }
  for (const Variant& x : v) {
    EXPECT_LE(x.complexity(), 2);
    if (x.complexity() == 2) {
      EXPECT_TRUE(isImageMistake(x.mistakes()[0]) || isImageMistake(x.mistakes()[1])) << x.name();
      EXPECT_NE(x.name(), "wrap+gamma");
    }
  }
  EXPECT_EQ(Variant({Mistake::Painter, Mistake::MirrorX}).name(), "mirror_x+painter");
}

TEST(Variant, RenderOptionsOfEachRenderMistake) {
  const scene::RenderOptions phong;
  EXPECT_EQ(Variant({Mistake::OtherShading}).renderOptions(phong).shading, scene::Shading::Gouraud);
  scene::RenderOptions gouraud;
  gouraud.shading = scene::Shading::Gouraud;
  EXPECT_EQ(Variant({Mistake::OtherShading}).renderOptions(gouraud).shading, scene::Shading::Phong);
  EXPECT_FALSE(Variant({Mistake::Wrap}).renderOptions(phong).model.clamp);
  EXPECT_FALSE(Variant({Mistake::SpecularNoGate}).renderOptions(phong).model.specularGate);
  EXPECT_EQ(Variant({Mistake::Blinn}).renderOptions(phong).model.specular,
            scene::Specular::HalfVector);
  EXPECT_EQ(Variant({Mistake::Painter}).renderOptions(phong).visibility,
            scene::Visibility::Painter);
  // Image mistakes share correct's render.
  EXPECT_EQ(Variant({Mistake::MirrorX, Mistake::Gamma}).renderKey(), "correct");
  EXPECT_EQ(Variant({Mistake::MirrorX, Mistake::Painter}).renderKey(), "painter");
}

}  // namespace
}  // namespace phongdiff::diagnose
