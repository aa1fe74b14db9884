// The image readers of compare (PNG and EXR): what `phongdiff compare A B` reads.
#include <string>

#include "FuzzInputs.hpp"
#include "Promises.hpp"
#include "Scratch.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::fuzz {

namespace {

Outcome readImageFile(Bytes data, const std::string& name, bool unitRange) {
  const std::string path = writeScratchFile(
      name, std::string_view(reinterpret_cast<const char*>(data.data()), data.size()));
  core::Image image;
  try {
    image = compare::readImage(path);
  } catch (const core::InputError&) {
    return Outcome::kRefused;
  }
  checkImage(image, name, unitRange);
  return Outcome::kAccepted;
}

}  // namespace

// PNG samples are integers divided by the format's maximum: always in [0, 1].
Outcome pngReaderInput(Bytes data) {
  return readImageFile(data, "image.png", true);
}

Outcome exrReaderInput(Bytes data) {
  return readImageFile(data, "image.exr", false);
}

}  // namespace phongdiff::fuzz
