#pragma once
// `phongdiff regress SUITE` (docs/regress.md): the options, then report::runRegress with
// the renderers of renderers::makeRenderer.
#include <optional>
#include <string>

#include "Command.hpp"
#include "FlipOptionGroup.hpp"
#include "GlOptionGroup.hpp"
#include "MemoryOption.hpp"
#include "phongdiff/compare/FlipOptions.hpp"

namespace phongdiff::app {

struct RegressArgs {
  std::string suite;
  std::string out = "phongdiff-regress";
  bool update = false;
  bool updateMissing = false;
  std::string shard;  // "I/N" or ""
  std::string caseName;
  gl_reference::GlOptions gl;                // where the GL cases run (--gl-platform, --gl-device)
  std::optional<compare::FlipOptions> flip;  // --flip and its options: ꟻLIP for every case
};

class RegressCommand final : public Command {
 public:
  // `program`: how phongdiff was started (argv[0]), for the update commands it prints.
  explicit RegressCommand(std::string program) : program_(std::move(program)) {}
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  std::string program_;
  RegressArgs args_;
  GlOptionGroup gl_;
  FlipOptionGroup flip_;
  MemoryOption memory_;
};

int runRegress(const RegressArgs& args, const std::string& program);

}  // namespace phongdiff::app
