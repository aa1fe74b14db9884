#include "CvImage.hpp"

#include <cmath>

namespace phongdiff::compare {

namespace {

unsigned char toByte(float v) {
  // Written so that NaN -> 0 and +Inf -> 255.
  const float c = v >= 1.0f ? 1.0f : (v > 0.0f ? v : 0.0f);
  return static_cast<unsigned char>(std::lround(c * 255.0f));
}

}  // namespace

cv::Mat toBgr8(const core::Image& image) {
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y) {
    auto* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      row[x] = cv::Vec3b(toByte(p[2]), toByte(p[1]), toByte(p[0]));
    }
  }
  return bgr;
}

core::Image fromBgr8(const cv::Mat& bgr) {
  core::Image image(bgr.cols, bgr.rows);
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      float* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(row[x][2 - c]) / 255.0f;
      p[3] = 1.0f;
    }
  }
  return image;
}

}  // namespace phongdiff::compare
