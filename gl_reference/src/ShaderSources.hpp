#pragma once
// The GLSL files of gl_reference/shaders/, embedded at build time by
// cmake/EmbedText.cmake (one string per file, named after it). They carry no
// #version line: GlProgram prepends it with the variant's #defines.
namespace phongdiff::gl_reference::shaders {

extern const char* const kPhongModel;
extern const char* const kFragmentOutputs;
extern const char* const kGouraudVertex;
extern const char* const kGouraudFragment;
extern const char* const kPhongVertex;
extern const char* const kPhongFragment;
extern const char* const kPrimitiveIdGeometry;
extern const char* const kFlatVertex;
extern const char* const kFlatGeometry;
extern const char* const kFlatFragment;
extern const char* const kProbeVertex;
extern const char* const kProbeFragment;
extern const char* const kExplainUniforms;

}  // namespace phongdiff::gl_reference::shaders
