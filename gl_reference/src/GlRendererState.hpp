#pragma once
// GlRenderer's state after prepare(), shared by GlRenderer.cpp and GlRendererExplain.cpp.
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "Framebuffer.hpp"
#include "GlMesh.hpp"
#include "ShadingProgram.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/PainterOrder.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::gl_reference {

// A maximal run of consecutive painter-order triangles of one object: one draw call.
struct PainterRun {
  std::uint32_t object;
  std::size_t firstInObject;  // into that object's painter index buffer
  std::size_t count;
  std::size_t firstInOrder;  // into the global painter order (and uIdMap)
};

struct GlRenderer::State {
  glm::mat4 mvp{1.0f};
  glm::vec3 eye{0.0f};
  glm::vec3 background{1.0f};
  scene::Visibility visibility = scene::Visibility::ZBuffer;
  scene::RenderOptions options;
  glm::dvec3 frameOrigin{0.0};  // explain reports positions in world space
  std::optional<Framebuffer> framebuffer;
  std::optional<ShadingProgram> program;
  std::vector<std::unique_ptr<GlMesh>> meshes;
  std::vector<scene::PhongTerms<float>> terms;  // per object
  std::vector<int> idOffsets;                   // per object: id of its triangle 0
  std::vector<PainterRun> runs;
  GLuint idMapBuffer = 0;  // painter order -> global triangle id, as a buffer texture
  GLuint idMapTexture = 0;

  void releaseIdMap() {
    if (idMapTexture != 0) glDeleteTextures(1, &idMapTexture);
    if (idMapBuffer != 0) glDeleteBuffers(1, &idMapBuffer);
    idMapTexture = idMapBuffer = 0;
  }
  // explain's target and programs, made on its first call (GlRendererExplain.cpp).
  std::optional<Framebuffer> explainFramebuffer;
  std::optional<ShadingProgram> recordProgram, weightsProgram, peelProgram;

  ~State() { releaseIdMap(); }

  // Every object with program p: in scene order, or in painter order through the id map.
  void draw(const ShadingProgram& p, bool depthTest) const;

  // The painter order: per-object index buffers, the runs and the id map.
  void preparePainter(const scene::Scene& scene, const std::vector<scene::TriangleRef>& order);
};

}  // namespace phongdiff::gl_reference
