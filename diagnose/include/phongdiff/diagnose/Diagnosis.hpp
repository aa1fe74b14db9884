#pragma once
// `phongdiff diagnose`: which common mistake explains a user's render of a scene
// (docs/diagnose.md). Renders every variant, compares the user's image with each, ranks
// them (Ranking.hpp) and keeps the residual after the best.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/diagnose/Ranking.hpp"
#include "phongdiff/diagnose/VariantSet.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::diagnose {

// A pixel matches when its error (max over R, G, B) is at most one 8-bit step; the slack
// absorbs float rounding of k / 255.
inline constexpr double kMatchedError = 1.0 / 255.0 + 1e-6;

struct DiagnoseOptions {
  scene::RenderOptions render;  // what `correct` is (the command line's render options)
  RankingRule rule;
  VariantSet variants = VariantSet::standard();
  std::function<void(const std::string&)> progress;  // optional: one line per stage
};

struct VariantResult {
  Variant variant;
  // The user's image (a) against the variant (b); over_threshold is kMatchedError, so that
  // each class's over_threshold_pixels are its unmatched pixels.
  compare::Metrics metrics;
  long matchedPixels = 0;  // error <= kMatchedError
  VariantScore score;
};

struct Diagnosis {
  std::vector<VariantResult> ranking;  // the best explanation first, then by PSNR
  Finding finding = Finding::Unexplained;
  int renders = 0;               // software renders made (variants share them)
  core::Image user;              // as compared: coverage from its alpha, or inferred
  core::Image bestImage;         // the best variant's image
  core::Image correctImage;      // correct's image
  compare::Comparison residual;  // the user's image against the best variant
  const VariantResult& best() const { return ranking.front(); }
  RankingRule rule;  // the rule the ranking was made with
  const VariantResult& correct() const;
  // The variants after the best that tie with it (tiesWith): more complex explanations of
  // the same image (unclamped beside correct for Phong), the simpler one named.
  std::vector<std::string> tiedWithBest() const;
  // The explanation in one line: "your image matches the scene mirrored horizontally
  // (mirror_x): 51.4 dB, against 10.0 dB as it should be".
  std::string headline() const;
  // {"best", "finding", "headline", "matched_error", "renders", "ranking": [{"name",
  //  "mistakes", "psnr_db", "matched_share", "matched_pixels", "mse", "max_abs_error",
  //  "mean_signed_error", "unmatched": {"coverage", "shading", "background"}}], "residual"}.
  nlohmann::json toJson() const;
};

// Throws core::InputError when diagnosing a width x height image needs more memory than
// core::MemoryBudget allows: the distinct renders are kept until the end, beside the
// comparisons. Front ends call it before they render anything.
void requireDiagnosisMemory(int width, int height);

// `scene` at the size of `user` (otherwise core::InputError naming both sizes).
Diagnosis diagnose(const scene::Scene& scene, const core::Image& user,
                   const DiagnoseOptions& options = {});

// "51.4 dB", or "identical" without any error.
std::string psnrText(const compare::Metrics& m);
const char* findingName(Finding f);  // "correct", "mistake", "unexplained"

}  // namespace phongdiff::diagnose
