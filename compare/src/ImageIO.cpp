#include "phongdiff/compare/ImageIO.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "AtomicWrite.hpp"
#include "CvImage.hpp"
#include "phongdiff/scene/InputError.hpp"

namespace phongdiff::compare {

namespace {

enum class Format { kPng, kExr, kOther };

// By signature, so a misnamed file is still read and a non-image gets a clear message.
Format sniff(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw scene::InputError(path, "", "is a directory, expected a PNG or EXR file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw scene::InputError(path, "", "cannot open file");
  unsigned char magic[8] = {};
  in.read(reinterpret_cast<char*>(magic), sizeof magic);
  const auto got = in.gcount();
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static constexpr unsigned char kExr[4] = {0x76, 0x2f, 0x31, 0x01};
  if (got >= 8 && std::equal(kPng, kPng + 8, magic)) return Format::kPng;
  if (got >= 4 && std::equal(kExr, kExr + 4, magic)) return Format::kExr;
  return Format::kOther;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Any of 1/3/4 channels of depth 8U, 16U or 32F -> RGBA float.
scene::Image toImage(const cv::Mat& mat, const std::string& path) {
  const int channels = mat.channels();
  if (channels != 1 && channels != 3 && channels != 4)
    throw scene::InputError(path, "", "unsupported channel count " + std::to_string(channels));
  double scale = 1.0;
  switch (mat.depth()) {
    case CV_8U:
      scale = 1.0 / 255.0;
      break;
    case CV_16U:
      scale = 1.0 / 65535.0;
      break;
    case CV_32F:
      scale = 1.0;
      break;
    default:
      throw scene::InputError(path, "", "unsupported pixel depth");
  }
  cv::Mat f;
  mat.convertTo(f, CV_MAKETYPE(CV_32F, channels), scale);
  scene::Image image(f.cols, f.rows);
  for (int y = 0; y < f.rows; ++y) {
    const float* row = f.ptr<float>(y);
    for (int x = 0; x < f.cols; ++x) {
      const float* s = row + static_cast<std::ptrdiff_t>(x) * channels;
      float* p = image.pixel(x, y);
      if (channels == 1) {
        p[0] = p[1] = p[2] = s[0];
      } else {
        p[0] = s[2];  // OpenCV is BGR(A)
        p[1] = s[1];
        p[2] = s[0];
      }
      p[3] = channels == 4 ? s[3] : 1.0f;
    }
  }
  return image;
}

void checkImage(const scene::Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("writeImage: empty image");
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::invalid_argument("writeImage: rgba size does not match width x height x 4");
}

cv::Mat toBgra32(const scene::Image& image) {
  cv::Mat bgra(image.height, image.width, CV_32FC4);
  for (int y = 0; y < image.height; ++y) {
    auto* row = bgra.ptr<cv::Vec4f>(y);
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      row[x] = cv::Vec4f(p[2], p[1], p[0], p[3]);
    }
  }
  return bgra;
}

// The EXR encoder writes only to files (imencode would detour through /tmp), so it
// writes the temp file directly.
void writeExr(const std::string& path, const scene::Image& image) {
  const cv::Mat bgra = toBgra32(image);
  writeAtomic(path, [&](const std::string& temp) {
    bool ok = false;
    std::string why = "encoder failed";
    try {
      ok = cv::imwrite(temp, bgra, {cv::IMWRITE_EXR_TYPE, cv::IMWRITE_EXR_TYPE_FLOAT});
    } catch (const cv::Exception& e) {
      why = e.msg;
    }
    if (!ok) throw scene::InputError(path, "", "cannot write: " + why);
  });
}

void writePng(const std::string& path, const scene::Image& image) {
  std::vector<unsigned char> bytes;
  try {
    cv::imencode(".png", toBgr8(image), bytes);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot encode PNG (" + e.msg + ")");
  }
  if (bytes.empty()) throw std::runtime_error(path + ": cannot encode PNG");
  writeFileAtomic(path, bytes);
}

}  // namespace

scene::Image readImage(const std::string& path) {
  const Format format = sniff(path);
  if (format == Format::kOther) throw scene::InputError(path, "", "not a PNG or EXR image");
  if (format == Format::kExr) enableOpenExr();
  cv::Mat mat;
  try {
    mat = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw scene::InputError(path, "", "cannot decode image (" + e.msg + ")");
  }
  if (mat.empty()) throw scene::InputError(path, "", "cannot decode image (corrupt or truncated?)");
  return toImage(mat, path);
}

void writeImage(const std::string& path, const scene::Image& image) {
  const std::string ext = lowerExtension(path);
  if (ext != ".png" && ext != ".exr")
    throw scene::InputError(path, "",
                            "unknown image extension '" + ext + "' (expected .png or .exr)");
  checkImage(image);
  if (ext == ".exr") {
    enableOpenExr();
    writeExr(path, image);
  } else {
    writePng(path, image);
  }
}

}  // namespace phongdiff::compare
