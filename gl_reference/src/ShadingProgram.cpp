#include "ShadingProgram.hpp"

#include <stdexcept>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "ShaderSources.hpp"
#include "phongdiff/gl_reference/GlError.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"

namespace phongdiff::gl_reference {

namespace {

constexpr GLuint kLightsBinding = 0;  // the uniform buffer binding of PhongLights

std::vector<ShaderStage> shadingStages(scene::Shading shading, bool primitiveIdStage) {
  using namespace shaders;
  std::vector<ShaderStage> stages;
  switch (shading) {
    case scene::Shading::Gouraud:
      stages = {{GL_VERTEX_SHADER, {kPhongModel, kGouraudVertex}},
                {GL_FRAGMENT_SHADER, {kFragmentOutputs, kGouraudFragment}}};
      break;
    case scene::Shading::Flat:
      return {{GL_VERTEX_SHADER, {kFlatVertex}},
              {GL_GEOMETRY_SHADER, {kPhongModel, kFlatGeometry}},
              {GL_FRAGMENT_SHADER, {kFragmentOutputs, kFlatFragment}}};
    case scene::Shading::Phong:
    default:
      stages = {{GL_VERTEX_SHADER, {kPhongVertex}},
                {GL_FRAGMENT_SHADER, {kPhongModel, kFragmentOutputs, kPhongFragment}}};
      break;
  }
  if (primitiveIdStage) stages.push_back({GL_GEOMETRY_SHADER, {kPrimitiveIdGeometry}});
  return stages;
}

// Every stage of an explain variant starts with the explain uniforms; the weights
// variant always has a geometry stage (it makes the barycentrics).
std::vector<ShaderStage> stagesFor(scene::Shading shading, bool primitiveIdStage,
                                   ExplainVariant explain) {
  if (explain == ExplainVariant::None) return shadingStages(shading, primitiveIdStage);
  std::vector<ShaderStage> stages =
      shadingStages(shading, primitiveIdStage || explain == ExplainVariant::Weights);
  for (ShaderStage& stage : stages)
    stage.parts.insert(stage.parts.begin(), shaders::kExplainUniforms);
  return stages;
}

std::string explainDefines(ExplainVariant explain) {
  switch (explain) {
    case ExplainVariant::Record:
      return "#define PHONGDIFF_EXPLAIN 1\n";
    case ExplainVariant::Weights:
      return "#define PHONGDIFF_EXPLAIN 1\n#define PHONGDIFF_EXPLAIN_WEIGHTS 1\n";
    case ExplainVariant::Peel:
      return "#define PHONGDIFF_EXPLAIN 1\n#define PHONGDIFF_PEEL 1\n";
    case ExplainVariant::None:
    default:
      return "";
  }
}

}  // namespace

std::string shaderDefines(scene::Interpolation interpolation, scene::GlslPow pow) {
  return "#define PHONGDIFF_MAX_LIGHTS " + std::to_string(GlRenderer::maxLights()) + "\n" +
         "#define PHONGDIFF_INTERP " +
         (interpolation == scene::Interpolation::Affine
              ? "noperspective\n#define PHONGDIFF_AFFINE 1"
              : "smooth") +
         "\n" + (pow == scene::GlslPow::Accurate ? "#define PHONGDIFF_ACCURATE_POW 1\n" : "");
}

ShadingProgram::ShadingProgram(scene::Shading shading, scene::Interpolation interpolation,
                               scene::GlslPow pow, bool primitiveIdStage, ExplainVariant explain)
    : program_(shaderDefines(interpolation, pow) +
                   (shading == scene::Shading::Gouraud ? "#define PHONGDIFF_GOURAUD 1\n" : "") +
                   explainDefines(explain),
               stagesFor(shading, primitiveIdStage, explain)) {
  program_.bindUniformBlock("PhongLights", kLightsBinding);
  glGenBuffers(1, &lightBuffer_);
  glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_);
  glBufferData(GL_UNIFORM_BUFFER,
               static_cast<GLsizeiptr>(phongLightsBlockBytes(GlRenderer::maxLights())), nullptr,
               GL_DYNAMIC_DRAW);
}

ShadingProgram::~ShadingProgram() {
  glDeleteBuffers(1, &lightBuffer_);
}

void ShadingProgram::use() const {
  program_.use();
  glUniform1i(program_.uniform("uIdMap"), 0);
  glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lightBuffer_);
}

void ShadingProgram::setFrame(const glm::mat4& mvp, const glm::vec3& eye) const {
  glUniformMatrix4fv(program_.uniform("uMVP"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform3fv(program_.uniform("uEye"), 1, glm::value_ptr(eye));
}

void ShadingProgram::setObject(const scene::PhongTerms<float>& terms) const {
  const int count = static_cast<int>(terms.lights.size());
  if (count > GlRenderer::maxLights()) {
    throw std::logic_error("the GL reference holds at most " +
                           std::to_string(GlRenderer::maxLights()) +
                           " lights in its shaders; this scene has " + std::to_string(count) +
                           " lights that contribute");
  }
  glUniform3fv(program_.uniform("uAmbient"), 1, glm::value_ptr(terms.ambient));
  glUniform3fv(program_.uniform("uKd"), 1, glm::value_ptr(terms.kd));
  glUniform3fv(program_.uniform("uKs"), 1, glm::value_ptr(terms.ks));
  glUniform1f(program_.uniform("uN"), terms.n);
  glUniform1i(program_.uniform("uUseAmbient"), terms.useAmbient ? 1 : 0);
  glUniform1i(program_.uniform("uUseDiffuse"), terms.useDiffuse ? 1 : 0);
  glUniform1i(program_.uniform("uUseSpecular"), terms.useSpecular ? 1 : 0);
  glUniform1i(program_.uniform("uLightCount"), count);
  if (count == 0) return;
  // The three std140 arrays, each of maxLights() vec4; only the first `count` are written.
  const std::size_t lights = static_cast<std::size_t>(count);
  std::vector<glm::vec4> block(3 * lights);
  for (std::size_t i = 0; i < lights; ++i) {
    const scene::PhongLight<float>& light = terms.lights[i];
    block[i] = glm::vec4(light.position, 0.0f);
    block[lights + i] = glm::vec4(light.intensity, 0.0f);
    block[2 * lights + i] = glm::vec4(light.attenuation, 0.0f);
  }
  const GLsizeiptr arrayBytes =
      static_cast<GLsizeiptr>(phongLightsBlockBytes(GlRenderer::maxLights()) / 3);
  const GLsizeiptr usedBytes = static_cast<GLsizeiptr>(lights * sizeof(glm::vec4));
  glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_);
  for (GLsizeiptr a = 0; a < 3; ++a)
    glBufferSubData(GL_UNIFORM_BUFFER, a * arrayBytes, usedBytes,
                    block.data() + static_cast<std::size_t>(a) * lights);
}

void ShadingProgram::setIdOffset(int offset) const {
  glUniform1i(program_.uniform("uUseIdMap"), 0);
  glUniform1i(program_.uniform("uIdOffset"), offset);
}

void ShadingProgram::setExplain(int light, int vertex, int peelAfter) const {
  glUniform1i(program_.uniform("uExplainLight"), light);
  glUniform1i(program_.uniform("uExplainVertex"), vertex);
  glUniform1i(program_.uniform("uPeelAfter"), peelAfter);
}

void ShadingProgram::setIdMapBase(int base) const {
  glUniform1i(program_.uniform("uUseIdMap"), 1);
  glUniform1i(program_.uniform("uIdMapBase"), base);
}

}  // namespace phongdiff::gl_reference
