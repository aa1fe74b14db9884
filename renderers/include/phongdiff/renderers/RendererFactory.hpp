#pragma once
// Makes a renderer of any kind, and says how much memory one render by it holds: the one
// place that knows every renderer (docs/architecture.md).
#include <cstdint>
#include <memory>
#include <string>

#include "phongdiff/gl_reference/GlOptions.hpp"
#include "phongdiff/scene/Renderer.hpp"
#include "phongdiff/scene/RendererKind.hpp"

namespace phongdiff::renderers {

// A GL renderer runs on `backend` "llvmpipe" or "softpipe" (the other kinds ignore it),
// on the platform and device of `gl` (whose backend is replaced). Throws
// gl_reference::GlError when GL cannot run here, std::logic_error for another backend word
// (the front ends check the word first).
std::unique_ptr<scene::Renderer> makeRenderer(scene::RendererKind kind, const std::string& backend,
                                              gl_reference::GlOptions gl = {});

// The peak memory one render of `scene` by a renderer of `kind` holds (the scene excluded).
std::uint64_t rendererMemoryNeed(scene::RendererKind kind, const scene::Scene& scene);

// Whether `word` names a GL driver: "llvmpipe" or "softpipe".
bool isGlBackend(const std::string& word);

}  // namespace phongdiff::renderers
