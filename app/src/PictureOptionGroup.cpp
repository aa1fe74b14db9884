#include "PictureOptionGroup.hpp"

#include <charconv>
#include <vector>

#include "OptionParsing.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::app {

void PictureOptionGroup::addTo(CLI::App& cmd) {
  cmd.add_option("--colormap", colormap_, "heatmap colours: magma | viridis | turbo")
      ->capture_default_str();
  cmd.add_option("--scale", scale_, "heatmap scale: log | linear")->capture_default_str();
  cropOption_ = cmd.add_option("--crop", crop_, "pictures of the region X,Y,W,H only");
  zoomOption_ = cmd.add_option("--zoom", zoom_, "enlarge the pictures K times (1..64)")
                    ->check(CLI::Range(1, compare::kMaxZoom));
}

compare::Crop parseCrop(const std::string& s) {
  std::vector<int> v;
  const char* p = s.data();
  const char* end = s.data() + s.size();
  while (p < end && v.size() < 5) {
    int x = 0;
    const auto [next, ec] = std::from_chars(p, end, x);
    if (ec != std::errc() || next == p) break;
    v.push_back(x);
    p = next;
    if (p == end) break;
    if (*p != ',') break;
    ++p;
  }
  if (p != end || v.size() != 4 || v[0] < 0 || v[1] < 0 || v[2] < 1 || v[3] < 1)
    throw core::InputError("--crop: expected X,Y,W,H (X, Y >= 0; W, H >= 1), got '" + shortText(s) +
                           "'");
  return {v[0], v[1], v[2], v[3]};
}

compare::HeatmapOptions PictureOptionGroup::options() const {
  compare::HeatmapOptions o;
  const auto map = compare::colormapFromName(colormap_);
  if (!map)
    throw core::InputError("--colormap: expected magma, viridis or turbo, got '" +
                           shortText(colormap_) + "'");
  o.colormap = *map;
  if (scale_ != "log" && scale_ != "linear")
    throw core::InputError("--scale: expected log or linear, got '" + shortText(scale_) + "'");
  o.log = scale_ == "log";
  if (cropOption_ && cropOption_->count() > 0) o.crop = parseCrop(crop_);
  if (zoomOption_ && zoomOption_->count() > 0) o.zoom = zoom_;
  return o;
}

}  // namespace phongdiff::app
