#include "ImageArrays.hpp"

#include <cstdint>
#include <cstring>
#include <limits>

#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace py = pybind11;

namespace phongdiff::python {

namespace {

// The largest side accepted: the command line's images are bounded by the same budget,
// and no side of a real image comes near it.
constexpr py::ssize_t kMaxSide = 1 << 16;

struct Layout {
  int width = 0, height = 0, channels = 0;
};

Layout layoutOf(const py::array& a, const std::string& what) {
  const std::string got = "got " + std::to_string(a.ndim()) + " dimensions";
  if (a.ndim() != 2 && a.ndim() != 3)
    throw core::InputError(what + ": expected an HxW, HxWx3 or HxWx4 array, " + got);
  const py::ssize_t h = a.shape(0), w = a.shape(1), c = a.ndim() == 3 ? a.shape(2) : 1;
  if (c != 1 && c != 3 && c != 4)
    throw core::InputError(what + ": expected 3 or 4 channels in the last dimension, got " +
                           std::to_string(c));
  if (h <= 0 || w <= 0)
    throw core::InputError(what + ": expected a non-empty image, got " + std::to_string(h) + "x" +
                           std::to_string(w));
  if (h > kMaxSide || w > kMaxSide)
    throw core::InputError(what + ": " + std::to_string(w) + "x" + std::to_string(h) +
                           " is larger than " + std::to_string(kMaxSide) + " pixels a side");
  return {static_cast<int>(w), static_cast<int>(h), static_cast<int>(c)};
}

// Element (y, x, c) of any strided array, as double; channel c of a grey image is its value.
template <typename T>
double at(const py::array& a, int y, int x, int c, int channels) {
  const auto* base = static_cast<const char*>(a.data());
  py::ssize_t off = y * a.strides(0) + x * a.strides(1);
  if (channels > 1) off += c * a.strides(2);
  T v;
  std::memcpy(&v, base + off, sizeof(T));
  return static_cast<double>(v);
}

template <typename T>
void fill(const py::array& a, const Layout& l, core::Image& out, double scale) {
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.width; ++x) {
      float* p = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const double v = at<T>(a, y, x, l.channels == 1 ? 0 : c, l.channels);
        p[c] = static_cast<float>(v / scale);
      }
      p[3] = l.channels == 4 ? static_cast<float>(at<T>(a, y, x, 3, l.channels) / scale) : 1.0f;
    }
}

// Bytes go through the library's ByteImage conversion: the floats a PNG file gives.
core::Image fromBytes(const py::array& a, const Layout& l) {
  compare::ByteImage b{l.width, l.height,
                       std::vector<std::uint8_t>(static_cast<std::size_t>(l.width) * l.height * 4)};
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.width; ++x) {
      std::uint8_t* p = &b.rgba[(static_cast<std::size_t>(y) * l.width + x) * 4];
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(
            at<std::uint8_t>(a, y, x, l.channels == 1 ? 0 : c, l.channels));
      p[3] = l.channels == 4 ? static_cast<std::uint8_t>(at<std::uint8_t>(a, y, x, 3, l.channels))
                             : 255;
    }
  return compare::toImage(b);
}

}  // namespace

core::Image imageFromArray(const py::handle& handle, const std::string& what) {
  if (!py::isinstance<py::array>(handle))
    throw core::InputError(what + ": expected a numpy array or an image file path, got " +
                           py::str(py::type::of(handle).attr("__name__")).cast<std::string>());
  const auto a = py::reinterpret_borrow<py::array>(handle);
  const Layout l = layoutOf(a, what);
  core::MemoryBudget::require(compare::imageNeed(l.width, l.height),
                              what + " (" + core::sizeText(l.width, l.height) + ")");
  const py::dtype dt = a.dtype();
  const char kind = dt.kind();
  const auto size = dt.itemsize();
  const bool native = dt.attr("isnative").cast<bool>();
  if (native && kind == 'u' && size == 1) return fromBytes(a, l);
  core::Image out(l.width, l.height);
  if (native && kind == 'u' && size == 2)
    fill<std::uint16_t>(a, l, out, 65535.0);
  else if (native && kind == 'f' && size == 4)
    fill<float>(a, l, out, 1.0);
  else if (native && kind == 'f' && size == 8)
    fill<double>(a, l, out, 1.0);
  else
    throw core::InputError(what +
                           ": expected dtype uint8, uint16, float32 or float64 in the "
                           "machine's byte order, got " +
                           dt.attr("name").cast<std::string>() + (native ? "" : " (byte-swapped)"));
  return out;
}

py::array_t<float> arrayFromImage(const core::Image& image) {
  py::array_t<float> out({image.height, image.width, 4});
  std::memcpy(out.mutable_data(), image.rgba.data(), image.rgba.size() * sizeof(float));
  return out;
}

py::array_t<std::int32_t> idsFromImage(const core::Image& image) {
  py::array_t<std::int32_t> out({image.height, image.width});
  std::memcpy(out.mutable_data(), image.primitive.data(),
              image.primitive.size() * sizeof(std::int32_t));
  return out;
}

}  // namespace phongdiff::python
