#pragma once
// The GLSL files of gl_reference/shaders/, embedded at build time by
// gl_reference/cmake/EmbedShaders.cmake (one string per file, named after it). They carry no
// #version line: GlProgram prepends it with the variant's #defines.
namespace phongdiff::gl_reference::shaders {

extern const char* const phong_model;
extern const char* const fragment_outputs;
extern const char* const gouraud_vertex;
extern const char* const gouraud_fragment;
extern const char* const phong_vertex;
extern const char* const phong_fragment;
extern const char* const primitive_id_geometry;
extern const char* const flat_vertex;
extern const char* const flat_geometry;
extern const char* const flat_fragment;
extern const char* const probe_vertex;
extern const char* const probe_fragment;
extern const char* const explain_uniforms;

}  // namespace phongdiff::gl_reference::shaders
