#include "phongdiff/compare/PictureRegion.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <algorithm>
#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::compare {

namespace {

std::string cropText(const Crop& c) {
  return std::to_string(c.x) + "," + std::to_string(c.y) + "," + std::to_string(c.width) + "," +
         std::to_string(c.height);
}

}  // namespace

int autoZoom(int width, int height) {
  return std::max(1, 256 / std::max({width, height, 1}));
}

PictureRegion pictureRegion(int width, int height, const std::optional<Crop>& crop,
                            const std::optional<int>& zoom) {
  PictureRegion r{0, 0, width, height, 1};
  if (crop) {
    const Crop& c = *crop;
    // In long arithmetic: x + width must not overflow on its way to the check.
    const bool inside = c.x >= 0 && c.y >= 0 && c.width >= 1 && c.height >= 1 &&
                        long{c.x} + c.width <= width && long{c.y} + c.height <= height;
    if (!inside)
      throw core::InputError("crop " + cropText(c) + " (X,Y,W,H) is not inside the " +
                             core::sizeText(width, height) + " image");
    r = {c.x, c.y, c.width, c.height, 1};
  }
  // The automatic zoom may exceed kMaxZoom (a 1x1 image is drawn 256 times): it is
  // bounded by 256 pixels a side anyway. Only a zoom asked for is checked.
  r.zoom = zoom.value_or(autoZoom(r.width, r.height));
  if (zoom && (r.zoom < 1 || r.zoom > kMaxZoom))
    throw core::InputError("zoom " + std::to_string(r.zoom) + " is not in 1.." +
                           std::to_string(kMaxZoom));
  // Zoom 1 is the image itself, whose size the memory limit has already allowed.
  if (r.zoom > 1 &&
      (long{r.width} * r.zoom > kMaxPictureSide || long{r.height} * r.zoom > kMaxPictureSide))
    throw core::InputError("zoom " + std::to_string(r.zoom) + " of a " +
                           core::sizeText(r.width, r.height) + " region makes a picture above " +
                           std::to_string(kMaxPictureSide) + " pixels a side");
  if (r.zoom > 1) {
    // The largest picture is the strip, A | B | heatmap: about 3 W K + 230 by H K + 44
    // pixels, each held as 8-bit BGR, as float RGBA and once more while encoded.
    const std::uint64_t w = 3 * std::uint64_t(r.width) * r.zoom + 230;
    const std::uint64_t h = std::max<std::uint64_t>(std::uint64_t(r.height) * r.zoom, 360) + 44;
    core::MemoryBudget::require(core::MemoryBudget::product(w, h, 3 + 16 + 3),
                                "pictures of a " + core::sizeText(r.width, r.height) +
                                    " region at zoom " + std::to_string(r.zoom));
  }
  return r;
}

}  // namespace phongdiff::compare
