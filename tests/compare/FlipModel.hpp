#pragma once
// An independent, deliberately plain ꟻLIP for the tests: LDR-FLIP of two linear RGB images in
// [0, 1] as the papers define it, in double, with every filter applied as a direct 2D sum
// over clamped indices (no separation, no ring, no lanes, no threads). It follows the
// published definitions (Andersson et al. 2020; the reference's separated filters and their
// normalisation) with its own code; compare/src/Flip* must agree with it within a stated bound
// where float can resolve the colour difference at all (expectAgreesWithModel).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare::test {

struct FlipModelFilters {
  int spatialRadius = 0, featureRadius = 0;
  std::vector<double> y, cx, cz1, cz2, gauss, edge, point;
};

inline FlipModelFilters flipModelFilters(double ppd) {
  constexpr double kPi = 3.14159265358979323846;
  FlipModelFilters f;
  // Colour: the contrast sensitivity Gaussians a sqrt(pi / b) exp(-pi^2 x^2 / b), x in degrees;
  // three standard deviations of the widest (b = 0.04).
  f.spatialRadius = static_cast<int>(std::ceil(3.0 * std::sqrt(0.04 / (2.0 * kPi * kPi)) * ppd));
  const auto gaussian = [&](double x, double a, double b) {
    return a * std::sqrt(kPi / b) * std::exp(-kPi * kPi * x * x / b);
  };
  double sy = 0, scx = 0, s1 = 0, s2 = 0;
  for (int k = -f.spatialRadius; k <= f.spatialRadius; ++k) {
    const double x = k / ppd;
    f.y.push_back(gaussian(x, 1.0, 0.0047));
    f.cx.push_back(gaussian(x, 1.0, 0.0053));
    // The blue-yellow filter is the sum of two Gaussians; each is separated into its root.
    f.cz1.push_back(std::sqrt(34.1 * std::sqrt(kPi / 0.04)) * std::exp(-kPi * kPi * x * x / 0.04));
    f.cz2.push_back(std::sqrt(13.5 * std::sqrt(kPi / 0.025)) *
                    std::exp(-kPi * kPi * x * x / 0.025));
    sy += f.y.back();
    scx += f.cx.back();
    s1 += f.cz1.back();
    s2 += f.cz2.back();
  }
  const double sz = std::sqrt(s1 * s1 + s2 * s2);
  for (std::size_t i = 0; i < f.y.size(); ++i) {
    f.y[i] /= sy;
    f.cx[i] /= scx;
    f.cz1[i] /= sz;
    f.cz2[i] /= sz;
  }
  // Features: a Gaussian of sigma 0.082 / 2 degrees and its two derivatives.
  const double sigma = 0.5 * 0.082 * ppd;
  f.featureRadius = static_cast<int>(std::ceil(3.0 * sigma));
  double sg = 0, ep = 0, en = 0, pp = 0, pn = 0;
  for (int k = -f.featureRadius; k <= f.featureRadius; ++k) {
    const double g = std::exp(-k * k / (2.0 * sigma * sigma));
    f.gauss.push_back(g);
    f.edge.push_back(-k * g);
    f.point.push_back((k * k / (sigma * sigma) - 1.0) * g);
    sg += g;
    (f.edge.back() > 0 ? ep : en) += std::abs(f.edge.back());
    (f.point.back() > 0 ? pp : pn) += std::abs(f.point.back());
  }
  for (std::size_t i = 0; i < f.gauss.size(); ++i) {
    f.gauss[i] /= sg;
    f.edge[i] /= f.edge[i] > 0 ? ep : en;
    f.point[i] /= f.point[i] > 0 ? pp : pn;
  }
  return f;
}

// Linear sRGB to CIE XYZ (D65) and back, and the D65 white (the rows of the first sum to it,
// so grey has no chroma).
inline constexpr double kModelRgbToXyz[3][3] = {
    {10135552.0 / 24577794, 8788810.0 / 24577794, 4435075.0 / 24577794},
    {2613072.0 / 12288897, 8788810.0 / 12288897, 887015.0 / 12288897},
    {1425312.0 / 73733382, 8788810.0 / 73733382, 70074185.0 / 73733382}};
inline constexpr double kModelXyzToRgb[3][3] = {{3.241003275, -1.537398934, -0.498615861},
                                                {-0.969224334, 1.875930071, 0.041554224},
                                                {0.055639423, -0.204011202, 1.057148933}};
inline constexpr double kModelWhite[3] = {0.950428545, 1.0, 1.088900371};

// CIELAB with the Hunt adjustment (a*, b* scaled by L / 100) of a linear RGB colour.
inline std::array<double, 3> modelHuntLab(const std::array<double, 3>& rgb) {
  double t[3];
  for (int i = 0; i < 3; ++i) {
    double v = 0;
    for (int j = 0; j < 3; ++j) v += kModelRgbToXyz[i][j] * rgb[j];
    v /= kModelWhite[i];
    constexpr double kDelta = 6.0 / 29.0;
    t[i] = v > kDelta * kDelta * kDelta ? std::cbrt(v) : v / (3 * kDelta * kDelta) + 4.0 / 29.0;
  }
  const double l = 116 * t[1] - 16;
  return {l, 0.01 * l * 500 * (t[0] - t[1]), 0.01 * l * 200 * (t[1] - t[2])};
}

