#include "phongdiff/scene/RenderOptionWords.hpp"

#include <algorithm>

#include "phongdiff/scene/RendererKind.hpp"

namespace phongdiff::scene {

const EnumWords<Shading> kShadingWords = {
    {"gouraud", Shading::Gouraud}, {"phong", Shading::Phong}, {"flat", Shading::Flat}};
const EnumWords<Interpolation> kInterpolationWords = {{"perspective", Interpolation::Perspective},
                                                      {"affine", Interpolation::Affine}};
const EnumWords<Visibility> kVisibilityWords = {{"zbuffer", Visibility::ZBuffer},
                                                {"painter", Visibility::Painter}};
const EnumWords<Planes> kPlanesWords = {{"llvmpipe", Planes::Llvmpipe},
                                        {"precise", Planes::Precise}};
const EnumWords<Coordinates> kCoordinatesWords = {{"world", Coordinates::World},
                                                  {"eye", Coordinates::CameraRelative},
                                                  {"lookat", Coordinates::LookAtRelative}};
const EnumWords<GlslPow> kGlslPowWords = {{"builtin", GlslPow::Builtin},
                                          {"accurate", GlslPow::Accurate}};
const EnumWords<RendererKind> kRendererKindWords = {{"software", RendererKind::Software},
                                                    {"gl", RendererKind::Gl},
                                                    {"oracle", RendererKind::Oracle}};

const char* shadingName(Shading shading) {
  return wordOf(kShadingWords, shading).c_str();
}

const std::string& rendererKindName(RendererKind kind) {
  return wordOf(kRendererKindWords, kind);
}

std::optional<Terms> termsNamed(std::string_view list, std::string* badWord) {
  Terms t{false, false, false};
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view word = list.substr(start, comma - start);
    if (word == "ambient")
      t.ambient = true;
    else if (word == "diffuse")
      t.diffuse = true;
    else if (word == "specular")
      t.specular = true;
    else if (word == "all")
      t = Terms{};
    else {
      if (badWord != nullptr) *badWord = std::string(word);
      return std::nullopt;
    }
    start = comma + 1;
  }
  return t;  // every word named at least one term
}

std::string termsWord(const Terms& terms) {
  std::string out;
  for (const auto& [on, name] :
       {std::pair{terms.ambient, "ambient"}, std::pair{terms.diffuse, "diffuse"},
        std::pair{terms.specular, "specular"}})
    if (on) {
      if (!out.empty()) out += ',';
      out += name;
    }
  return out;
}

}  // namespace phongdiff::scene
