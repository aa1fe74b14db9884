// psnr A B: the PSNR of image B against image A (PNG or EXR, the same size), in dB, from
// phongdiff's comparison library; "identical" when the two images are the same.
#include <charconv>
#include <cstdio>
#include <exception>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"

namespace compare = phongdiff::compare;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s A B\n", argv[0]);
    return 2;
  }
  try {
    const auto a = compare::readImage(argv[1]);
    const auto b = compare::readImage(argv[2]);
    const auto metrics = compare::compare(a, b, {.ssim = false}).metrics;  // no SSIM: not printed
    if (!metrics.all.psnrDb) {
      std::printf("identical\n");
      return 0;
    }
    // The shortest text that reads back as the same double, as phongdiff's JSON writes it.
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, *metrics.all.psnrDb).ptr;
    std::printf("PSNR %.*s dB\n", static_cast<int>(end - text), text);
    return 0;
  } catch (const phongdiff::core::InputError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "internal error: %s\n", error.what());
    return 4;
  }
}
