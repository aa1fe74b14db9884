#include "phongdiff/compare/ComparisonSummary.hpp"

#include <algorithm>
#include <cstdio>

#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::compare {

namespace {

using core::formatText;

std::string percent(long part, long whole) {
  return formatText("%.4g%%", whole > 0 ? 100.0 * static_cast<double>(part) / whole : 0.0);
}

// "max 3.4e-05 at (12, 40) G, PSNR 122.90 dB, mean 1.2e-07" of a set with an error.
std::string errorFigures(const Figures& f) {
  std::string text = formatText("max %.3g at (%d, %d) %c", f.max_abs_error, f.max_abs_error_x,
                                f.max_abs_error_y, "RGB"[std::max(f.max_abs_error_channel, 0)]);
  if (f.psnr_db) text += formatText(", PSNR %.2f dB", *f.psnr_db);
  return text + formatText(", mean %.3g", f.mean_abs_error);
}

std::string headline(const Metrics& m) {
  if (m.identical) return formatText("identical images (%ld px compared)", m.all.pixels);
  const Figures& both = m.classes.covered_both;
  if (both.pixels == 0) return "shading error: no pixel is covered in both images";
  if (both.max_abs_error == 0.0)
    return formatText("shading error: none (the %ld px covered in both are equal)", both.pixels);
  return formatText("shading error (%ld px covered in both): %s", both.pixels,
                    errorFigures(both).c_str());
}

std::string coverageLine(const Metrics& m) {
  const long covered = std::max(m.covered_a, m.covered_b);
  return formatText("coverage: %ld px covered in one image only (%s of %ld covered; A %ld, B %ld)",
                    m.all.coverage_mismatch, percent(m.all.coverage_mismatch, covered).c_str(),
                    covered, m.covered_a, m.covered_b);
}

std::string classesLine(const DifferenceClasses& c) {
  const std::string visibility =
      c.ids ? std::to_string(c.visibility.pixels) : std::string("n/a (no triangle ids)");
  std::string text = formatText("by cause: coverage %ld, visibility %s, shading %ld",
                                c.coverage.pixels, visibility.c_str(), c.shading.pixels);
  if (c.shading.pixels > 0) text += formatText(" (max %.3g)", c.shading.max_abs_error);
  return text + formatText(", quantization %ld, background %ld, equal %ld px",
                           c.quantization.pixels, c.background.pixels, c.equal.pixels);
}

std::string sameTriangleLine(const Figures& s) {
  const std::string psnr = s.psnr_db ? formatText("%.2f dB", *s.psnr_db) : std::string("equal");
  return formatText("same triangle: PSNR %s, max error %.3g over %ld px", psnr.c_str(),
                    s.max_abs_error, s.pixels);
}

std::string allLine(const Figures& f) {
  if (f.max_abs_error == 0.0)
    return formatText("all pixels (%ld px): colours equal (MSE 0)", f.pixels);
  return formatText("all pixels (%ld px): %s", f.pixels, errorFigures(f).c_str());
}

std::string signedLine(const Figures& f) {
  const auto share = f.aBrighterShare();
  if (!share) return "signed: no differing pixel";
  return formatText(
      "A brighter in %.3g%% of differing pixels: mean signed error %+.3g (R %+.3g, G "
      "%+.3g, B %+.3g)",
      100.0 * *share, f.mean_signed_error, f.per_channel[0].mean_signed_error,
      f.per_channel[1].mean_signed_error, f.per_channel[2].mean_signed_error);
}

std::string thresholdLine(const Metrics& m) {
  const std::string name =
      m.over_threshold == kHalfStep ? std::string(" (half an 8-bit step)") : std::string();
  return formatText("error above %.3g%s: %ld px (%s)", m.over_threshold, name.c_str(),
                    m.all.over_threshold_pixels,
                    percent(m.all.over_threshold_pixels, m.all.pixels).c_str());
}

}  // namespace

std::vector<std::string> summaryLines(const Comparison& comparison) {
  const Metrics& m = comparison.metrics;
  std::vector<std::string> lines;
  lines.push_back(headline(m));
  lines.push_back(coverageLine(m));
  lines.push_back(classesLine(m.classes));
  if (m.classes.ids) lines.push_back(sameTriangleLine(m.classes.same_triangle));
  lines.push_back(allLine(m.all));
  if (m.percentiles)
    lines.push_back(formatText(
        "per-pixel error percentiles: p50 %.3g, p90 %.3g, p99 %.3g, p99.9 %.3g", m.percentiles->p50,
        m.percentiles->p90, m.percentiles->p99, m.percentiles->p99_9));
  lines.push_back(thresholdLine(m));
  lines.push_back(signedLine(m.all));
  if (m.edge_tolerance_px > 0) {
    const Figures& t = m.tolerant;
    std::string text = formatText("edge tolerance %d px: %ld px excluded; ", m.edge_tolerance_px,
                                  m.excluded_pixels);
    text += t.max_abs_error == 0.0
                ? formatText("the other %ld px have no error", t.pixels)
                : formatText("over the other %ld px: %s", t.pixels, errorFigures(t).c_str());
    lines.push_back(text);
  }
  if (m.ssim) lines.push_back(formatText("SSIM %.6f (1 - SSIM %.3g)", *m.ssim, 1.0 - *m.ssim));
  if (m.all.non_finite > 0)
    lines.push_back(formatText("non-finite pixels: %ld (each NaN/Inf value counted as error 1)",
                               m.all.non_finite));
  if (m.masked_pixels > 0)
    lines.push_back(formatText("masked: %ld px left out of every figure", m.masked_pixels));
  return lines;
}

std::optional<WorstShadingPixel> worstShadingPixel(const Comparison& comparison) {
  const DifferenceClasses& c = comparison.metrics.classes;
  const bool shading = c.shading.pixels > 0 && c.shading.max_abs_error_channel >= 0;
  const Figures& f = shading ? c.shading : c.covered_both;
  if (f.max_abs_error_channel < 0 || !(f.max_abs_error > 0.0)) return std::nullopt;
  return WorstShadingPixel{f.max_abs_error_x, f.max_abs_error_y, f.max_abs_error, shading && c.ids};
}

std::string explainLine(const WorstShadingPixel& p, const std::string& command) {
  return formatText("worst shading pixel (%d, %d), error %.3g: %s", p.x, p.y, p.error,
                    command.c_str());
}

}  // namespace phongdiff::compare
