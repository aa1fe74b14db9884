#pragma once
// The GLSL reference renderer on an OpenGL 3.3 core context of OSMesa or EGL (GlOptions),
// drawing into its own FBO: RGBA32F colour, R32I triangle ids, 32-bit float depth.
#include <memory>
#include <string>

#include "phongdiff/gl_reference/GlBackend.hpp"
#include "phongdiff/gl_reference/GlContextInfo.hpp"
#include "phongdiff/gl_reference/GlError.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"
#include "phongdiff/scene/Limits.hpp"
#include "phongdiff/scene/PixelExplanation.hpp"
#include "phongdiff/scene/Renderer.hpp"

namespace phongdiff::gl_reference {

class GlContext;

class GlRenderer final : public scene::Renderer {
 public:
  // Creates the context of resolveGlOptions(options); throws GlError when it cannot run
  // here (the platform not built in, its library missing, no such device, no OpenGL 3.3
  // core), when another backend already runs on that OSMesa or EGL display in this
  // process, or when the driver's uniform blocks cannot hold maxLights() lights; throws
  // core::InputError for a bad PHONGDIFF_GL_PLATFORM or PHONGDIFF_GL_DEVICE.
  explicit GlRenderer(const GlOptions& options = {});
  explicit GlRenderer(GlBackend backend);  // glOptionsWith(backend)
  ~GlRenderer() override;
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Uploads the meshes and compiles the program. Throws std::logic_error (misuse, exit 4)
  // for what the loader never gives: more than maxLights() lights, a mesh without normals,
  // ModelRules other than the model.
  void prepare(const scene::Scene& scene, const scene::RenderOptions& options) override;
  // Draws, glFinish, reads back RGBA32F and triangle ids, flips to row 0 at the top.
  core::Image render() override;
  std::string description() const override;  // GL_RENDERER + " / " + GL_VERSION
  std::vector<std::pair<std::string, std::string>> provenance() const override;  // info().keys()
  // What GL does at image pixel (x, y), row 0 at the top (docs/explain.md): scissored
  // passes of the same shaders compiled with more outputs (GlRendererExplain.cpp).
  // `scene` is the one given to prepare(). Throws core::InputError for a pixel outside
  // the image, std::logic_error before prepare().
  scene::RendererExplanation explain(const scene::Scene& scene, int x, int y);

  std::string glRenderer() const;
  std::string glVersion() const;
  const GlContextInfo& info() const;  // the platform, device and driver strings
  int maxUniformBlockBytes() const;   // the driver's GL_MAX_UNIFORM_BLOCK_SIZE

  // The lights the shaders' uniform block holds: the scene limit, so that every scene
  // the loader accepts renders here.
  static constexpr int maxLights() { return scene::limits::kMaxLights; }

 private:
  struct State;
  std::unique_ptr<GlContext> context_;  // declared first: destroyed after the GL objects
  std::unique_ptr<State> state_;
};

}  // namespace phongdiff::gl_reference
