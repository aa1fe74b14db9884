#include "phongdiff/report/CheckJson.hpp"

#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::report {

namespace {

nlohmann::json runJson(const RendererRun& r) {
  nlohmann::json j = {{"description", r.description},
                      {"frame_ms_median", r.frameMsMedian},
                      {"frame_ms_min", r.frameMsMin},
                      {"frames", r.frames}};
  addProvenance(j, r.provenance);
  return j;
}

}  // namespace

nlohmann::json checkJson(const CheckRecord& record) {
  const scene::Scene& s = *record.scene;
  nlohmann::json j;
  j["scene"] = {
      {"name", s.name},           {"file", s.sourcePath},           {"width", s.image.width},
      {"height", s.image.height}, {"triangles", s.triangleCount()}, {"near", s.camera.near},
      {"far", s.camera.far}};
  j["shading"] = scene::shadingName(record.shading);
  j["renderers"] = {{"software", runJson(record.software)},
                    {"gl", runJson(record.gl)},
                    {"oracle", runJson(record.oracle)}};
  j["metrics"] = record.metrics.toJson();
  j["vs_oracle"] = {{"software", record.softwareVsOracle.toJson()},
                    {"gl", record.glVsOracle.toJson()}};
  j["tolerance"] = record.tolerance.toJson();
  j["verdict"] = record.verdict.toJson();
  j["pass"] = record.verdict.exitCode() == 0;
  return j;
}

}  // namespace phongdiff::report
