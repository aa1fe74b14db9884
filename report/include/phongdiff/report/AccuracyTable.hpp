#pragma once
// The accuracy table (docs/accuracy.md): per scene, software vs GL vs the double oracle,
// judged by a bounds file of per-scene limits; and its Markdown form.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/Metrics.hpp"

namespace phongdiff::report {

// One scene: the three renders' figures and what the bounds say of them.
struct AccuracyRow {
  std::string name, description;
  std::size_t triangles = 0;
  compare::Metrics swGl, swOracle, glOracle;
  long nonFinite[3] = {0, 0, 0};  // software, GL, oracle
  nlohmann::json bound;
  std::vector<std::string> failures;
};

// A bounds file's JSON: an object of scene names (or "default"), each an object of
// known keys ("why", max_coverage_px_vs_gl, max_visibility_px_vs_gl, min_psnr_vs_gl_db,
// min_psnr_vs_oracle_db). Throws core::InputError(file, JSON pointer, ...) otherwise.
void validateAccuracyBounds(const nlohmann::json& bounds, const std::string& file);
// The entry for `name`, else "default", else an empty object.
const nlohmann::json& accuracyBoundFor(const nlohmann::json& bounds, const std::string& name);
// Fills r.failures from r.bound and the figures (a non-finite pixel always fails).
void checkAccuracyBounds(AccuracyRow& r);
// "finite, cov <= 0, vs GL >= 60" (the table's last column).
std::string accuracyBoundText(const nlohmann::json& bound);
std::string accuracyMarkdownTable(const std::vector<AccuracyRow>& rows);

}  // namespace phongdiff::report
