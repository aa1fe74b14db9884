#pragma once
// Which part of an image a picture shows (--crop) and how much it is enlarged (--zoom).
#include <optional>

namespace phongdiff::compare {

struct Crop {
  int x = 0, y = 0;           // top-left pixel, row 0 at the top
  int width = 0, height = 0;  // >= 1
};

// Pixels [x, x + width) x [y, y + height) of the image, each drawn as zoom x zoom
// output pixels (nearest neighbour).
struct PictureRegion {
  int x = 0, y = 0, width = 0, height = 0;
  int zoom = 1;
};

constexpr int kMaxZoom = 64;
// Beyond this the picture is no longer a picture of a region but a memory hazard.
constexpr int kMaxPictureSide = 16384;

// The default zoom of a width x height region: max(1, 256 / max(width, height)), so
// that small images and crops stay readable.
int autoZoom(int width, int height);

// The whole image when `crop` is empty; `zoom` defaults to autoZoom of the region.
// Throws core::InputError (one line, naming the image size) when the crop is not
// inside the width x height image, when zoom is not in 1..kMaxZoom, or when zoom > 1
// makes the enlarged region exceed kMaxPictureSide on a side or its pictures need more
// than core::MemoryBudget allows.
PictureRegion pictureRegion(int width, int height, const std::optional<Crop>& crop,
                            const std::optional<int>& zoom);

}  // namespace phongdiff::compare
