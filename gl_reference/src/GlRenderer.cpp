#include "phongdiff/gl_reference/GlRenderer.hpp"

#include "phongdiff/scene/PreparedFrame.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "GlContext.hpp"
#include "GlRendererState.hpp"

namespace phongdiff::gl_reference {

namespace {

// prepareFrame checked the indices and that normals and colours are absent or one per
// vertex; the shaders need the normals (the software renderer computes missing ones), which
// the loader always gives: a mesh without them is the caller's misuse, not the driver's.
void checkMesh(const scene::Object& object, std::size_t index) {
  const scene::Mesh& m = object.mesh;
  if (m.normals.size() != m.positions.size()) {
    throw std::logic_error("GlRenderer::prepare: object " + std::to_string(index) + " (" +
                           object.name + "): " + std::to_string(m.normals.size()) +
                           " normals for " + std::to_string(m.positions.size()) + " positions");
  }
}

}  // namespace

GlRenderer::GlRenderer(GlBackend backend) : GlRenderer(glOptionsWith(backend)) {}

GlRenderer::GlRenderer(const GlOptions& options)
    : context_(makeGlContext(resolveGlOptions(options))) {
  // GL 3.3 promises only 16 KiB per uniform block; llvmpipe and softpipe give 64 KiB.
  const std::size_t needed = phongLightsBlockBytes(maxLights());
  if (static_cast<std::size_t>(maxUniformBlockBytes()) < needed)
    throw GlError("this GL driver's uniform blocks hold " + std::to_string(maxUniformBlockBytes()) +
                  " bytes; the " + std::to_string(maxLights()) + " lights of the shaders need " +
                  std::to_string(needed));
}

int GlRenderer::maxUniformBlockBytes() const {
  return context_->maxUniformBlockBytes();
}

GlRenderer::~GlRenderer() {
  if (state_) {
    try {
      context_->makeCurrent();  // GL objects are deleted in this context
    } catch (const GlError&) {
    }
    state_.reset();
  }
}

void GlRenderer::prepare(const scene::Scene& world, const scene::RenderOptions& options) {
  // Misuse, not "cannot run here" (GlError): diagnose asks only the software renderer for
  // mistakes, and the loader refuses more lights than the shaders hold.
  if (!(options.model == scene::ModelRules{}))
    throw std::logic_error(
        "GlRenderer::prepare: the GL reference draws the model only, not the mistakes of "
        "ModelRules");
  context_->makeCurrent();
  state_.reset();
  // The frame's camera, lights, terms, ids and order, and the meshes checked
  // (scene::prepareFrame, docs/accuracy.md, appendix B); each mesh is moved as it is
  // uploaded, so that the scene is not copied.
  const scene::PreparedFrame frame = scene::prepareFrame(world, options);
  const scene::Scene& scene = frame.shell;
  auto state = std::make_unique<State>();
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    checkMesh(world.objects[o], o);
    state->terms.push_back(frame.termsOf<float>(o));
    if (state->terms.back().lights.size() > static_cast<std::size_t>(maxLights())) {
      throw std::logic_error("the GL reference holds at most " + std::to_string(maxLights()) +
                             " lights in its shaders; this scene has " +
                             std::to_string(state->terms.back().lights.size()) +
                             " lights that contribute");
    }
    state->idOffsets.push_back(frame.firstPrimitive[o]);
    state->meshes.push_back(std::make_unique<GlMesh>(world.objects[o].mesh, frame.origin));
  }
  // MVP in double, cast to float once (as the software renderer does).
  state->mvp = glm::mat4(frame.mvp);
  state->eye = glm::vec3(scene.camera.eye);
  state->background = glm::vec3(scene.image.background);
  state->visibility = options.visibility;
  state->options = options;
  state->frameOrigin = frame.origin;
  state->framebuffer.emplace(scene.image.width, scene.image.height);
  state->program.emplace(options.shading, options.interpolation, options.glslPow,
                         context_->needsPrimitiveIdStage());
  if (options.visibility == scene::Visibility::Painter)
    state->preparePainter(world, frame.painterOrder);
  checkGl("GlRenderer::prepare");
  state_ = std::move(state);
}

