#pragma once
// The error columns of a bench row against one reference image (the oracle or llvmpipe).
#include <optional>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/Metrics.hpp"

namespace phongdiff::perf {

// psnr_db empty: identical colours.
struct ErrorFigures {
  std::optional<double> psnrDb;
  double maxAbsError = 0.0;
  std::optional<double> sameTrianglePsnrDb;  // empty: identical, or no triangle ids
  bool ids = true;  // both images had triangle ids (the GL frame timer's has none)
  long coverageMismatch = 0;
  long visibilityMismatch = 0;  // covered in both, another triangle won
  nlohmann::json toJson() const;
  static ErrorFigures fromJson(const nlohmann::json& j);
};
ErrorFigures errorFigures(const compare::Metrics& m);

}  // namespace phongdiff::perf
