#pragma once
#include <stdexcept>
#include <string>

#include "phongdiff/gl_reference/GlBackend.hpp"

namespace phongdiff::renderers {

// The GL driver a backend word names; a word that is not one is a caller's bug.
inline gl_reference::GlBackend glBackendOf(const std::string& word) {
  if (word == "llvmpipe") return gl_reference::GlBackend::Llvmpipe;
  if (word == "softpipe") return gl_reference::GlBackend::Softpipe;
  throw std::logic_error("renderers: unknown GL backend '" + word + "'");
}

}  // namespace phongdiff::renderers
