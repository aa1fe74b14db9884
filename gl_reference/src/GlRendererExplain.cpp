// GlRenderer::explain (docs/explain.md): everything comes from GL, in passes scissored to
// the one pixel. The image's own program gives the value; the same shaders compiled with
// PHONGDIFF_EXPLAIN write interpolants and terms into four more attachments, and with
// PHONGDIFF_PEEL peel the pixel history one fragment per pass in draw order.
#include <stdexcept>

#include "GlContext.hpp"
#include "GlRendererState.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/scene/TermRecorder.hpp"

namespace phongdiff::gl_reference {

namespace {

constexpr int kInterpolants = -2;  // uExplainLight values (shaders/explain_uniforms.glsl)
constexpr int kSums = -1;
constexpr int kExplainAttachments = 4;

glm::vec3 xyz(const std::vector<float>& v) {
  return {v[0], v[1], v[2]};
}

}  // namespace

scene::RendererExplanation GlRenderer::explain(const scene::Scene& world, int x, int y) {
  if (!state_) throw std::logic_error("GlRenderer::explain() called before prepare()");
  State& s = *state_;
  const int w = s.framebuffer->width(), h = s.framebuffer->height();
  if (x < 0 || y < 0 || x >= w || y >= h)
    throw core::InputError("pixel " + std::to_string(x) + "," + std::to_string(y) +
                           ": outside the " + core::sizeText(w, h) + " image");
  context_->makeCurrent();
  if (!s.explainFramebuffer) {
    s.explainFramebuffer.emplace(w, h, kExplainAttachments);
    const bool idStage = context_->needsPrimitiveIdStage();
    const scene::RenderOptions& o = s.options;
    s.recordProgram.emplace(o.shading, o.interpolation, o.glslPow, idStage, ExplainVariant::Record);
    s.weightsProgram.emplace(o.shading, o.interpolation, o.glslPow, idStage,
                             ExplainVariant::Weights);
    s.peelProgram.emplace(o.shading, o.interpolation, o.glslPow, idStage, ExplainVariant::Peel);
  }
  const Framebuffer& fb = *s.explainFramebuffer;
  const int gy = h - 1 - y;  // GL row 0 is the bottom
  const bool zbuffer = s.visibility == scene::Visibility::ZBuffer;
  scene::RendererExplanation e;
  e.renderer = "gl";
  // One pass of program p on target t at the pixel, after setting the explain uniforms.
  const auto pass = [&s, x, gy](const Framebuffer& t, const ShadingProgram& p, bool depthTest,
                                int light, int vertex, int peelAfter) {
    t.bind();
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, gy, 1, 1);
    t.clear(s.background);
    p.use();
    p.setExplain(light, vertex, peelAfter);
    s.draw(p, depthTest);
    Framebuffer::Pixel out = t.readPixel(x, gy);
    glDisable(GL_SCISSOR_TEST);
    checkGl("explain pass");
    return out;
  };

  // The value: the image's own program and target, as render() draws them.
  const Framebuffer::Pixel image = pass(*s.framebuffer, *s.program, zbuffer, kInterpolants, 0, -1);
  e.value = {image.color[0], image.color[1], image.color[2], image.color[3]};

  // The history: each peel pass finds the first fragment drawn after the last one found.
  std::size_t triangles = 0;
  for (const auto& mesh : s.meshes) triangles += mesh->triangleCount();
  int after = -1;
  for (std::size_t n = 0; n <= triangles; ++n) {
    const Framebuffer::Pixel f = pass(fb, *s.peelProgram, true, kInterpolants, 0, after);
    if (f.triangle < 0) break;
    e.history.push_back({f.triangle, f.explain[0][0]});
    after = static_cast<int>(f.explain[0][1]);
  }
  if (image.triangle < 0) return e;

