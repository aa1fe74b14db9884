#include "phongdiff/report/Suite.hpp"

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include "phongdiff/scene/RenderOptionWords.hpp"

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"

namespace phongdiff::report {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A value of the suite document with its JSON pointer, for messages.
struct Node {
  const json& value;
  std::string pointer;
  const std::string& file;

  [[noreturn]] void fail(const std::string& what) const {
    throw core::InputError(file, pointer.empty() ? "/" : pointer, what);
  }
  Node at(const std::string& key) const { return {value.at(key), pointer + "/" + key, file}; }
  Node operator[](std::size_t i) const {
    return {value.at(i), pointer + "/" + std::to_string(i), file};
  }
  void expectObject(const std::vector<std::string>& allowed,
                    const std::vector<std::string>& required) const {
    if (!value.is_object()) fail("expected an object, got " + std::string(value.type_name()));
    for (const auto& [key, v] : value.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Node{v, pointer + "/" + key, file}.fail("unknown key (expected one of: " + list + ")");
    }
    for (const auto& key : required)
      if (!value.contains(key)) fail("missing key \"" + key + "\"");
  }
  std::string string() const {
    if (!value.is_string()) fail("expected a string, got " + std::string(value.type_name()));
    return value.get<std::string>();
  }
  std::string nonEmptyString() const {
    std::string s = string();
    if (s.empty()) fail("expected a non-empty string");
    return s;
  }
  // One of `words`; returns its index.
  std::size_t word(const std::vector<std::string>& words) const {
    const std::string s = string();
    const auto it = std::find(words.begin(), words.end(), s);
    if (it != words.end()) return static_cast<std::size_t>(it - words.begin());
    std::string list;
    for (const auto& w : words) list += (list.empty() ? "" : " | ") + w;
    fail("expected " + list + ", got \"" + s.substr(0, 40) + "\"");
  }
  double positiveNumber(double hi) const {
    if (!value.is_number()) fail("expected a number, got " + std::string(value.type_name()));
    const double x = value.get<double>();
    if (!std::isfinite(x) || x <= 0 || x > hi)
      fail("expected a number in (0, " + std::to_string(static_cast<long>(hi)) + "]");
    return x;
  }
};

// nlohmann keeps the last of two equal keys silently; a suite with "tolerance" twice
// would lose one. The parser's events tell each object's keys.
json parseRefusingDuplicates(const std::string& text, const std::string& file) {
  std::vector<std::set<std::string>> open;
  const json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) open.emplace_back();
    if (event == json::parse_event_t::object_end) open.pop_back();
    if (event == json::parse_event_t::key && !open.empty() &&
        !open.back().insert(parsed.get<std::string>()).second)
      throw core::InputError(file, "key \"" + parsed.get<std::string>().substr(0, 40) + "\"",
                             "duplicate key (given twice in one object)");
    return true;
  };
  try {
    return json::parse(text, cb);
  } catch (const json::parse_error& e) {
    throw core::InputError(file, "byte " + std::to_string(e.byte),
                           "malformed JSON (" + std::string(e.what()) + ")");
  }
}

bool validCaseName(const std::string& n) {
  if (n.empty() || n.size() > 100 || n[0] == '.') return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

std::string resolve(const std::string& dir, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() || dir.empty() ? p.lexically_normal().string()
                                        : (fs::path(dir) / p).lexically_normal().string();
}

std::pair<int, int> parseSize(const Node& n) {
  const std::string s = n.string();
  int w = 0, h = 0;
  char x = 0, rest = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || x != 'x' || in >> rest || w < 1 || h < 1 ||
      w > scene::limits::kMaxImageSide || h > scene::limits::kMaxImageSide)
    n.fail("expected WxH, each 1.." + std::to_string(scene::limits::kMaxImageSide) + ", got \"" +
           s.substr(0, 40) + "\"");
  return {w, h};
}

scene::Terms parseTerms(const Node& n) {
  const auto t = scene::termsNamed(n.string());
  if (!t) n.fail("expected a comma-separated subset of ambient,diffuse,specular (or all)");
  return *t;
}

const std::vector<std::string> kCaseKeys = {
    "name",  "description", "scene",      "renderer",        "backend",         "shader",
    "terms", "interp",      "visibility", "planes",          "coordinates",     "glsl_pow",
    "size",  "tolerance",   "command",    "golden_renderer", "timeout_seconds", "out_format",
    "golden"};

scene::RendererKind rendererNamed(const Node& n) {
  const auto& words = scene::kRendererKindWords;
  return words[n.word(scene::wordsOf(words))].second;
}

