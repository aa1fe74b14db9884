#include "phongdiff/diagnose/Diagnosis.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <cmath>

#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/diagnose/VariantRenderer.hpp"

namespace phongdiff::diagnose {

namespace {

bool nearColour(const float* p, const float* q) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(p[k] - q[k]) <= kMatchedError)) return false;
  return true;
}

// A PNG carries no coverage (alpha 1 everywhere). Then a pixel counts as covered unless it
// has the variant's background colour; one of that colour takes the variant's coverage
// where the variant shows the same colour there (they agree). So the coverage class holds
// the pixels drawn in one image and background in the other, as with two renders.
core::Image withCoverage(const core::Image& user, const core::Image& variant,
                         const float* variantBackground) {
  for (std::size_t i = 3; i < user.rgba.size(); i += 4)
    if (user.rgba[i] <= 0.5f) return user;  // it has its own coverage
  core::Image out = user;
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    const float* u = &out.rgba[i];
    if (!nearColour(u, variantBackground)) continue;  // drawn: covered (alpha 1)
    const bool sameAsVariant = nearColour(u, &variant.rgba[i]);
    out.rgba[i + 3] = sameAsVariant ? variant.rgba[i + 3] : 0.0f;
  }
  return out;
}

// The scene's background as the variant's image shows it (its value mistakes applied).
core::Image backgroundOf(const Variant& v, const scene::Scene& scene) {
  core::Image background(1, 1);
  for (int k = 0; k < 3; ++k) background.rgba[k] = static_cast<float>(scene.image.background[k]);
  v.applyImageMistakes(background);
  return background;
}

// The comparison of the user's image with a variant: over_threshold_pixels counts, in
// every set of figures, the pixels that do not match.
compare::Comparison compareWith(const core::Image& user, const core::Image& variant) {
  return compare::compare(user, variant, {.overThreshold = kMatchedError, .ssim = false});
}

}  // namespace

std::string psnrText(const compare::Metrics& m) {
  return m.all.psnrDb ? core::formatText("%.1f dB", *m.all.psnrDb) : "identical";
}

const char* findingName(Finding f) {
  switch (f) {
    case Finding::Correct:
      return "correct";
    case Finding::Mistake:
      return "mistake";
    case Finding::Unexplained:
      return "unexplained";
  }
  return "?";
}

const VariantResult& Diagnosis::correct() const {
  for (const VariantResult& r : ranking)
    if (r.variant.isCorrect()) return r;
  return ranking.front();  // unreachable: every set has correct
}

std::vector<std::string> Diagnosis::tiedWithBest() const {
  std::vector<std::string> names;
  for (std::size_t i = 1; i < ranking.size(); ++i)
    if (tiesWith(ranking[i].score, best().score, rule)) names.push_back(ranking[i].variant.name());
  return names;
}

std::string Diagnosis::headline() const {
  const VariantResult& b = best();
  const std::string matched =
      core::formatText("%.1f%% of pixels within 1/255", 100.0 * b.score.matchedShare);
  switch (finding) {
    case Finding::Mistake:
      return "your image matches " + b.variant.phrase() + " (" + b.variant.name() +
             "): " + psnrText(b.metrics) + ", against " + psnrText(correct().metrics) +
             " as it should be";
    case Finding::Correct: {
      std::string line =
          "your image matches the scene as it should be (correct): " + psnrText(b.metrics) + ", " +
          matched;
      // The closest mistake that tells a different story (ties are the same image).
      for (std::size_t i = 1; i < ranking.size(); ++i)
        if (!tiesWith(ranking[i].score, b.score, rule))
          return line + "; the closest mistake, " + ranking[i].variant.name() + ", " +
                 psnrText(ranking[i].metrics) +
                 (ranking[i].score.psnrDb > b.score.psnrDb ? " (not clearly better)" : "");
      return line;
    }
    case Finding::Unexplained:
      break;
  }
  if (b.variant.isCorrect())
    return "no variant explains your image: the closest is the scene as it should be (correct), "
           "with " +
           psnrText(b.metrics) + " and " + matched + "; see the residual";
  return "no variant explains your image: the closest, " + b.variant.name() + ", reaches " +
         psnrText(b.metrics) + " with " + matched + " (correct: " + psnrText(correct().metrics) +
         "); see the residual";
}

nlohmann::json Diagnosis::toJson() const {
  nlohmann::json ranked = nlohmann::json::array();
  for (const VariantResult& r : ranking) {
    const compare::Metrics& m = r.metrics;
    const compare::DifferenceClasses& c = m.classes;
    ranked.push_back({{"name", r.variant.name()},
                      {"mistakes", r.variant.complexity()},
                      {"psnr_db", m.all.psnrDb ? nlohmann::json(*m.all.psnrDb) : nullptr},
                      {"matched_share", r.score.matchedShare},
                      {"matched_pixels", r.matchedPixels},
                      {"mse", m.all.mse},
                      {"max_abs_error", m.all.maxAbsError},
                      {"mean_signed_error", m.all.meanSignedError},
                      {"unmatched",
                       {{"coverage", c.coverage.overThresholdPixels},
                        {"shading", c.shading.overThresholdPixels},
                        {"background", c.background.overThresholdPixels}}}});
  }
  return {{"best", best().variant.name()},
          {"finding", findingName(finding)},
          {"headline", headline()},
          {"matched_error", kMatchedError},
          {"renders", renders},
          {"tied_with_best", tiedWithBest()},
          {"ranking", ranked},
          {"residual", residual.toJson()}};
}

void requireDiagnosisMemory(int width, int height) {
  core::MemoryBudget::require(
      20 * compare::imageNeed(width, height) + 2 * compare::comparisonNeed(width, height),
      "diagnosing a " + core::sizeText(width, height) + " image");
}

Diagnosis diagnose(const scene::Scene& scene, const core::Image& user,
                   const DiagnoseOptions& options) {
  if (scene.image.width != user.width || scene.image.height != user.height)
    throw core::InputError(
        "diagnose: the scene is " + core::sizeText(scene.image.width, scene.image.height) +
        " and the image " + core::sizeText(user.width, user.height) + "; expected the same size");
  const auto say = [&options](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  VariantRenderer renderer(scene, options.render);
  std::vector<VariantResult> results;
  std::vector<VariantScore> scores;
  const std::vector<Variant>& variants = options.variants.variants();
  say("rendering and comparing " + std::to_string(variants.size()) + " variants");
  for (const Variant& v : variants) {
    const core::Image image = renderer.render(v);
    const core::Image seen = withCoverage(user, image, backgroundOf(v, scene).rgba.data());
    const compare::Comparison c = compareWith(seen, image);
    VariantResult r{v, c.metrics, c.metrics.all.pixels - c.metrics.all.overThresholdPixels, {}};
    const double pixels = double(user.width) * user.height;
    r.score = {v.name(), v.complexity(), c.metrics.all.psnrDb.value_or(kIdenticalPsnrDb),
               double(r.matchedPixels) / pixels};
    scores.push_back(r.score);
    results.push_back(std::move(r));
  }
  const Ranking ranking = rank(scores, options.rule);
  Diagnosis d;
  d.rule = options.rule;
  d.finding = ranking.finding;
  for (const std::size_t i : ranking.order) d.ranking.push_back(results[i]);
  d.renders = renderer.renders();
  d.bestImage = renderer.render(d.best().variant);
  d.correctImage = renderer.render(Variant());
  d.user = withCoverage(user, d.bestImage, backgroundOf(d.best().variant, scene).rgba.data());
  d.residual = compareWith(d.user, d.bestImage);
  return d;
}

}  // namespace phongdiff::diagnose