  e.covered = true;
  e.triangle = image.triangle;
  for (std::size_t i = 0; i < e.history.size(); ++i)
    if (e.history[i].triangle == image.triangle && (e.winner < 0 || !zbuffer))
      e.winner = static_cast<int>(i);
  e.why = zbuffer ? "z-buffer: the smallest depth (LESS: a tie keeps the first drawn)"
                  : "painter's order: the last drawn (no depth test)";
  std::size_t object = 0;
  while (object + 1 < s.meshes.size() && image.triangle >= s.idOffsets[object + 1]) ++object;
  const scene::Mesh& mesh = world.objects[object].mesh;
  const glm::uvec3 idx =
      mesh.triangles[static_cast<std::size_t>(image.triangle - s.idOffsets[object])];
  e.object = static_cast<int>(object);
  e.objectName = world.objects[object].name;
  e.vertices = {idx.x, idx.y, idx.z};

  const ShadingProgram& record = *s.recordProgram;
  const Framebuffer::Pixel r = pass(fb, record, zbuffer, kInterpolants, 0, -1);
  if (r.triangle != image.triangle || r.color != image.color)
    e.notes.push_back(
        "the explain variant of the shaders drew another value here than the "
        "image's program; its interpolants and terms may not be the image's");
  e.depth = r.explain[0][3];
  const ShadingProgram& weights = *s.weightsProgram;
  const Framebuffer::Pixel wp = pass(fb, weights, zbuffer, kInterpolants, 0, -1);
  if (wp.triangle != image.triangle)
    e.notes.push_back("the weights variant of the shaders sees another triangle here");
  e.barycentrics = glm::dvec3(xyz(wp.explain[3]));
  e.color = glm::dvec3(xyz(r.explain[2]));
  if (s.options.shading == scene::Shading::Gouraud) {
    glm::dvec3 p(0.0), n(0.0);
    for (int k = 0; k < 3; ++k) {
      p += e.barycentrics[k] * mesh.positions[idx[k]];
      n += e.barycentrics[k] * mesh.normals[idx[k]];
    }
    e.position = p;
    e.normalRaw = n;
    e.normal = glm::length(n) > 0.0 ? n / glm::length(n) : n;
    e.notes.push_back(
        "gouraud: GL runs the model in the vertex shader (terms per vertex below, read back "
        "through the geometry stage); the pixel interpolates their clamped colours. Position "
        "and normal are the barycentric mix of the vertices', for orientation only");
  } else {
    e.position = glm::dvec3(xyz(r.explain[0])) + s.frameOrigin;
    e.normalRaw = glm::dvec3(xyz(r.explain[1]));
    if (s.options.shading == scene::Shading::Flat)
      e.notes.push_back(
          "flat: one colour per triangle, the model at the centroid with the face normal "
          "cross(b - a, c - a) and the mean vertex colour (in the geometry shader)");
  }

  // The terms: one pass for ambient, the sum and N, one per light (gouraud: per vertex).
  const scene::PhongTerms<float>& terms = s.terms[object];
  // Gouraud's vertex terms pass through the weights variant's geometry stage; they are
  // computed in the vertex shader, before it, so the stage does not touch them.
  const ShadingProgram& termsProgram =
      s.options.shading == scene::Shading::Gouraud ? weights : record;
  const auto termsAt = [&](int vertex) {
    scene::ShadingTerms t;
    scene::TermRecorder rec{&t};
    const Framebuffer::Pixel sums = pass(fb, termsProgram, zbuffer, kSums, vertex, -1);
    rec.ambient(xyz(sums.explain[0]));
    if (s.options.shading != scene::Shading::Gouraud) e.normal = glm::dvec3(xyz(sums.explain[2]));
    for (std::size_t i = 0; i < terms.lights.size(); ++i) {
      const Framebuffer::Pixel l = pass(fb, termsProgram, zbuffer, static_cast<int>(i), vertex, -1);
      const std::vector<float>&a = l.explain[0], &b = l.explain[1], &c = l.explain[2];
      if (!(c[3] > 0.0f)) continue;  // not evaluated: the light is on the surface
      rec.light(terms.lights[i], xyz(a), a[3], b[3], c[3], xyz(b), xyz(c));
    }
    rec.unclamped(xyz(sums.explain[1]));
    return t;
  };
  if (s.options.shading == scene::Shading::Gouraud) {
    for (int k = 0; k < 3; ++k) e.vertexTerms.push_back(termsAt(k));
  } else {
    e.terms = termsAt(0);
  }
  return e;
}

}  // namespace phongdiff::gl_reference
