#pragma once
// The ꟻLIP options of compare, check and regress (docs/flip.md): --flip[=ldr|hdr], --ppd,
// --viewing, --flip-tonemapper, and for compare --flip-map and --flip-values. Any of them, or
// a ꟻLIP limit of the tolerance (--max-flip-mean, --max-flip-max), turns ꟻLIP on.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "phongdiff/compare/FlipOptions.hpp"

namespace phongdiff::app {

struct FlipArgs {
  std::optional<compare::FlipOptions> options;  // empty: no ꟻLIP
  std::string map, values;                      // --flip-map PNG, --flip-values EXR
};

class FlipOptionGroup {
 public:
  // withFiles: --flip-map and --flip-values too (compare; check and regress write the map
  // into their output directory).
  void addTo(CLI::App& cmd, bool withFiles);
  // After the parse; `limits`: the tolerance has a ꟻLIP limit. Throws core::InputError
  // naming the option.
  FlipArgs args(bool limits) const;

 private:
  std::string mode_, ppd_, viewing_, toneMapper_, map_, values_;
  CLI::Option* modeOption_ = nullptr;
  CLI::Option* ppdOption_ = nullptr;
  CLI::Option* viewingOption_ = nullptr;
  CLI::Option* toneMapperOption_ = nullptr;
};

// "D,W,PX" (metres, metres, pixels, each finite and > 0) as pixels per degree.
float parseViewing(const std::string& s);

}  // namespace phongdiff::app
