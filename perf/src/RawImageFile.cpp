#include "phongdiff/perf/RawImageFile.hpp"

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace phongdiff::perf {

namespace {

template <typename T>
void put(std::ofstream& out, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

template <typename T>
void get(std::ifstream& in, std::vector<T>& v, std::uint64_t limit) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n > limit) throw std::runtime_error("raw image: bad length");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

}  // namespace

void writeRawImage(const std::string& path, const core::Image& image) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const std::int32_t size[2] = {image.width, image.height};
  out.write(reinterpret_cast<const char*>(size), sizeof size);
  put(out, image.rgba);
  put(out, image.primitive);
  if (!out) throw std::runtime_error(path + ": cannot write");
}

core::Image readRawImage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::int32_t size[2] = {0, 0};
  in.read(reinterpret_cast<char*>(size), sizeof size);
  if (!in || size[0] <= 0 || size[1] <= 0) throw std::runtime_error(path + ": not a raw image");
  core::Image image;
  image.width = size[0];
  image.height = size[1];
  const std::uint64_t pixels = static_cast<std::uint64_t>(size[0]) * size[1];
  get(in, image.rgba, 4 * pixels);
  get(in, image.primitive, pixels);
  if (!in || image.rgba.size() != 4 * pixels) throw std::runtime_error(path + ": truncated");
  return image;
}

}  // namespace phongdiff::perf