void GlRenderer::State::preparePainter(const scene::Scene& scene,
                                       const std::vector<scene::TriangleRef>& order) {
  std::vector<std::vector<std::uint32_t>> perObject(scene.objects.size());
  std::vector<std::int32_t> idMap;
  idMap.reserve(order.size());
  runs.clear();
  for (std::size_t i = 0; i < order.size(); ++i) {
    const scene::TriangleRef& ref = order[i];
    std::vector<std::uint32_t>& own = perObject[ref.object];
    if (runs.empty() || runs.back().object != ref.object) {
      runs.push_back({ref.object, own.size(), 0, i});
    }
    ++runs.back().count;
    own.push_back(ref.triangle);
    idMap.push_back(idOffsets[ref.object] + static_cast<std::int32_t>(ref.triangle));
  }
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    meshes[o]->setPainterOrder(scene.objects[o].mesh, perObject[o]);
  }
  releaseIdMap();
  glGenBuffers(1, &idMapBuffer);
  glBindBuffer(GL_TEXTURE_BUFFER, idMapBuffer);
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(idMap.size() * sizeof(std::int32_t)),
               idMap.data(), GL_STATIC_DRAW);
  glGenTextures(1, &idMapTexture);
  glBindTexture(GL_TEXTURE_BUFFER, idMapTexture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_R32I, idMapBuffer);
  checkGl("painter order upload");
}

void GlRenderer::State::draw(const ShadingProgram& p, bool depthTest) const {
  p.use();
  p.setFrame(mvp, eye);
  if (depthTest)
    glEnable(GL_DEPTH_TEST);
  else
    glDisable(GL_DEPTH_TEST);  // painter: last drawn wins
  if (visibility == scene::Visibility::Painter) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, idMapTexture);
    std::optional<std::uint32_t> current;
    for (const PainterRun& run : runs) {
      if (current != run.object) p.setObject(terms[run.object]);
      current = run.object;
      p.setIdMapBase(static_cast<int>(run.firstInOrder));
      meshes[run.object]->drawPainter(run.firstInObject, run.count);
    }
  } else {
    for (std::size_t o = 0; o < meshes.size(); ++o) {
      p.setObject(terms[o]);
      p.setIdOffset(idOffsets[o]);
      meshes[o]->draw();
    }
  }
}

core::Image GlRenderer::render() {
  if (!state_) throw std::logic_error("GlRenderer::render() called before prepare()");
  context_->makeCurrent();
  State& s = *state_;
  const Framebuffer& fb = *s.framebuffer;
  fb.bind();
  fb.clear(s.background);
  s.draw(*s.program, s.visibility == scene::Visibility::ZBuffer);
  glFinish();
  checkGl("GlRenderer::render");

  const int w = fb.width();
  const int h = fb.height();
  const std::vector<float> rgba = fb.readColor();
  const std::vector<std::int32_t> ids = fb.readTriangleIds();
  core::Image image(w, h);
  image.primitive.resize(static_cast<std::size_t>(w) * h);
  // GL row 0 is the bottom; the image's row 0 is the top.
  for (int y = 0; y < h; ++y) {
    const std::size_t src = static_cast<std::size_t>(h - 1 - y) * w;
    const std::size_t dst = static_cast<std::size_t>(y) * w;
    std::copy_n(rgba.begin() + static_cast<std::ptrdiff_t>(src * 4), w * 4,
                image.rgba.begin() + static_cast<std::ptrdiff_t>(dst * 4));
    std::copy_n(ids.begin() + static_cast<std::ptrdiff_t>(src), w,
                image.primitive.begin() + static_cast<std::ptrdiff_t>(dst));
  }
  return image;
}

std::string GlRenderer::description() const {
  return glRenderer() + " / " + glVersion();
}
std::string GlRenderer::glRenderer() const {
  return context_->renderer();
}
std::string GlRenderer::glVersion() const {
  return context_->version();
}
const GlContextInfo& GlRenderer::info() const {
  return context_->info();
}
std::vector<std::pair<std::string, std::string>> GlRenderer::provenance() const {
  return context_->info().keys();
}

}  // namespace phongdiff::gl_reference
