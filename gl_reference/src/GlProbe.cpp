#include "phongdiff/gl_reference/GlProbe.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "Framebuffer.hpp"
#include "GlContext.hpp"
#include "GlProgram.hpp"
#include "ShaderSources.hpp"
#include "ShadingProgram.hpp"

namespace phongdiff::gl_reference {

namespace {

// Draws one triangle given in NDC (z = 0, w = 1) with the probe program into fb.
void drawTriangle(const GlProgram& program, const Framebuffer& fb,
                  const std::array<glm::vec2, 3>& ndc) {
  GLuint vertexArray = 0;
  GLuint buffer = 0;
  glGenVertexArrays(1, &vertexArray);
  glBindVertexArray(vertexArray);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof(ndc), ndc.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  fb.bind();
  fb.clear(glm::vec3(0.0f));
  glDisable(GL_DEPTH_TEST);
  program.use();
  glUniform1i(program.uniform("uUseIdMap"), 0);
  glUniform1i(program.uniform("uIdOffset"), 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
  glDeleteBuffers(1, &buffer);
  glDeleteVertexArrays(1, &vertexArray);
  checkGl("GlProbe draw");
}

GlProgram probeProgram(const GlContext& context, const std::string& extraDefines) {
  using namespace shaders;
  std::vector<ShaderStage> stages = {
      {GL_VERTEX_SHADER, {kProbeVertex}},
      {GL_FRAGMENT_SHADER, {kPhongModel, kFragmentOutputs, kProbeFragment}}};
  if (context.needsPrimitiveIdStage()) {
    stages.push_back({GL_GEOMETRY_SHADER, {kPrimitiveIdGeometry}});
  }
  return GlProgram(shaderDefines(scene::Interpolation::Perspective) +
                       "#define PHONGDIFF_PROBE 1\n" + extraDefines,
                   stages);
}

}  // namespace

GlProbe::GlProbe(GlBackend backend) : GlProbe(glOptionsWith(backend)) {}

GlProbe::GlProbe(const GlOptions& options) : context_(makeGlContext(resolveGlOptions(options))) {}
GlProbe::~GlProbe() = default;

std::vector<bool> GlProbe::coverage(int width, int height,
                                    const std::array<glm::dvec2, 3>& window) {
  context_->makeCurrent();
  const Framebuffer fb(width, height);
  const GlProgram program = probeProgram(*context_, "");
  std::array<glm::vec2, 3> ndc;
  for (int k = 0; k < 3; ++k) {
    // Inverse of the viewport transform, in double; exact for positions on a 1/256 grid.
    ndc[k] = glm::vec2(window[k].x / width * 2.0 - 1.0, window[k].y / height * 2.0 - 1.0);
  }
  drawTriangle(program, fb, ndc);
  const std::vector<std::int32_t> ids = fb.readTriangleIds();
  std::vector<bool> covered(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) covered[i] = ids[i] == 0;
  return covered;
}

glm::vec4 GlProbe::evaluate(const std::string& expression, glm::vec4 in) {
  context_->makeCurrent();
  const Framebuffer fb(1, 1);
  const GlProgram program =
      probeProgram(*context_, "#define PHONGDIFF_PROBE_EXPRESSION " + expression + "\n");
  program.use();
  glUniform4fv(program.uniform("uIn"), 1, glm::value_ptr(in));
  drawTriangle(program, fb,
               {glm::vec2(-1.0f, -1.0f), glm::vec2(3.0f, -1.0f), glm::vec2(-1.0f, 3.0f)});
  const std::vector<float> rgba = fb.readColor();
  return {rgba[0], rgba[1], rgba[2], rgba[3]};
}

std::vector<glm::vec4> GlProbe::evaluateMany(const std::string& expression,
                                             const std::vector<glm::vec4>& inputs,
                                             const std::string& functions) {
  if (inputs.empty()) return {};
  context_->makeCurrent();
  // Rows of kRowWidth fragments; the last row is padded with zeros (results dropped).
  constexpr std::size_t kRowWidth = 1024;
  const std::size_t width = std::min(inputs.size(), kRowWidth);
  const std::size_t height = (inputs.size() + width - 1) / width;
  std::vector<glm::vec4> texels(inputs);
  texels.resize(width * height, glm::vec4(0.0f));
  const Framebuffer fb(static_cast<int>(width), static_cast<int>(height));

  struct Texture {  // deleted also when a GL call below throws
    GLuint id = 0;
    Texture() { glGenTextures(1, &id); }
    ~Texture() {
      glDeleteTextures(1, &id);
      glActiveTexture(GL_TEXTURE0);
    }
  } texture;
  // Unit 1: unit 0 is uIdMap's (a buffer sampler; two sampler types on one unit is an error).
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, texture.id);
  // One level and NEAREST: complete without mipmaps; texelFetch does no filtering.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, static_cast<GLsizei>(width),
               static_cast<GLsizei>(height), 0, GL_RGBA, GL_FLOAT, texels.data());
  checkGl("GlProbe input texture");

  // The sampler is declared in the defines (the probe shaders stay untouched); the
  // pixel centre (i + 0.5) truncates to the texel index.
  const GlProgram program =
      probeProgram(*context_,
                   "uniform sampler2D uProbeInputs;\n"
                   "#define probeIn texelFetch(uProbeInputs, ivec2(gl_FragCoord.xy), 0)\n"
                   "#define PHONGDIFF_PROBE_EXPRESSION " +
                       expression + "\n" + functions + "\n");
  program.use();
  glUniform1i(program.uniform("uProbeInputs"), 1);
  drawTriangle(program, fb,
               {glm::vec2(-1.0f, -1.0f), glm::vec2(3.0f, -1.0f), glm::vec2(-1.0f, 3.0f)});
  const std::vector<float> rgba = fb.readColor();

  std::vector<glm::vec4> results(inputs.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    results[i] = glm::vec4(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]);
  }
  return results;
}

std::string GlProbe::glRenderer() const {
  return context_->renderer();
}

}  // namespace phongdiff::gl_reference
