#include "ExplainCommand.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>

#include "OptionParsing.hpp"
#include "RendererFactory.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/report/ExplainReport.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::app {

namespace {

std::pair<int, int> parsePixel(const std::string& text) {
  const auto comma = text.find(',');
  int x = -1, y = -1;
  const char* end = text.data() + text.size();
  const bool ok = comma != std::string::npos &&
                  std::from_chars(text.data(), text.data() + comma, x).ptr == text.data() + comma &&
                  std::from_chars(text.data() + comma + 1, end, y).ptr == end && comma > 0 &&
                  comma + 1 < text.size();
  if (!ok)
    throw core::InputError("--pixel: expected X,Y (two integers, row 0 at the top), got '" +
                           shortText(text) + "'");
  return {x, y};
}

template <typename Enum>
std::string wordOf(const EnumWords<Enum>& words, Enum value) {
  for (const auto& [word, v] : words)
    if (v == value) return word;
  return "?";
}

std::string termsWord(const scene::Terms& t) {
  std::string out;
  for (const auto& [on, name] : {std::pair{t.ambient, "ambient"}, std::pair{t.diffuse, "diffuse"},
                                 std::pair{t.specular, "specular"}})
    if (on) out += (out.empty() ? "" : ",") + std::string(name);
  return out;
}

std::string optionsText(const scene::RenderOptions& o) {
  const char* visibility = o.visibility == scene::Visibility::ZBuffer ? "z-buffer" : "painter";
  return std::string(shadingName(o.shading)) + " shading, " + visibility + ", " +
         wordOf(kInterpolationWords, o.interpolation) + ", terms " + termsWord(o.terms) + ", " +
         wordOf(kCoordinatesWords, o.coordinates) + " frame, " + wordOf(kPlanesWords, o.planes) +
         " planes";
}

// A word as a POSIX shell reads it back.
std::string shellWord(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789-_./,:=+@%") == std::string::npos)
    return w;
  std::string out = "'";
  for (const char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// An OpenEXR file by its signature (as readImage tells the formats apart): its floats are
// compared bit for bit, a PNG's 8-bit values within 1/255.
bool isExr(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

}  // namespace

std::string explainCommand(const RenderArgs& r, int x, int y, const std::string& image) {
  std::string cmd = "phongdiff explain";
  if (!r.scene.empty()) cmd += " " + shellWord(r.scene);
  cmd += " --pixel " + std::to_string(x) + "," + std::to_string(y);
  const scene::RenderOptions& o = r.options;
  const scene::RenderOptions d;
  const auto option = [&cmd](const char* name, const std::string& value) {
    cmd += std::string(" ") + name + " " + shellWord(value);
  };
  if (o.shading != d.shading) option("--shader", shadingName(o.shading));
  if (!(o.terms.ambient && o.terms.diffuse && o.terms.specular))
    option("--terms", termsWord(o.terms));
  if (o.interpolation != d.interpolation)
    option("--interp", wordOf(kInterpolationWords, o.interpolation));
  if (o.visibility != d.visibility) option("--visibility", wordOf(kVisibilityWords, o.visibility));
  if (o.planes != d.planes) option("--planes", wordOf(kPlanesWords, o.planes));
  if (o.coordinates != d.coordinates)
    option("--coordinates", wordOf(kCoordinatesWords, o.coordinates));
  if (o.glslPow != d.glslPow) option("--glsl-pow", wordOf(kGlslPowWords, o.glslPow));
  if (r.backend != "llvmpipe") option("--backend", r.backend);
  if (r.size) option("--size", core::sizeText(r.size->first, r.size->second));
  if (!image.empty()) option("--image", image);
  return cmd;
}

int runExplain(const ExplainArgs& args) {
  if (!args.json.empty()) {
    checkOutputFile(args.json, {".json"});
    checkNotAnInput(args.json, {args.render.scene, args.image});
  }
  const auto [x, y] = parsePixel(args.pixel);
  std::optional<core::Image> user;
  if (!args.image.empty()) user = compare::readImage(args.image);
  scene::Scene s =
      args.render.scene.empty() ? scene::defaultScene() : scene::loadScene(args.render.scene);
  if (args.render.size) {
    scene::setImageSize(s, args.render.size->first, args.render.size->second);
  } else if (user) {  // as compare --scene: the render at the size of the user's image
    scene::setImageSize(s, user->width, user->height);
  }
  if (user && (user->width != s.image.width || user->height != s.image.height))
    throw core::InputError(args.image + ": " + core::sizeText(user->width, user->height) +
                           ", but the render is " + core::sizeText(s.image.width, s.image.height) +
                           "; expected the image at the size of the render");
  if (x < 0 || y < 0 || x >= s.image.width || y >= s.image.height)
    throw core::InputError("--pixel " + args.pixel + ": outside the " +
                           core::sizeText(s.image.width, s.image.height) + " image (x in 0.." +
                           std::to_string(s.image.width - 1) + ", y in 0.." +
                           std::to_string(s.image.height - 1) + ", row 0 at the top)");

  // One renderer at a time; GL's explain target adds four RGBA32F attachments.
  const std::uint64_t pixels = static_cast<std::uint64_t>(s.image.width) * s.image.height;
  core::MemoryBudget::require(
      std::max({rendererMemoryNeed("software", s), rendererMemoryNeed("oracle", s),
                rendererMemoryNeed("gl", s) + 4 * 16 * pixels}),
      "explaining a pixel of a " + core::sizeText(s.image.width, s.image.height) + " render of " +
          std::to_string(s.triangleCount()) + " triangles");

  report::ExplainReport r;
  r.x = x;
  r.y = y;
  r.width = s.image.width;
  r.height = s.image.height;
  r.scene = s.name.empty() ? (args.render.scene.empty() ? "default" : args.render.scene) : s.name;
  r.options = optionsText(args.render.options);
  for (const auto precision : {software::Precision::Float, software::Precision::Double}) {
    software::SoftwareRenderer sw(precision);
    sw.prepare(s, args.render.options);
    (void)sw.render();
    r.renderers.push_back(sw.explain(x, y));
  }
  {
    gl_reference::GlRenderer gl(args.render.backend == "softpipe"
                                    ? gl_reference::GlBackend::Softpipe
                                    : gl_reference::GlBackend::Llvmpipe);
    gl.prepare(s, args.render.options);
    r.renderers.insert(r.renderers.begin() + 1, gl.explain(s, x, y));
  }
  if (user) {
    report::UserPixel u;
    u.file = args.image;
    const float* p = user->pixel(x, y);
    u.value = {p[0], p[1], p[2], p[3]};
    u.eightBit = !isExr(args.image);
    r.match = report::matchUserPixel(u, r.renderers);
  }
  std::fputs(report::explainText(r).c_str(), stdout);
  if (!args.json.empty())
    core::writeTextFileAtomic(args.json, report::explainJson(r).dump(2) + "\n");
  return 0;
}

}  // namespace phongdiff::app
