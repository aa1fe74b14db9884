#include "ExplainCommandLine.hpp"

#include "GlOptionGroup.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::app {

namespace {

// A word as a POSIX shell reads it back.
std::string shellWord(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789-_./,:=+@%") == std::string::npos)
    return w;
  std::string out = "'";
  for (const char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string explainCommand(const RenderArgs& r, int x, int y, const std::string& image) {
  using scene::wordOf;
  std::string cmd = "phongdiff explain";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on " " + word here.
  if (!r.scene.empty()) cmd.append(" ").append(shellWord(r.scene));
  cmd += " --pixel " + std::to_string(x) + "," + std::to_string(y);
  const scene::RenderOptions& o = r.options;
  const scene::RenderOptions d;
  const auto option = [&cmd](const char* name, const std::string& value) {
    cmd.append(" ").append(name).append(" ").append(shellWord(value));
  };
  if (o.shading != d.shading) option("--shader", scene::shadingName(o.shading));
  if (!(o.terms.ambient && o.terms.diffuse && o.terms.specular))
    option("--terms", scene::termsWord(o.terms));
  if (o.interpolation != d.interpolation)
    option("--interp", wordOf(scene::kInterpolationWords, o.interpolation));
  if (o.visibility != d.visibility)
    option("--visibility", wordOf(scene::kVisibilityWords, o.visibility));
  if (o.planes != d.planes) option("--planes", wordOf(scene::kPlanesWords, o.planes));
  if (o.coordinates != d.coordinates)
    option("--coordinates", wordOf(scene::kCoordinatesWords, o.coordinates));
  if (o.glslPow != d.glslPow) option("--glsl-pow", wordOf(scene::kGlslPowWords, o.glslPow));
  if (r.backend != "llvmpipe") option("--backend", r.backend);
  cmd += glOptionWords(r.gl);
  if (r.view != scene::View::Auto) option("--view", scene::viewName(r.view));
  if (r.size) option("--size", core::sizeText(r.size->first, r.size->second));
  if (!image.empty()) option("--image", image);
  return cmd;
}

}  // namespace phongdiff::app
