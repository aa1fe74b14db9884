#pragma once
// `phongdiff info [--json]`: the GL platforms and devices found here, each with GL_VENDOR,
// GL_RENDERER and GL_VERSION and whether it runs the GL 3.3 core reference
// (gl_reference::surveyGl; docs/gl_reference.md).
#include <string>

#include "Command.hpp"
#include "MemoryOption.hpp"

namespace phongdiff::app {

struct InfoArgs {
  bool json = false;                 // the same as JSON on stdout
  std::string backend = "llvmpipe";  // the driver Mesa's software devices are tried with
};

class InfoCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  InfoArgs args_;
  MemoryOption memory_;
};

int runInfo(const InfoArgs& args);  // 0, whatever it finds

}  // namespace phongdiff::app
