#pragma once
// The shading program for one (shading, interpolation) variant and its uniforms:
// per frame the MVP and eye, per object the PhongTerms and the triangle-id base.
#include <string>

#include <glm/glm.hpp>

#include "GlProgram.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::gl_reference {

// The same sources compiled for `phongdiff explain` (shaders/explain_uniforms.glsl):
// Record writes interpolants and terms into attachments 2-4; Weights adds a geometry
// stage for the barycentrics (attachment 5) and gouraud's vertex terms, which on llvmpipe
// moves the varyings by a few ulp, so only those are read from it; Peel peels the pixel
// history (it writes gl_FragDepth, so it never draws an image).
enum class ExplainVariant { None, Record, Weights, Peel };

class ShadingProgram {
 public:
  // primitiveIdStage: add the pass-through geometry stage that softpipe needs for
  // gl_PrimitiveID (shaders/primitive_id_geometry.glsl); flat has its own.
  ShadingProgram(scene::Shading shading, scene::Interpolation interpolation, scene::GlslPow pow,
                 bool primitiveIdStage, ExplainVariant explain = ExplainVariant::None);
  ~ShadingProgram();
  ShadingProgram(const ShadingProgram&) = delete;
  ShadingProgram& operator=(const ShadingProgram&) = delete;

  // Also binds uIdMap to texture unit 0.
  // Also binds the lights' uniform buffer.
  void use() const;
  void setFrame(const glm::mat4& mvp, const glm::vec3& eye) const;
  // Throws GlError when terms has more lights than the shaders hold; uploads the lights
  // into the uniform buffer.
  void setObject(const scene::PhongTerms<float>& terms) const;
  // Triangle ids: offset + gl_PrimitiveID (scene order) ...
  void setIdOffset(int offset) const;
  // ... or uIdMap[base + gl_PrimitiveID] (painter order).
  void setIdMapBase(int base) const;
  // The explain variants' uniforms (shaders/explain_uniforms.glsl).
  void setExplain(int light, int vertex, int peelAfter) const;

 private:
  GlProgram program_;
  GLuint lightBuffer_ = 0;  // the PhongLights block (std140)
};

// Bytes of the PhongLights block for `lights` lights: three vec4 arrays (std140 pads a
// vec3 array element to 16 bytes anyway).
constexpr std::size_t phongLightsBlockBytes(int lights) {
  return 3 * 16 * static_cast<std::size_t>(lights);
}

// The #defines every program is compiled with (also those of GlProbe).
std::string shaderDefines(scene::Interpolation interpolation,
                          scene::GlslPow pow = scene::GlslPow::Builtin);

}  // namespace phongdiff::gl_reference
