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
  std::string text = formatText("max %.3g at (%d, %d) %c", f.maxAbsError, f.maxAbsErrorX,
                                f.maxAbsErrorY, "RGB"[std::max(f.maxAbsErrorChannel, 0)]);
  if (f.psnrDb) text += formatText(", PSNR %.2f dB", *f.psnrDb);
  return text + formatText(", mean %.3g", f.meanAbsError);
}

std::string headline(const Metrics& m) {
  if (m.identical) return formatText("identical images (%ld px compared)", m.all.pixels);
  const Figures& both = m.classes.coveredBoth;
  if (both.pixels == 0) return "shading error: no pixel is covered in both images";
  if (both.maxAbsError == 0.0)
    return formatText("shading error: none (the %ld px covered in both are equal)", both.pixels);
  return formatText("shading error (%ld px covered in both): %s", both.pixels,
                    errorFigures(both).c_str());
}

std::string coverageLine(const Metrics& m) {
  const long covered = std::max(m.coveredA, m.coveredB);
  return formatText("coverage: %ld px covered in one image only (%s of %ld covered; A %ld, B %ld)",
                    m.all.coverageMismatch, percent(m.all.coverageMismatch, covered).c_str(),
                    covered, m.coveredA, m.coveredB);
}

std::string classesLine(const DifferenceClasses& c) {
  const std::string visibility =
      c.ids ? std::to_string(c.visibility.pixels) : std::string("n/a (no triangle ids)");
  std::string text = formatText("by cause: coverage %ld, visibility %s, shading %ld",
                                c.coverage.pixels, visibility.c_str(), c.shading.pixels);
  if (c.shading.pixels > 0) text += formatText(" (max %.3g)", c.shading.maxAbsError);
  return text + formatText(", quantization %ld, background %ld, equal %ld px",
                           c.quantization.pixels, c.background.pixels, c.equal.pixels);
}

std::string sameTriangleLine(const Figures& s) {
  const std::string psnr = s.psnrDb ? formatText("%.2f dB", *s.psnrDb) : std::string("equal");
  return formatText("same triangle: PSNR %s, max error %.3g over %ld px", psnr.c_str(),
                    s.maxAbsError, s.pixels);
}

std::string allLine(const Figures& f) {
  if (f.maxAbsError == 0.0)
    return formatText("all pixels (%ld px): colours equal (MSE 0)", f.pixels);
  return formatText("all pixels (%ld px): %s", f.pixels, errorFigures(f).c_str());
}

std::string signedLine(const Figures& f) {
  const auto share = f.aBrighterShare();
  if (!share) return "signed: no differing pixel";
  return formatText(
      "A brighter in %.3g%% of differing pixels: mean signed error %+.3g (R %+.3g, G "
      "%+.3g, B %+.3g)",
      100.0 * *share, f.meanSignedError, f.perChannel[0].meanSignedError,
      f.perChannel[1].meanSignedError, f.perChannel[2].meanSignedError);
}

std::string thresholdLine(const Metrics& m) {
  const std::string name =
      m.overThreshold == kHalfStep ? std::string(" (half an 8-bit step)") : std::string();
  return formatText("error above %.3g%s: %ld px (%s)", m.overThreshold, name.c_str(),
                    m.all.overThresholdPixels,
                    percent(m.all.overThresholdPixels, m.all.pixels).c_str());
}

// "ꟻLIP (ldr, 67.02 ppd): mean 0.0123, weighted median 0.2, quartiles 0.1 0.3, max 0.9".
std::string flipLine(const FlipFigures& f) {
  std::string mode = flipModeName(f.mode);
  if (f.exposures) {
    mode += formatText(" %s, ", toneMapperName(f.toneMapper));
    mode += f.exposures->count > 0
                ? formatText("%d exposures %.4g to %.4g", f.exposures->count,
                             static_cast<double>(f.exposures->start),
                             static_cast<double>(f.exposures->stop))
                : std::string("no exposure: the reference's median luminance is not positive");
  }
  return formatText(
      "ꟻLIP (%s, %.2f ppd): mean %.6f, weighted median %.6f, quartiles %.6f %.6f, max %.6f",
      mode.c_str(), static_cast<double>(f.ppd), f.mean, f.weightedMedian, f.weightedQ1,
      f.weightedQ3, f.max);
}

}  // namespace

std::vector<std::string> summaryLines(const Comparison& comparison) {
  const Metrics& m = comparison.metrics;
  std::vector<std::string> lines;
  lines.push_back(headline(m));
  lines.push_back(coverageLine(m));
  lines.push_back(classesLine(m.classes));
  if (m.classes.ids) lines.push_back(sameTriangleLine(m.classes.sameTriangle));
  lines.push_back(allLine(m.all));
  if (m.percentiles)
    lines.push_back(formatText(
        "per-pixel error percentiles: p50 %.3g, p90 %.3g, p99 %.3g, p99.9 %.3g", m.percentiles->p50,
        m.percentiles->p90, m.percentiles->p99, m.percentiles->p999));
  lines.push_back(thresholdLine(m));
  lines.push_back(signedLine(m.all));
  if (m.edgeTolerancePx > 0) {
    const Figures& t = m.tolerant;
    std::string text =
        formatText("edge tolerance %d px: %ld px excluded; ", m.edgeTolerancePx, m.excludedPixels);
    text += t.maxAbsError == 0.0
                ? formatText("the other %ld px have no error", t.pixels)
                : formatText("over the other %ld px: %s", t.pixels, errorFigures(t).c_str());
    lines.push_back(text);
  }
  if (m.ssim) lines.push_back(formatText("SSIM %.6f (1 - SSIM %.3g)", *m.ssim, 1.0 - *m.ssim));
  if (m.flip) lines.push_back(flipLine(*m.flip));
  if (m.all.nonFinite > 0)
    lines.push_back(formatText("non-finite pixels: %ld (each NaN/Inf value counted as error 1)",
                               m.all.nonFinite));
  if (m.maskedPixels > 0)
    lines.push_back(formatText("masked: %ld px left out of every figure", m.maskedPixels));
  return lines;
}

std::optional<WorstShadingPixel> worstShadingPixel(const Comparison& comparison) {
  const DifferenceClasses& c = comparison.metrics.classes;
  const bool shading = c.shading.pixels > 0 && c.shading.maxAbsErrorChannel >= 0;
  const Figures& f = shading ? c.shading : c.coveredBoth;
  if (f.maxAbsErrorChannel < 0 || !(f.maxAbsError > 0.0)) return std::nullopt;
  return WorstShadingPixel{f.maxAbsErrorX, f.maxAbsErrorY, f.maxAbsError, shading && c.ids};
}

std::string explainLine(const WorstShadingPixel& p, const std::string& command) {
  return formatText("worst shading pixel (%d, %d), error %.3g: %s", p.x, p.y, p.error,
                    command.c_str());
}

}  // namespace phongdiff::compare