SuiteCase parseCase(const Node& n, const std::string& dir, const std::string& goldens) {
  n.expectObject(kCaseKeys, {"name", "scene", "tolerance"});
  SuiteCase c;
  c.where = n.pointer;
  c.name = n.at("name").string();
  if (!validCaseName(c.name))
    n.at("name").fail(
        "expected a name of letters, digits, '.', '_' and '-' (not starting with "
        "'.', at most 100): it names the golden file");
  const Node sceneNode = n.at("scene");
  c.scene = resolve(dir, sceneNode.nonEmptyString());
  std::error_code ec;
  if (!fs::is_regular_file(c.scene, ec)) sceneNode.fail("no such scene file: " + c.scene);

  const auto has = [&n](const char* k) { return n.value.contains(k); };
  if (has("command")) {
    c.command = n.at("command").nonEmptyString();
    if (c.command.find("{out}") == std::string::npos)
      n.at("command").fail("expected the command to write {out} (it is the image compared)");
    if (has("renderer"))
      n.at("renderer").fail("a case with a command has no renderer (give golden_renderer)");
    if (has("golden_renderer")) c.goldenRenderer = rendererNamed(n.at("golden_renderer"));
    if (has("timeout_seconds")) c.timeoutSeconds = n.at("timeout_seconds").positiveNumber(86400);
    if (has("out_format"))
      c.outExtension = n.at("out_format").word({"png", "exr"}) == 0 ? ".png" : ".exr";
  } else {
    for (const char* k : {"golden_renderer", "timeout_seconds", "out_format"})
      if (has(k)) n.at(k).fail("only a case with a command has this key");
    if (has("renderer")) c.renderer = rendererNamed(n.at("renderer"));
  }
  if (has("backend"))
    c.backend = n.at("backend").word({"llvmpipe", "softpipe"}) ? "softpipe" : "llvmpipe";

  using namespace scene;
  if (has("shader"))
    c.options.shading =
        std::array{Shading::Gouraud, Shading::Phong,
                   Shading::Flat}[n.at("shader").word({"gouraud", "phong", "flat"})];
  if (has("terms")) c.options.terms = parseTerms(n.at("terms"));
  if (has("interp"))
    c.options.interpolation = n.at("interp").word({"perspective", "affine"})
                                  ? Interpolation::Affine
                                  : Interpolation::Perspective;
  if (has("visibility"))
    c.options.visibility =
        n.at("visibility").word({"zbuffer", "painter"}) ? Visibility::Painter : Visibility::ZBuffer;
  if (has("planes"))
    c.options.planes =
        n.at("planes").word({"llvmpipe", "precise"}) ? Planes::Precise : Planes::Llvmpipe;
  if (has("coordinates"))
    c.options.coordinates =
        std::array{Coordinates::LookAtRelative, Coordinates::CameraRelative,
                   Coordinates::World}[n.at("coordinates").word({"lookat", "eye", "world"})];
  if (has("glsl_pow"))
    c.options.glslPow =
        n.at("glsl_pow").word({"builtin", "accurate"}) ? GlslPow::Accurate : GlslPow::Builtin;
  if (has("size")) c.size = parseSize(n.at("size"));

  const Node tol = n.at("tolerance");
  c.tolerance = Tolerance::fromJson(tol.value, tol.file + ": " + tol.pointer);

  c.golden = has("golden") ? resolve(dir, n.at("golden").nonEmptyString())
                           : resolve(goldens, c.goldenKey() + ".exr");
  if (fs::path(c.golden).extension() != ".exr")
    n.at("golden").fail("expected a golden file name ending in .exr");
  return c;
}

}  // namespace

Suite Suite::fromJson(const json& doc, const std::string& file, const std::string& dir) {
  const Node root{doc, "", file};
  root.expectObject({"name", "description", "goldens", "cases"}, {"name", "goldens", "cases"});
  Suite s;
  s.file = file;
  s.name = root.at("name").nonEmptyString();
  s.goldens = resolve(dir, root.at("goldens").nonEmptyString());
  const Node cases = root.at("cases");
  if (!cases.value.is_array() || cases.value.empty()) cases.fail("expected a non-empty array");
  std::map<std::string, std::string> seen;  // name -> pointer
  std::map<std::string, std::string> goldens;
  for (std::size_t i = 0; i < cases.value.size(); ++i) {
    SuiteCase c = parseCase(cases[i], dir, s.goldens);
    if (const auto it = seen.find(c.name); it != seen.end())
      cases[i].at("name").fail("case \"" + c.name + "\" is already at " + it->second);
    if (const auto it = goldens.find(c.golden); it != goldens.end())
      cases[i].fail("its golden " + c.golden + " is already the golden of case " + it->second);
    seen[c.name] = c.where;
    goldens[c.golden] = c.name;
    s.cases.push_back(std::move(c));
  }
  return s;
}

Suite Suite::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, "", "cannot read the suite file");
  std::stringstream text;
  text << in.rdbuf();
  const json doc = parseRefusingDuplicates(text.str(), path);
  return fromJson(doc, path, fs::path(path).parent_path().string());
}

}  // namespace phongdiff::report
