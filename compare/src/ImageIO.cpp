#include "phongdiff/compare/ImageIO.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "CvImage.hpp"
#include "ExrCodec.hpp"
#include "MappedFile.hpp"
#include "PngCodec.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::compare {

namespace {

// By signature, so a misnamed file is still read and a non-image gets a clear message.
bool startsWith(std::string_view bytes, const unsigned char* magic, std::size_t n) {
  return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void checkImage(const core::Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("writeImage: empty image");
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::invalid_argument("writeImage: rgba size does not match width x height x 4");
  if (!image.primitive.empty() &&
      image.primitive.size() != static_cast<std::size_t>(image.width) * image.height)
    throw std::invalid_argument("writeImage: primitive size is neither 0 nor width x height");
  if (std::any_of(image.primitive.begin(), image.primitive.end(),
                  [](std::int32_t id) { return id < -1; }))
    throw std::invalid_argument("writeImage: primitive holds an id below -1");
}

// OpenEXR writes only to files, so it writes the temp file directly.
void writeExr(const std::string& path, const core::Image& image) {
  core::writeAtomic(path, [&](const std::string& temp) { encodeExr(image, temp, path); });
}

void writePng(const std::string& path, const core::Image& image) {
  writeBgr8Png(path, toBgr8(image));
}

}  // namespace

void writeBgr8Png(const std::string& path, const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument(path + ": expected a CV_8UC3 picture");
  core::writeFileAtomic(path, encodeBgr8Png(bgr.data, bgr.cols, bgr.rows, bgr.step[0], path));
}

core::Image readImage(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw core::InputError(path, "", "is a directory, expected a PNG or EXR file");
  // The file mapped, not copied (MappedFile.hpp); the decoders read it as memory.
  const MappedFile file(path);
  const std::string_view bytes = file.bytes();
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static constexpr unsigned char kExr[4] = {0x76, 0x2f, 0x31, 0x01};
  if (startsWith(bytes, kPng, sizeof kPng)) return decodePng(bytes, path);
  if (startsWith(bytes, kExr, sizeof kExr)) return decodeExr(bytes, path);
  throw core::InputError(path, "", "not a PNG or EXR image");
}

void writeImage(const std::string& path, const core::Image& image) {
  const std::string ext = lowerExtension(path);
  if (ext != ".png" && ext != ".exr")
    throw core::InputError(path, "",
                           "unknown image extension '" + ext + "' (expected .png or .exr)");
  checkImage(image);
  if (ext == ".exr") {
    writeExr(path, image);
  } else {
    writePng(path, image);
  }
}

}  // namespace phongdiff::compare
