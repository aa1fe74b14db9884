#include "FlipOptionGroup.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "OptionParsing.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::app {

void FlipOptionGroup::addTo(CLI::App& cmd, bool withFiles) {
  modeOption_ = cmd.add_option("--flip", mode_,
                               "also NVIDIA's FLIP error (ldr | hdr; default: ldr for two PNGs, "
                               "hdr when either is linear)")
                    ->expected(0, 1);
  ppdOption_ = cmd.add_option("--ppd", ppd_, "FLIP's pixels per degree (default 67.02)");
  viewingOption_ = cmd.add_option(
      "--viewing", viewing_,
      "FLIP's pixels per degree from DISTANCE_M,WIDTH_M,WIDTH_PX (default 0.7,0.7,3840)");
  toneMapperOption_ = cmd.add_option("--flip-tonemapper", toneMapper_,
                                     "HDR-FLIP's tone mapper: aces | hable | reinhard");
  if (!withFiles) return;
  cmd.add_option("--flip-map", map_, "write the FLIP map (magma, with a scale bar) as PNG");
  cmd.add_option("--flip-values", values_, "write the FLIP values as a one-channel float EXR");
}

float parseViewing(const std::string& s) {
  std::vector<double> v;
  const char* p = s.data();
  const char* end = s.data() + s.size();
  while (p < end && v.size() < 4) {
    double x = 0.0;
    const auto [next, ec] = std::from_chars(p, end, x);
    if (ec != std::errc() || next == p) break;
    v.push_back(x);
    p = next;
    if (p == end || *p != ',') break;
    ++p;
  }
  const bool good = p == end && v.size() == 3 && std::all_of(v.begin(), v.end(), [](double x) {
                      return std::isfinite(x) && x > 0.0;
                    });
  if (!good)
    throw core::InputError(
        "--viewing: expected DISTANCE_M,WIDTH_M,WIDTH_PX, three finite numbers > 0, got '" +
        shortText(s) + "'");
  return compare::pixelsPerDegree(static_cast<float>(v[0]), static_cast<float>(v[1]),
                                  static_cast<float>(v[2]));
}

namespace {

// ppd from the option's text, named in the message when it is out of range.
float checkedPpd(double ppd, const char* option, const std::string& text) {
  if (std::isfinite(ppd) && ppd >= compare::kMinPixelsPerDegree &&
      ppd <= compare::kMaxPixelsPerDegree)
    return static_cast<float>(ppd);
  throw core::InputError(core::formatText(
      "%s: expected %s pixels per degree in [%g, %g], got '%s'", option,
      std::string(option) == "--ppd" ? "a finite number of" : "viewing conditions giving",
      static_cast<double>(compare::kMinPixelsPerDegree),
      static_cast<double>(compare::kMaxPixelsPerDegree), shortText(text).c_str()));
}

float parsePpd(const std::string& text) {
  char* end = nullptr;
  const double p = std::strtod(text.c_str(), &end);
  return checkedPpd(text.empty() || end != text.c_str() + text.size() ? NAN : p, "--ppd", text);
}

compare::ToneMapper parseToneMapper(const std::string& s) {
  if (s == "aces") return compare::ToneMapper::Aces;
  if (s == "hable") return compare::ToneMapper::Hable;
  if (s == "reinhard") return compare::ToneMapper::Reinhard;
  throw core::InputError("--flip-tonemapper: expected aces, hable or reinhard, got '" +
                         shortText(s) + "'");
}

}  // namespace

FlipArgs FlipOptionGroup::args(bool limits) const {
  FlipArgs a;
  a.map = map_;
  a.values = values_;
  const bool given = modeOption_->count() > 0;
  const bool ppd = ppdOption_->count() > 0;
  const bool viewing = viewingOption_->count() > 0;
  const bool toneMapper = toneMapperOption_->count() > 0;
  if (!given && !limits && !ppd && !viewing && !toneMapper && a.map.empty() && a.values.empty())
    return a;
  compare::FlipOptions o;
  if (mode_ == "ldr") {
    o.mode = compare::FlipMode::Ldr;
  } else if (mode_ == "hdr") {
    o.mode = compare::FlipMode::Hdr;
  } else if (!mode_.empty()) {
    throw core::InputError("--flip: expected ldr, hdr or no value, got '" + shortText(mode_) +
                           "' (give --flip after the images, or write --flip=hdr)");
  }
  if (ppd && viewing) throw core::InputError("--ppd and --viewing: expected one of them, not both");
  if (ppd) o.ppd = parsePpd(ppd_);
  if (viewing) o.ppd = checkedPpd(parseViewing(viewing_), "--viewing", viewing_);
  if (toneMapper) o.toneMapper = parseToneMapper(toneMapper_);
  a.options = o;
  return a;
}

}  // namespace phongdiff::app
