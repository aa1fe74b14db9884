#include "ResultsJson.hpp"

#include "phongdiff/report/Goldens.hpp"

namespace phongdiff::report {

nlohmann::json resultsJson(const Suite& suite, const RegressOptions& options,
                           const std::vector<RegressRecord>& records) {
  nlohmann::json cases = nlohmann::json::array();
  int failed = 0;
  for (const RegressRecord& rec : records) {
    const CaseResult& r = rec.result;
    const SuiteCase& c = rec.suiteCase;
    failed += r.failed() ? 1 : 0;
    const auto orNull = [](const std::string& s) {
      return s.empty() ? nlohmann::json() : nlohmann::json(s);
    };
    nlohmann::json j = {
        {"name", r.name},
        {"pass", !r.failed()},
        {"outcome", !r.error.empty() ? "FAIL" : outcomeName(r.verdict.outcome)},
        {"error", orNull(r.error)},
        {"seconds", r.seconds},
        {"scene", c.scene},
        {"renderer", c.command.empty() ? nlohmann::json(scene::rendererKindName(c.renderer))
                                       : nlohmann::json()},
        {"command", orNull(rec.command)},
        {"description", rec.description},
        {"options", Goldens::optionsJson(c)},
        {"tolerance", r.tolerance.toJson()},
        {"verdict", r.error.empty() ? r.verdict.toJson() : nlohmann::json()},
        {"metrics", r.metrics ? r.metrics->toJson() : nlohmann::json()},
        {"golden",
         {{"path", c.golden},
          {"metadata", Goldens::metadataPath(c)},
          {"key", c.goldenKey()},
          {"renderer", scene::rendererKindName(c.goldenMaker())},
          {"description", orNull(rec.goldenDescription)},
          {"update", orNull(rec.goldenUpdate)},
          {"stale", rec.goldenStale}}},
        {"images",
         {{"rendered", orNull(r.imageB)},
          {"golden", orNull(r.imageA)},
          {"heatmap", orNull(r.heatmap)},
          {"signed_heatmap", orNull(r.signedHeatmap)}}},
        {"update_command", r.updateCommand}};
    addProvenance(j, rec.provenance);
    addProvenance(j["golden"], rec.goldenProvenance);
    if (!r.flip.empty()) j["images"]["flip"] = r.flip;  // absent without ꟻLIP
    cases.push_back(std::move(j));
  }
  nlohmann::json shard;
  if (options.shard) shard = {{"index", options.shard->index}, {"count", options.shard->count}};
  return {{"suite", {{"name", suite.name}, {"file", suite.file}, {"goldens", suite.goldens}}},
          {"shard", shard},
          {"case_filter",
           options.caseName.empty() ? nlohmann::json() : nlohmann::json(options.caseName)},
          {"phongdiff_version", options.version},
          {"cases_run", records.size()},
          {"cases_failed", failed},
          {"pass", failed == 0},
          {"cases", cases}};
}

}  // namespace phongdiff::report
