// --interp affine where a triangle reaches behind the eye: llvmpipe's noperspective
// varyings are NaN there (draw's screen-space clip t is not finite), and the fragment
// shaders fall back to the same screen-linear value from perspective-correct varyings.
#include <gtest/gtest.h>

#include <cmath>

#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::gl_reference {
namespace {

long nonFinite(const core::Image& im) {
  long bad = 0;
  for (float v : im.rgba) bad += std::isfinite(v) ? 0 : 1;
  return bad;
}

// Before the fallback: 1672 of 4096 pixels NaN in gouraud at 64 x 64, and exit 0.
TEST(GlAffine, TrianglesCrossingTheEyePlaneRenderFinite) {
  scene::Scene s = scene::loadScene(PHONGDIFF_SOURCE_DIR "/data/hard/near_crossing.json");
  scene::setImageSize(s, 64, 64);
  GlRenderer gl;
  for (scene::Shading shading : {scene::Shading::Gouraud, scene::Shading::Phong}) {
    scene::RenderOptions options;
    options.shading = shading;
    options.interpolation = scene::Interpolation::Affine;
    gl.prepare(s, options);
    const core::Image affine = gl.render();
    EXPECT_EQ(nonFinite(affine), 0) << "shading " << static_cast<int>(shading);
    // The floor covers the lower part of the image in both interpolations.
    options.interpolation = scene::Interpolation::Perspective;
    gl.prepare(s, options);
    const core::Image perspective = gl.render();
    long coveredBoth = 0;
    for (std::size_t i = 3; i < affine.rgba.size(); i += 4)
      coveredBoth += affine.rgba[i] > 0.5f && perspective.rgba[i] > 0.5f ? 1 : 0;
    EXPECT_GT(coveredBoth, 1000);
  }
}

}  // namespace
}  // namespace phongdiff::gl_reference
