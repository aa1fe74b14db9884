#pragma once
// The renderers phongdiff has, by kind, and the one table of the words that name them on
// the command line and in suite files. renderers::makeRenderer makes one; naming one here
// needs no renderer, so report/ and perf/ can speak of them without depending on them.
#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::scene {

// Software: the software rasterizer in float. Gl: GLSL on an OSMesa context. Oracle: the
// software rasterizer in double, the model's ground truth.
enum class RendererKind { Software, Gl, Oracle };

// "software", "gl", "oracle", in the order messages list them.
extern const EnumWords<RendererKind> kRendererKindWords;

// The word of `kind` ("software", "gl" or "oracle").
const std::string& rendererKindName(RendererKind kind);

}  // namespace phongdiff::scene
