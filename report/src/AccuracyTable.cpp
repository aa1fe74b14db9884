#include "phongdiff/report/AccuracyTable.hpp"

#include <set>
#include <sstream>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::report {

using nlohmann::json;

namespace {

std::string db(const std::optional<double>& psnr) {
  return psnr ? core::formatText("%.1f", *psnr) : "equal";
}

std::string sci(double v) {
  return v == 0.0 ? "0" : core::formatText("%.1e", v);
}

}  // namespace

// Every entry of the bounds file uses known keys only ("why" says where a bound comes from).
void validateAccuracyBounds(const json& bounds, const std::string& file) {
  static const std::set<std::string> kKeys = {"why", "max_coverage_px_vs_gl",
                                              "max_visibility_px_vs_gl", "min_psnr_vs_gl_db",
                                              "min_psnr_vs_oracle_db"};
  if (!bounds.is_object()) throw core::InputError(file, "/", "expected an object of scene names");
  for (const auto& [name, entry] : bounds.items()) {
    if (!entry.is_object()) throw core::InputError(file, "/" + name, "expected an object");
    for (const auto& [key, value] : entry.items()) {
      if (!kKeys.count(key)) throw core::InputError(file, "/" + name + "/" + key, "unknown bound");
      if (key != "why" && !value.is_number())
        throw core::InputError(file, "/" + name + "/" + key, "expected a number");
    }
  }
}

const json& accuracyBoundFor(const json& bounds, const std::string& name) {
  static const json kNone = json::object();
  if (bounds.contains(name)) return bounds.at(name);
  if (bounds.contains("default")) return bounds.at("default");
  return kNone;
}

void checkAccuracyBounds(AccuracyRow& r) {
  const auto atMost = [&](const char* key, double value, const char* what) {
    if (r.bound.contains(key) && value > r.bound.at(key).get<double>())
      r.failures.push_back(std::string(what) + " " + std::to_string(value) + " > " +
                           r.bound.at(key).dump());
  };
  const auto atLeast = [&](const char* key, const std::optional<double>& psnr, const char* what) {
    if (r.bound.contains(key) && psnr && *psnr < r.bound.at(key).get<double>())
      r.failures.push_back(std::string(what) + " " + db(psnr) + " dB < " + r.bound.at(key).dump());
  };
  atMost("max_coverage_px_vs_gl", double(r.swGl.all.coverageMismatch), "coverage vs GL");
  atMost("max_visibility_px_vs_gl", double(r.swGl.classes.visibility.pixels), "visibility vs GL");
  atLeast("min_psnr_vs_gl_db", r.swGl.classes.sameTriangle.psnrDb, "same-triangle PSNR vs GL");
  atLeast("min_psnr_vs_oracle_db", r.swOracle.all.psnrDb, "PSNR vs oracle");
  for (int k = 0; k < 3; ++k)
    if (r.nonFinite[k] > 0)
      r.failures.push_back(std::to_string(r.nonFinite[k]) + " non-finite pixels in " +
                           (k == 0   ? "software"
                            : k == 1 ? "GL"
                                     : "oracle"));
}

std::string accuracyBoundText(const json& b) {
  std::string s;
  const auto add = [&](const char* key, const char* label) {
    if (!b.contains(key)) return;
    if (!s.empty()) s += ", ";
    s += label + b.at(key).dump();
  };
  add("max_coverage_px_vs_gl", "cov ≤ ");
  add("max_visibility_px_vs_gl", "vis ≤ ");
  add("min_psnr_vs_gl_db", "vs GL ≥ ");
  add("min_psnr_vs_oracle_db", "vs oracle ≥ ");
  return s.empty() ? "finite" : "finite, " + s;
}

std::string accuracyMarkdownTable(const std::vector<AccuracyRow>& rows) {
  std::ostringstream t;
  // sw/GL by cause (docs/metrics.md); the oracle columns are all-pixel figures.
  t << "| scene | triangles | sw/GL coverage px | sw/GL visibility px | sw/GL shading px | "
       "sw/GL same-triangle PSNR dB | sw/GL max err | sw/oracle PSNR dB | sw/oracle max err | "
       "GL/oracle PSNR dB | GL/oracle max err | non-finite sw/GL/oracle | bound (test) |\n"
       "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
  for (const AccuracyRow& r : rows) {
    const compare::DifferenceClasses& c = r.swGl.classes;
    t << "| " << r.name << " | " << r.triangles << " | " << c.coverage.pixels << " | "
      << c.visibility.pixels << " | " << c.shading.pixels << " | " << db(c.sameTriangle.psnrDb)
      << " | " << sci(r.swGl.all.maxAbsError) << " | " << db(r.swOracle.all.psnrDb) << " | "
      << sci(r.swOracle.all.maxAbsError) << " | " << db(r.glOracle.all.psnrDb) << " | "
      << sci(r.glOracle.all.maxAbsError) << " | " << r.nonFinite[0] << "/" << r.nonFinite[1] << "/"
      << r.nonFinite[2] << " | " << accuracyBoundText(r.bound)
      << (r.failures.empty() ? "" : " **FAILED**") << " |\n";
  }
  t << "\n";
  for (const AccuracyRow& r : rows)
    if (!r.description.empty()) t << "- **" << r.name << "**: " << r.description << "\n";
  return t.str();
}

}  // namespace phongdiff::report
