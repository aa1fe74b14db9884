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
  e.psnr_db = m.all.psnr_db;
  e.max_abs_error = m.all.max_abs_error;
  e.same_triangle_psnr_db = m.classes.same_triangle.psnr_db;
  e.ids = m.classes.ids;
  e.coverage_mismatch = m.all.coverage_mismatch;
  e.visibility_mismatch = m.classes.visibility.pixels;
  return e;
}

nlohmann::json ErrorFigures::toJson() const {
  return {{"psnr_db", optionalJson(psnr_db)},
          {"max_abs_error", max_abs_error},
          {"same_triangle_psnr_db", optionalJson(same_triangle_psnr_db)},
          {"triangle_ids", ids},
          {"coverage_mismatch", coverage_mismatch},
          {"visibility_mismatch", visibility_mismatch}};
}

ErrorFigures ErrorFigures::fromJson(const nlohmann::json& j) {
  ErrorFigures e;
  e.psnr_db = optionalFrom(j.at("psnr_db"));
  e.max_abs_error = j.at("max_abs_error").get<double>();
  e.same_triangle_psnr_db = optionalFrom(j.at("same_triangle_psnr_db"));
  e.ids = j.at("triangle_ids").get<bool>();
  e.coverage_mismatch = j.at("coverage_mismatch").get<long>();
  e.visibility_mismatch = j.at("visibility_mismatch").get<long>();
  return e;
}

}  // namespace phongdiff::perf
