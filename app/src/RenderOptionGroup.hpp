#pragma once
// The render options (docs/cli.md): --shader, --terms, --interp, --visibility, --planes,
// --coordinates, --glsl-pow, --backend, --gl-platform, --gl-device, --threads, --size, --view
// and --scene-out, shared by render, compare --scene, check, accuracy, diagnose and explain;
// and --renderer, which render and compare --scene have.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "GlOptionGroup.hpp"
#include "RenderArgs.hpp"

namespace phongdiff::app {

class RenderOptionGroup {
 public:
  // Registers the options, bound to `args` (which must outlive the parse); returns them,
  // in --help's order.
  std::vector<const CLI::Option*> addTo(CLI::App& cmd, RenderArgs& args);
  // After the parse: --terms, --size and --backend checked into `args` (core::InputError
  // naming the option).
  void apply(RenderArgs& args) const;

 private:
  std::string terms_ = "ambient,diffuse,specular";
  std::string size_;
  std::string view_ = "auto";
  CLI::Option* sizeOption_ = nullptr;
  GlOptionGroup gl_;
};

// --renderer software | gl | oracle into `kind` (whose value is the default shown).
CLI::Option* addRendererOption(CLI::App& cmd, scene::RendererKind& kind,
                               const std::string& description);

}  // namespace phongdiff::app
