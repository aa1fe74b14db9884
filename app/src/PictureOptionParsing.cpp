#include "PictureOptionParsing.hpp"

#include <charconv>
#include <vector>

#include "OptionParsing.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::app {

void addPictureOptions(CLI::App& cmd, PictureWords& w) {
  cmd.add_option("--colormap", w.colormap, "heatmap colours: magma | viridis | turbo")
      ->capture_default_str();
  cmd.add_option("--scale", w.scale, "heatmap scale: log | linear")->capture_default_str();
  w.cropOption = cmd.add_option("--crop", w.crop, "pictures of the region X,Y,W,H only");
  w.zoomOption = cmd.add_option("--zoom", w.zoom, "enlarge the pictures K times (1..64)")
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

compare::HeatmapOptions applyPictureWords(const PictureWords& w) {
  compare::HeatmapOptions o;
  const auto map = compare::colormapFromName(w.colormap);
  if (!map)
    throw core::InputError("--colormap: expected magma, viridis or turbo, got '" +
                           shortText(w.colormap) + "'");
  o.colormap = *map;
  if (w.scale != "log" && w.scale != "linear")
    throw core::InputError("--scale: expected log or linear, got '" + shortText(w.scale) + "'");
  o.log = w.scale == "log";
  if (w.cropOption && w.cropOption->count() > 0) o.crop = parseCrop(w.crop);
  if (w.zoomOption && w.zoomOption->count() > 0) o.zoom = w.zoom;
  return o;
}

}  // namespace phongdiff::app
