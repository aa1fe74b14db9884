#include "GlProgram.hpp"

#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

std::string stageName(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER:
      return "vertex";
    case GL_GEOMETRY_SHADER:
      return "geometry";
    default:
      return "fragment";
  }
}

GLuint compile(const std::string& defines, const ShaderStage& stage) {
  std::string source = "#version 330 core\n" + defines;
  for (const char* part : stage.parts) source += part;
  const GLuint shader = glCreateShader(stage.type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log(4096, '\0');
    GLsizei length = 0;
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), &length, log.data());
    log.resize(static_cast<std::size_t>(length));
    glDeleteShader(shader);
    throw GlError("GLSL " + stageName(stage.type) + " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& defines, const std::vector<ShaderStage>& stages) {
  std::vector<GLuint> shaders;
  try {
    for (const ShaderStage& stage : stages) shaders.push_back(compile(defines, stage));
  } catch (...) {
    for (GLuint s : shaders) glDeleteShader(s);
    throw;
  }
  program_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program_, s);
  glLinkProgram(program_);
  for (GLuint s : shaders) glDeleteShader(s);  // flagged; freed with the program
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log(4096, '\0');
    GLsizei length = 0;
    glGetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), &length, log.data());
    log.resize(static_cast<std::size_t>(length));
    glDeleteProgram(program_);
    throw GlError("GLSL program does not link: " + log);
  }
}

void GlProgram::bindUniformBlock(const char* name, GLuint binding) const {
  const GLuint index = glGetUniformBlockIndex(program_, name);
  if (index != GL_INVALID_INDEX) glUniformBlockBinding(program_, index, binding);
}

GlProgram::~GlProgram() {
  glDeleteProgram(program_);
}

}  // namespace phongdiff::gl_reference
