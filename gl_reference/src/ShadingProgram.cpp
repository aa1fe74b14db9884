#include "ShadingProgram.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "ShaderSources.hpp"
#include "phongdiff/gl_reference/GlError.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"

namespace phongdiff::gl_reference {

namespace {

std::vector<ShaderStage> stagesFor(scene::Shading shading, bool primitiveIdStage) {
  using namespace shaders;
  std::vector<ShaderStage> stages;
  switch (shading) {
    case scene::Shading::Gouraud:
      stages = {{GL_VERTEX_SHADER, {phong_model, gouraud_vertex}},
                {GL_FRAGMENT_SHADER, {fragment_outputs, gouraud_fragment}}};
      break;
    case scene::Shading::Flat:
      return {{GL_VERTEX_SHADER, {flat_vertex}},
              {GL_GEOMETRY_SHADER, {phong_model, flat_geometry}},
              {GL_FRAGMENT_SHADER, {fragment_outputs, flat_fragment}}};
    case scene::Shading::Phong:
    default:
      stages = {{GL_VERTEX_SHADER, {phong_vertex}},
                {GL_FRAGMENT_SHADER, {phong_model, fragment_outputs, phong_fragment}}};
      break;
  }
  if (primitiveIdStage) stages.push_back({GL_GEOMETRY_SHADER, {primitive_id_geometry}});
  return stages;
}

}  // namespace

std::string shaderDefines(scene::Interpolation interpolation, scene::GlslPow pow) {
  return "#define PHONGDIFF_MAX_LIGHTS " + std::to_string(GlRenderer::maxLights()) + "\n" +
         "#define PHONGDIFF_INTERP " +
         (interpolation == scene::Interpolation::Affine ? "noperspective" : "smooth") + "\n" +
         (pow == scene::GlslPow::Accurate ? "#define PHONGDIFF_ACCURATE_POW 1\n" : "");
}

ShadingProgram::ShadingProgram(scene::Shading shading, scene::Interpolation interpolation,
                               scene::GlslPow pow, bool primitiveIdStage)
    : program_(shaderDefines(interpolation, pow) +
                   (shading == scene::Shading::Gouraud ? "#define PHONGDIFF_GOURAUD 1\n" : ""),
               stagesFor(shading, primitiveIdStage)) {}

void ShadingProgram::use() const {
  program_.use();
  glUniform1i(program_.uniform("uIdMap"), 0);
}

void ShadingProgram::setFrame(const glm::mat4& mvp, const glm::vec3& eye) const {
  glUniformMatrix4fv(program_.uniform("uMVP"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform3fv(program_.uniform("uEye"), 1, glm::value_ptr(eye));
}

void ShadingProgram::setObject(const scene::PhongTerms<float>& terms) const {
  const int count = static_cast<int>(terms.lights.size());
  if (count > GlRenderer::maxLights()) {
    throw GlError("the GL reference holds at most " + std::to_string(GlRenderer::maxLights()) +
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
  for (int i = 0; i < count; ++i) {
    const scene::PhongLight<float>& light = terms.lights[static_cast<std::size_t>(i)];
    // Built with append, not operator+ on a literal (GCC 12 -Wrestrict false positive).
    const auto name = [i](const char* array) {
      std::string n(array);
      n.append(1, '[').append(std::to_string(i)).append(1, ']');
      return n;
    };
    glUniform3fv(program_.uniform(name("uLightPosition").c_str()), 1,
                 glm::value_ptr(light.position));
    glUniform3fv(program_.uniform(name("uLightIntensity").c_str()), 1,
                 glm::value_ptr(light.intensity));
    glUniform3fv(program_.uniform(name("uLightAttenuation").c_str()), 1,
                 glm::value_ptr(light.attenuation));
  }
}

void ShadingProgram::setIdOffset(int offset) const {
  glUniform1i(program_.uniform("uUseIdMap"), 0);
  glUniform1i(program_.uniform("uIdOffset"), offset);
}

void ShadingProgram::setIdMapBase(int base) const {
  glUniform1i(program_.uniform("uUseIdMap"), 1);
  glUniform1i(program_.uniform("uIdMapBase"), base);
}

}  // namespace phongdiff::gl_reference
