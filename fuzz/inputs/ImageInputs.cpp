// The image readers of compare (PNG and EXR): what `phongdiff compare A B` reads.
#include <optional>
#include <string>
#include <string_view>

#include "FuzzInputs.hpp"
#include "PngCodec.hpp"
#include "PngFastDecoder.hpp"
#include "Promises.hpp"
#include "Scratch.hpp"
#include "phongdiff/compare/ByteImage.hpp"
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

// The fast path (PngFastDecoder.hpp) against libpng on the same bytes: where it takes a file,
// libpng gives the same floats and so do the bytes it keeps (ByteImage). The one allowed
// difference: libdeflate takes a few DEFLATE streams that zlib refuses (a single-codeword
// Huffman code used through codeword 1, among others); libpng then names zlib's complaint.
void checkFastPath(Bytes data) {
  const std::string_view bytes(reinterpret_cast<const char*>(data.data()), data.size());
  std::optional<core::Image> fast;
  std::optional<compare::ByteImage> asBytes;
  try {
    fast = compare::decodePngFast(bytes, "image.png");
    asBytes = compare::decodePngFastBytes(bytes, "image.png");
  } catch (const core::InputError&) {
    return;  // the memory budget, asked before either decodes
  }
  if (fast.has_value() != asBytes.has_value())
    throw BrokenPromise("image.png: the fast path took the file as floats or as bytes only");
  if (!fast) return;
  core::Image ref;
  try {
    ref = compare::decodePngWithLibpng(bytes, "image.png");
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    for (const char* zlib :
         {"invalid code lengths set", "invalid literal/lengths set", "invalid distances set",
          "invalid bit length repeat", "too many length or distance symbols",
          "invalid literal/length code", "invalid distance code"})
      if (what.find(zlib) != std::string::npos) return;
    throw BrokenPromise("image.png: the fast path took a file libpng refuses: " + what);
  }
  if (ref.width != fast->width || ref.height != fast->height || ref.rgba != fast->rgba ||
      compare::toImage(*asBytes).rgba != ref.rgba)
    throw BrokenPromise("image.png: the fast path's pixels differ from libpng's");
}

}  // namespace

// PNG samples are integers divided by the format's maximum: always in [0, 1].
Outcome pngReaderInput(Bytes data) {
  checkFastPath(data);
  return readImageFile(data, "image.png", true);
}

Outcome exrReaderInput(Bytes data) {
  return readImageFile(data, "image.exr", false);
}

}  // namespace phongdiff::fuzz
