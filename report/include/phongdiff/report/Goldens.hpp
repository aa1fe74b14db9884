#pragma once
// Golden images of a regression suite (docs/regress.md): one EXR per case, keyed by the
// case and the renderer that made it (GOLDENS/<case>.<renderer>.exr), with a JSON file
// beside it recording what made it: renderer and its description (GL_RENDERER, Mesa
// version), the scene file's hash, the render options and the phongdiff version.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/report/SuiteCase.hpp"

namespace phongdiff::report {

// What --update and --update-missing may rewrite.
enum class GoldenUpdate { None, Failing, Missing };

class Goldens {
 public:
  // The metadata file of a golden: its path with ".json" for ".exr".
  static std::string metadataPath(const SuiteCase& c);
  static bool exists(const SuiteCase& c);
  // The metadata written with the golden, or nullopt when absent or unreadable.
  static std::optional<nlohmann::json> readMetadata(const SuiteCase& c);
  // {case, key, renderer, description, scene, scene_fnv1a64, options, size, phongdiff_version}
  // and the renderer's provenance keys (a GL golden's gl_platform, gl_device, ...).
  static nlohmann::json metadata(const SuiteCase& c, const std::string& description,
                                 const std::string& version, const ProvenanceKeys& provenance = {});
  // Writes the EXR and its metadata, each atomically (creating the goldens directory).
  static void write(const SuiteCase& c, const core::Image& image, const nlohmann::json& metadata);

  // The render options of a case by their suite-file names (shader, terms, ...).
  static nlohmann::json optionsJson(const SuiteCase& c);
  // FNV-1a 64 of the file's bytes, 16 hex digits: tells whether a golden was made from
  // the scene file as it is now. Throws core::InputError when it cannot be read.
  static std::string fileHash(const std::string& path);
};

}  // namespace phongdiff::report
