#include "phongdiff/report/Provenance.hpp"

namespace phongdiff::report {

void addProvenance(nlohmann::json& j, const ProvenanceKeys& keys) {
  for (const auto& [key, value] : keys) j[key] = value;
}

ProvenanceKeys provenanceIn(const nlohmann::json& j) {
  ProvenanceKeys keys;
  if (!j.is_object()) return keys;
  for (const auto& [key, value] : j.items())
    if (key.rfind("gl_", 0) == 0 && value.is_string()) keys.emplace_back(key, value);
  return keys;
}

std::string madeByText(const std::string& description, const ProvenanceKeys& keys) {
  std::string platform, device, detail;
  for (const auto& [key, value] : keys) {
    if (key == "gl_platform") platform = value;
    if (key == "gl_device") device = value;
    if (key == "gl_device_detail") detail = value;
  }
  if (platform.empty()) return description;
  std::string s = description + " on " + platform;
  if (platform != "osmesa" && !device.empty()) s += ", device " + device;
  if (!detail.empty()) s += " (" + detail + ")";
  return s;
}

}  // namespace phongdiff::report
