#include "ExplainCommand.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <optional>

#include "OptionParsing.hpp"
#include "OutputChecks.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/PixelExplain.hpp"
#include "phongdiff/report/ExplainReport.hpp"
#include "phongdiff/scene/ImageSize.hpp"

namespace phongdiff::app {

CLI::App& ExplainCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand(
      "explain", "what software, GL and the oracle made of one pixel, term by term");
  cmd.add_option("scene", args_.render.scene, "scene file (default: the built-in default scene)");
  cmd.add_option("--pixel", args_.pixel, "the pixel X,Y (row 0 at the top)")->required();
  render_.addTo(cmd, args_.render);
  cmd.add_option("--image", args_.image,
                 "your render of the scene (.png or .exr): which renderer or term it matches");
  cmd.add_option("--json", args_.json, "also write the explanation as JSON");
  memory_.addTo(cmd);
  return cmd;
}

int ExplainCommand::run() {
  memory_.apply();
  render_.apply(args_.render);
  return runExplain(args_);
}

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

// An OpenEXR file by its signature (as readImage tells the formats apart): its floats are
// compared bit for bit, a PNG's 8-bit values within 1/255.
bool isExr(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

// The scene at --size, else at the size of the user's image (as compare --scene), which
// must then be the render's size.
scene::Scene sceneFor(const ExplainArgs& args, const std::optional<core::Image>& user) {
  scene::Scene s = loadFor(
      args.render, user ? std::optional{std::pair{user->width, user->height}} : std::nullopt);
  if (!args.render.size && user) scene::setImageSize(s, user->width, user->height);
  if (user && (user->width != s.image.width || user->height != s.image.height))
    throw core::InputError(args.image + ": " + core::sizeText(user->width, user->height) +
                           ", but the render is " + core::sizeText(s.image.width, s.image.height) +
                           "; expected the image at the size of the render");
  return s;
}

report::UserPixel userPixel(const std::string& file, const core::Image& user, int x, int y) {
  report::UserPixel u;
  u.file = file;
  const float* p = user.pixel(x, y);
  u.value = {p[0], p[1], p[2], p[3]};
  u.eightBit = !isExr(file);
  return u;
}

}  // namespace

int runExplain(const ExplainArgs& args) {
  if (!args.json.empty()) {
    checkOutputFile(args.json, {".json"});
    checkNotAnInput(args.json, {args.render.scene, args.image});
  }
  const auto [x, y] = parsePixel(args.pixel);
  std::optional<core::Image> user;
  if (!args.image.empty()) user = compare::readImage(args.image);
  const scene::Scene s = sceneFor(args, user);

  report::ExplainReport r;
  r.x = x;
  r.y = y;
  r.width = s.image.width;
  r.height = s.image.height;
  r.scene = s.name.empty() ? sceneWord(args.render) : s.name;
  r.options = report::explainOptionsText(args.render.options);
  renderers::PixelExplanations all =
      renderers::explainPixel(s, args.render.options, args.render.backend, args.render.gl, x, y);
  r.renderers = std::move(all.renderers);
  r.glDescription = std::move(all.glDescription);
  r.glProvenance = std::move(all.glProvenance);
  if (user) r.match = report::matchUserPixel(userPixel(args.image, *user, x, y), r.renderers);
  std::fputs(report::explainText(r).c_str(), stdout);
  if (!args.json.empty())
    core::writeTextFileAtomic(args.json, report::explainJson(r).dump(2) + "\n");
  return 0;
}

}  // namespace phongdiff::app
