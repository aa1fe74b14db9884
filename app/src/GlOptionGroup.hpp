#pragma once
// --gl-platform and --gl-device, on every command that draws with GL (docs/cli.md); the
// words are gl_reference's (GlOptions.hpp), and so is what an unset option comes to.
#include <string>

#include <CLI/CLI.hpp>

#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::app {

class GlOptionGroup {
 public:
  void addTo(CLI::App& cmd);
  // After the parse: the options given (unset ones stay unset: PHONGDIFF_GL_PLATFORM,
  // PHONGDIFF_GL_DEVICE, then auto and the software device). Throws core::InputError
  // naming the option.
  gl_reference::GlOptions apply() const;

 private:
  std::string platform_, device_;
  CLI::Option* platformOption_ = nullptr;
  CLI::Option* deviceOption_ = nullptr;
};

// The words that give `gl` again ("" when both are unset), for a printed command line.
std::string glOptionWords(const gl_reference::GlOptions& gl);

}  // namespace phongdiff::app
