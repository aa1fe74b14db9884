#pragma once
// A linked GLSL program. Each stage is the concatenation of its parts after the
// "#version 330 core" line and the variant's #defines.
#include <string>
#include <vector>

#include <glad/gl.h>

namespace phongdiff::gl_reference {

struct ShaderStage {
  GLenum type;                     // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
  std::vector<const char*> parts;  // e.g. {shaders::phong_model, shaders::phong_fragment}
};

class GlProgram {
 public:
  // Throws GlError with the compiler's or linker's log.
  GlProgram(const std::string& defines, const std::vector<ShaderStage>& stages);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  void use() const { glUseProgram(program_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }
  // Binds the uniform block `name` to `binding`; nothing when the program has no such
  // active block (a variant that does not use it).
  void bindUniformBlock(const char* name, GLuint binding) const;

 private:
  GLuint program_ = 0;
};

}  // namespace phongdiff::gl_reference
