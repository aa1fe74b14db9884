#include "phongdiff/compare/ComparisonPictures.hpp"

#include "PixelError.hpp"
#include "phongdiff/compare/FlipPictures.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/SignedHeatmap.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/AtomicFile.hpp"

namespace phongdiff::compare {

const std::vector<std::string>& comparisonPictureNames() {
  static const std::vector<std::string> kNames = {"a.png",      "b.png",       "heatmap.png",
                                                  "signed.png", "summary.png", "flip.png"};
  return kNames;
}

void writeComparisonPictures(const core::OutputDirectory& out, const core::Image& a,
                             const core::Image& b, const Comparison& c,
                             const PictureOptions& options) {
  requireSameSize(a, b);
  // A bad crop or zoom fails here, before the first file.
  (void)heatmapLayout(a.width, a.height, options.heatmap);
  const auto image = [&out](const char* name, const core::Image& im) {
    out.write(name, [&im](const std::string& path) { writeImage(path, im); });
  };
  image("a.png", a);
  image("b.png", b);
  out.write("heatmap.png",
            [&](const std::string& path) { writeHeatmap(path, c.errors, options.heatmap); });
  out.write("signed.png", [&](const std::string& path) {
    writeSignedHeatmap(path, c.errors, options.heatmap, options.labels);
  });
  out.write("summary.png", [&](const std::string& path) {
    writeTriptych(path, a, b, c.errors, {options.labels[0], options.labels[1], "|A - B|"},
                  options.heatmap);
  });
  if (c.flip && c.metrics.flip)
    out.write("flip.png", [&](const std::string& path) {
      writeFlipMap(path, *c.flip, *c.metrics.flip, options.heatmap);
    });
}

}  // namespace phongdiff::compare
