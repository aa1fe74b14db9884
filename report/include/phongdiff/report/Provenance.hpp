#pragma once
// What made an image, as the outputs record it beside a renderer's description: the keys
// of scene::Renderer::provenance() (the GL reference's gl_platform, gl_device, gl_vendor,
// ...; docs/metrics.md, docs/regress.md), added to a JSON object as they are.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace phongdiff::report {

using ProvenanceKeys = std::vector<std::pair<std::string, std::string>>;

// j[key] = value for each key.
void addProvenance(nlohmann::json& j, const ProvenanceKeys& keys);

// The gl_* string keys of a JSON object (a golden's metadata), in its order.
ProvenanceKeys provenanceIn(const nlohmann::json& j);

// "llvmpipe (...) / 4.5 (...) on egl, device software (Mesa's software device ...)", or
// the description alone without GL keys: a report's line for an image.
std::string madeByText(const std::string& description, const ProvenanceKeys& keys);

}  // namespace phongdiff::report
