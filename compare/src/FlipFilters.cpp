#include "FlipFilters.hpp"

#include <algorithm>
#include <cmath>

#include "FlipConstants.hpp"
#include "phongdiff/compare/FlipOptions.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::compare {

namespace {

using namespace flipconst;

// a sqrt(pi / b) exp(-pi^2 x^2 / b), and the square root of its amplitude for the two
// Gaussians of the Cz filter, whose separated halves multiply back to it.
float gaussian(float x2, float a, float b) {
  return a * std::sqrt(kPi / b) * std::exp(-kPiSquared * x2 / b);
}
float gaussianRoot(float x2, float a, float b) {
  return std::sqrt(a * std::sqrt(kPi / b)) * std::exp(-kPiSquared * x2 / b);
}

// Three standard deviations of the widest Gaussian of the colour filters.
int spatialRadiusFor(float ppd) {
  float widest = 0.0f;
  for (int c = 0; c < 3; ++c) widest = std::max({widest, kB1[c], kB2[c]});
  return static_cast<int>(std::ceil(3.0f * std::sqrt(widest / (2.0f * kPiSquared)) * ppd));
}

void setColourFilters(FlipFilters& f, float ppd) {
  f.spatialRadius = spatialRadiusFor(ppd);
  const int taps = 2 * f.spatialRadius + 1;
  const float step = 1.0f / ppd;  // degrees per pixel
  for (auto* v : {&f.y, &f.cx, &f.cz1, &f.cz2}) v->resize(static_cast<std::size_t>(taps));
  float sumY = 0.0f, sumCx = 0.0f, sumCz1 = 0.0f, sumCz2 = 0.0f;
  for (int k = 0; k < taps; ++k) {
    const float x = static_cast<float>(k - f.spatialRadius) * step;
    const float x2 = x * x;
    const auto i = static_cast<std::size_t>(k);
    f.y[i] = gaussian(x2, kA1[0], kB1[0]);
    f.cx[i] = gaussian(x2, kA1[1], kB1[1]);
    f.cz1[i] = gaussianRoot(x2, kA1[2], kB1[2]);
    f.cz2[i] = gaussianRoot(x2, kA2[2], kB2[2]);
    sumY += f.y[i];
    sumCx += f.cx[i];
    sumCz1 += f.cz1[i];
    sumCz2 += f.cz2[i];
  }
  // Y and Cx sum to 1; the two Cz halves together give a 2D filter summing to 1.
  const float normY = 1.0f / sumY, normCx = 1.0f / sumCx;
  const float normCz = 1.0f / std::sqrt(sumCz1 * sumCz1 + sumCz2 * sumCz2);
  for (std::size_t i = 0; i < f.y.size(); ++i) {
    f.y[i] *= normY;
    f.cx[i] *= normCx;
    f.cz1[i] *= normCz;
    f.cz2[i] *= normCz;
  }
}

void setFeatureFilters(FlipFilters& f, float ppd) {
  const float sigma = 0.5f * kW * ppd;
  f.featureRadius = static_cast<int>(std::ceil(3.0f * sigma));
  const int taps = 2 * f.featureRadius + 1;
  for (auto* v : {&f.gauss, &f.edge, &f.point}) v->resize(static_cast<std::size_t>(taps));
  float sum = 0.0f, edgePositive = 0.0f, edgeNegative = 0.0f, pointPositive = 0.0f,
        pointNegative = 0.0f;
  for (int k = 0; k < taps; ++k) {
    const auto x = static_cast<float>(k - f.featureRadius);
    const auto i = static_cast<std::size_t>(k);
    const float g = std::exp(-(x * x) / (2.0f * sigma * sigma));
    const float dg = -x * g;
    const float ddg = (x * x / (sigma * sigma) - 1.0f) * g;
    f.gauss[i] = g;
    f.edge[i] = dg;
    f.point[i] = ddg;
    sum += g;
    (dg > 0.0f ? edgePositive : edgeNegative) += dg > 0.0f ? dg : -dg;
    (ddg > 0.0f ? pointPositive : pointNegative) += ddg > 0.0f ? ddg : -ddg;
  }
  for (std::size_t i = 0; i < f.gauss.size(); ++i) {
    f.gauss[i] /= sum;
    f.edge[i] /= f.edge[i] > 0.0f ? edgePositive : edgeNegative;
    f.point[i] /= f.point[i] > 0.0f ? pointPositive : pointNegative;
  }
}

}  // namespace

FlipFilters flipFilters(float ppd) {
  if (!std::isfinite(ppd) || ppd < kMinPixelsPerDegree || ppd > kMaxPixelsPerDegree)
    throw core::InputError(
        core::formatText("pixels per degree: expected a finite number in [%g, %g], got %g",
                         static_cast<double>(kMinPixelsPerDegree),
                         static_cast<double>(kMaxPixelsPerDegree), static_cast<double>(ppd)));
  FlipFilters f;
  setColourFilters(f, ppd);
  setFeatureFilters(f, ppd);
  return f;
}

}  // namespace phongdiff::compare
