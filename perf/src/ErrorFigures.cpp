#include "phongdiff/perf/ErrorFigures.hpp"

namespace phongdiff::perf {

namespace {

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

std::optional<double> optionalFrom(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

}  // namespace

ErrorFigures errorFigures(const compare::Metrics& m) {
  ErrorFigures e;
  e.psnrDb = m.all.psnrDb;
  e.maxAbsError = m.all.maxAbsError;
  e.sameTrianglePsnrDb = m.classes.sameTriangle.psnrDb;
  e.ids = m.classes.ids;
  e.coverageMismatch = m.all.coverageMismatch;
  e.visibilityMismatch = m.classes.visibility.pixels;
  return e;
}

nlohmann::json ErrorFigures::toJson() const {
  return {{"psnr_db", optionalJson(psnrDb)},
          {"max_abs_error", maxAbsError},
          {"same_triangle_psnr_db", optionalJson(sameTrianglePsnrDb)},
          {"triangle_ids", ids},
          {"coverage_mismatch", coverageMismatch},
          {"visibility_mismatch", visibilityMismatch}};
}

ErrorFigures ErrorFigures::fromJson(const nlohmann::json& j) {
  ErrorFigures e;
  e.psnrDb = optionalFrom(j.at("psnr_db"));
  e.maxAbsError = j.at("max_abs_error").get<double>();
  e.sameTrianglePsnrDb = optionalFrom(j.at("same_triangle_psnr_db"));
  e.ids = j.at("triangle_ids").get<bool>();
  e.coverageMismatch = j.at("coverage_mismatch").get<long>();
  e.visibilityMismatch = j.at("visibility_mismatch").get<long>();
  return e;
}

}  // namespace phongdiff::perf