inline double modelHyab(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

// The colour difference remapped to [0, 1]: HyAB^0.7 against cmax (green to blue), the
// share 0.4 of cmax mapped to 0.95.
inline double modelColourError(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  const double cmax = std::pow(modelHyab(modelHuntLab({0, 1, 0}), modelHuntLab({0, 0, 1})), 0.7);
  const double pccmax = 0.4 * cmax;
  const double c = std::pow(modelHyab(p, q), 0.7);
  return c < pccmax ? c * 0.95 / pccmax : 0.95 + (c - pccmax) / (cmax - pccmax) * 0.05;
}

// Per pixel: the error and its colour term alone.
struct FlipModelPixel {
  double error = 0.0, colour = 0.0;
};

// LDR-FLIP of two linear RGB images (alpha ignored, values clamped to [0, 1]).
inline std::vector<FlipModelPixel> flipModel(const core::Image& reference, const core::Image& test,
                                             double ppd) {
  const FlipModelFilters f = flipModelFilters(ppd);
  const int w = reference.width, h = reference.height;
  // Per image: Y, Cx, Cz and the luminance (Y + 16) / 116 per pixel.
  const auto opponent = [&](const core::Image& im) {
    std::vector<std::array<double, 4>> out(static_cast<std::size_t>(w) * h);
    for (std::size_t i = 0; i < out.size(); ++i) {
      double xyz[3];
      for (int r = 0; r < 3; ++r) {
        xyz[r] = 0;
        for (int c = 0; c < 3; ++c)
          xyz[r] += kModelRgbToXyz[r][c] * std::clamp<double>(im.rgba[4 * i + c], 0.0, 1.0);
        xyz[r] /= kModelWhite[r];
      }
      const double y = 116 * xyz[1] - 16;
      out[i] = {y, 500 * (xyz[0] - xyz[1]), 200 * (xyz[1] - xyz[2]), (y + 16) / 116};
    }
    return out;
  };
  const auto ycc = std::array{opponent(reference), opponent(test)};
  const auto at = [&](int img, int x, int y, int channel) {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return ycc[img][static_cast<std::size_t>(y) * w + x][channel];
  };
  const int rs = f.spatialRadius, rf = f.featureRadius;
  std::vector<FlipModelPixel> out(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::array<double, 3> lab[2];
      double edge[2], point[2];
      for (int img = 0; img < 2; ++img) {
        double s[3] = {0, 0, 0};
        for (int j = -rs; j <= rs; ++j)
          for (int i = -rs; i <= rs; ++i) {
            const std::size_t u = static_cast<std::size_t>(i + rs),
                              v = static_cast<std::size_t>(j + rs);
            s[0] += f.y[u] * f.y[v] * at(img, x + i, y + j, 0);
            s[1] += f.cx[u] * f.cx[v] * at(img, x + i, y + j, 1);
            s[2] += (f.cz1[u] * f.cz1[v] + f.cz2[u] * f.cz2[v]) * at(img, x + i, y + j, 2);
          }
        // Back to linear RGB, clamped, and to Hunt-adjusted CIELAB.
        const double yy = (s[0] + 16) / 116;
        const double xyz[3] = {(yy + s[1] / 500) * kModelWhite[0], yy,
                               (yy - s[2] / 200) * kModelWhite[2]};
        std::array<double, 3> rgb;
        for (int r = 0; r < 3; ++r) {
          double v = 0;
          for (int c = 0; c < 3; ++c) v += kModelXyzToRgb[r][c] * xyz[c];
          rgb[static_cast<std::size_t>(r)] = std::clamp(v, 0.0, 1.0);
        }
        lab[img] = modelHuntLab(rgb);
        double dx = 0, dy = 0, ddx = 0, ddy = 0;
        for (int j = -rf; j <= rf; ++j)
          for (int i = -rf; i <= rf; ++i) {
            const std::size_t u = static_cast<std::size_t>(i + rf),
                              v = static_cast<std::size_t>(j + rf);
            const double l = at(img, x + i, y + j, 3);
            dx += f.edge[u] * f.gauss[v] * l;
            dy += f.gauss[u] * f.edge[v] * l;
            ddx += f.point[u] * f.gauss[v] * l;
            ddy += f.gauss[u] * f.point[v] * l;
          }
        edge[img] = std::hypot(dx, dy);
        point[img] = std::hypot(ddx, ddy);
      }
      const double feature = std::sqrt(
          std::max(std::abs(edge[0] - edge[1]), std::abs(point[0] - point[1])) / std::sqrt(2.0));
      const double colour = modelColourError(lab[0], lab[1]);
      out[static_cast<std::size_t>(y) * w + x] = {std::pow(colour, 1.0 - feature), colour};
    }
  return out;
}

// Where the model's colour term is below 0.01 (a HyAB distance below 0.1), float arithmetic,
// ours and the reference's alike, resolves the two filtered colours only to their rounding
// (lightness near 100 has an ulp of 8e-6, and a filter sums 21 taps): the error, that term to
// a power below 1, is 0 or noise there where double gives up to a few 1e-4. Elsewhere the two
// agree within `bound`. Returns how many pixels it compared.
template <class Values>
std::size_t expectAgreesWithModel(const Values& values, const std::vector<FlipModelPixel>& model,
                                  double bound) {
  std::size_t compared = 0;
  for (std::size_t i = 0; i < model.size(); ++i)
    if (model[i].colour >= 0.01) {
      EXPECT_NEAR(values[i], model[i].error, bound) << "pixel " << i;
      ++compared;
    }
  return compared;
}

}  // namespace phongdiff::compare::test
