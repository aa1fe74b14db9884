#include "PngCodec.hpp"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "HugePages.hpp"
#include "PngFastDecoder.hpp"
#include "Printable.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::compare {

namespace {

// What libpng's callbacks share with us. Plain data only: libpng's errors longjmp
// across the functions below, which therefore hold no object with a destructor.
struct PngState {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char message[256] = {};
};

void onError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // the user sees only our line

void readBytes(png_structp png, png_bytep out, png_size_t n) {
  auto* state = static_cast<PngState*>(png_get_io_ptr(png));
  if (n > state->size - state->pos) png_error(png, "file ends early (truncated?)");
  std::memcpy(out, state->data + state->pos, n);
  state->pos += n;
}

struct Layout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bitDepth = 0;          // 8 or 16 after the transforms
  std::size_t rowBytes = 0;  // 4 channels after the transforms
};

// Reads the header and asks libpng for RGBA of 8 or 16 bits. False when libpng failed.
bool readHeader(png_structp png, png_infop info, Layout* layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int colorType = png_get_color_type(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  const bool trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  if (trns) png_set_tRNS_to_alpha(png);
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(png);
  if ((colorType & PNG_COLOR_MASK_ALPHA) == 0 && !trns)
    png_set_add_alpha(png, 0xffff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout->width = png_get_image_width(png, info);
  layout->height = png_get_image_height(png, info);
  layout->bitDepth = png_get_bit_depth(png, info);
  layout->rowBytes = png_get_rowbytes(png, info);
  return true;
}

bool readRows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);  // the chunks after the pixels, up to IEND
  return true;
}

// Frees libpng's structures on every way out.
// libpng reads each chunk other than IDAT whole, allocating what its length field
// claims: a chunk that claims more than the file holds is refused before libpng sees it.
// (IDAT is streamed, and a truncated one is libpng's to report.)
void checkChunkLengths(std::string_view bytes, const std::string& path) {
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  std::size_t at = 8;  // after the signature
  while (at + 8 <= bytes.size()) {
    const std::uint64_t length = u32(at);
    const std::string type(bytes.substr(at + 4, 4));
    const std::uint64_t left = bytes.size() - at - 8;
    if (type == "IEND") return;
    if (length + 4 > left) {
      if (type == "IDAT") return;
      throw core::InputError(path, "byte " + std::to_string(at),
                             "cannot decode image (chunk '" + printable(type, 8) + "' declares " +
                                 std::to_string(length) + " bytes; the file has " +
                                 std::to_string(left) + " left)");
    }
    at += 12 + static_cast<std::size_t>(length);
  }
}

struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

}  // namespace

void requirePngDecodeMemory(std::uint64_t width, std::uint64_t height, int bitDepth,
                            const std::string& path) {
  // The decoded RGBA rows and our float RGBA image, before either is allocated.
  const std::uint64_t bytesPerPixel = bitDepth == 16 ? 8 : 4;
  core::MemoryBudget::require(core::MemoryBudget::product(width, height, bytesPerPixel + 16),
                              "decoding " + std::to_string(width) + "x" + std::to_string(height) +
                                  " pixels (" + std::to_string(bytesPerPixel + 16) + " bytes each)",
                              path);
}

core::Image decodePng(std::string_view bytes, const std::string& path) {
  if (std::optional<core::Image> image = decodePngFast(bytes, path)) return std::move(*image);
  return decodePngWithLibpng(bytes, path);
}

core::Image decodePngWithLibpng(std::string_view bytes, const std::string& path) {
  checkChunkLengths(bytes, path);
  PngState state;
  state.data = reinterpret_cast<const unsigned char*>(bytes.data());
  state.size = bytes.size();
  PngReader reader;
  reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, &onError, &onWarning);
  if (reader.png == nullptr) throw std::bad_alloc();
  reader.info = png_create_info_struct(reader.png);
  if (reader.info == nullptr) throw std::bad_alloc();
  png_set_read_fn(reader.png, &state, &readBytes);
  // No chunk can hold more than the file: without this cap libpng allocates what an
  // ancillary chunk's length field claims (2 GB from a 107-byte file).
  png_set_chunk_malloc_max(reader.png, std::max<std::size_t>(bytes.size(), 1));

  Layout layout;
  if (!readHeader(reader.png, reader.info, &layout))
    throw core::InputError(
        path, "",
        std::string("cannot decode image (libpng: ") + printable(state.message, 200) + ")");
  const std::uint64_t bytesPerPixel = layout.bitDepth == 16 ? 8 : 4;
  if ((layout.bitDepth != 8 && layout.bitDepth != 16) ||
      layout.rowBytes != layout.width * bytesPerPixel)
    throw core::InputError(path, "", "cannot decode image (unexpected layout after expansion)");
  requirePngDecodeMemory(layout.width, layout.height, layout.bitDepth, path);
  std::vector<unsigned char> pixels;
  resizeWithHugePages(pixels, static_cast<std::size_t>(layout.height) * layout.rowBytes);
  std::vector<png_bytep> rows(layout.height);
  for (png_uint_32 y = 0; y < layout.height; ++y) rows[y] = pixels.data() + y * layout.rowBytes;
  if (!readRows(reader.png, rows.data()))
    throw core::InputError(
        path, "",
        std::string("cannot decode image (libpng: ") + printable(state.message, 200) + ")");

  core::Image image;
  image.width = static_cast<int>(layout.width);
  image.height = static_cast<int>(layout.height);
  resizeWithHugePages(image.rgba, static_cast<std::size_t>(layout.width) * layout.height * 4);
  const std::size_t values = image.rgba.size();
  if (layout.bitDepth == 8) {
    for (std::size_t i = 0; i < values; ++i) image.rgba[i] = static_cast<float>(pixels[i] / 255.0);
  } else {
    for (std::size_t i = 0; i < values; ++i)  // big-endian in the file
      image.rgba[i] = static_cast<float>((pixels[2 * i] << 8 | pixels[2 * i + 1]) / 65535.0);
  }
  return image;
}

}  // namespace phongdiff::compare
