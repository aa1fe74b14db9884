#include "phongdiff/report/Goldens.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::report {

namespace fs = std::filesystem;

std::string Goldens::metadataPath(const SuiteCase& c) {
  return fs::path(c.golden).replace_extension(".json").string();
}

bool Goldens::exists(const SuiteCase& c) {
  std::error_code ec;
  return fs::exists(c.golden, ec);
}

std::optional<nlohmann::json> Goldens::readMetadata(const SuiteCase& c) {
  std::ifstream in(metadataPath(c), std::ios::binary);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

nlohmann::json Goldens::optionsJson(const SuiteCase& c) {
  using namespace scene;
  const RenderOptions& o = c.options;
  std::string terms;
  for (const auto& [on, word] :
       {std::pair{o.terms.ambient, "ambient"}, std::pair{o.terms.diffuse, "diffuse"},
        std::pair{o.terms.specular, "specular"}})
    if (on) terms.append(terms.empty() ? "" : ",").append(word);
  const char* coordinates = o.coordinates == Coordinates::World            ? "world"
                            : o.coordinates == Coordinates::CameraRelative ? "eye"
                                                                           : "lookat";
  return {{"shader", o.shading == Shading::Gouraud ? "gouraud"
                     : o.shading == Shading::Flat  ? "flat"
                                                   : "phong"},
          {"terms", terms},
          {"interp", o.interpolation == Interpolation::Affine ? "affine" : "perspective"},
          {"visibility", o.visibility == Visibility::Painter ? "painter" : "zbuffer"},
          {"planes", o.planes == Planes::Precise ? "precise" : "llvmpipe"},
          {"coordinates", coordinates},
          {"glsl_pow", o.glslPow == GlslPow::Accurate ? "accurate" : "builtin"},
          {"backend", c.backend}};
}

std::string Goldens::fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, "", "cannot read the file");
  std::uint64_t h = 0xcbf29ce484222325ull;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 0x100000001b3ull;
    }
    if (!in) break;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

nlohmann::json Goldens::metadata(const SuiteCase& c, const std::string& description,
                                 const std::string& version, const ProvenanceKeys& provenance) {
  nlohmann::json j = {{"case", c.name},
                      {"key", c.goldenKey()},
                      {"renderer", scene::rendererKindName(c.goldenMaker())},
                      {"description", description},
                      {"scene", fs::path(c.scene).filename().string()},
                      {"scene_fnv1a64", fileHash(c.scene)},
                      {"options", optionsJson(c)},
                      {"phongdiff_version", version}};
  j["size"] =
      c.size ? nlohmann::json(core::sizeText(c.size->first, c.size->second)) : nlohmann::json();
  addProvenance(j, provenance);
  return j;
}

void Goldens::write(const SuiteCase& c, const core::Image& image, const nlohmann::json& metadata) {
  std::error_code ec;
  fs::create_directories(fs::path(c.golden).parent_path(), ec);
  if (ec)
    throw core::InputError(fs::path(c.golden).parent_path().string(), "",
                           "cannot create the goldens directory: " + ec.message());
  compare::writeImage(c.golden, image);
  core::writeTextFileAtomic(metadataPath(c), metadata.dump(2) + "\n");
}

}  // namespace phongdiff::report
