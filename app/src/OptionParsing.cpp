#include "OptionParsing.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "phongdiff/scene/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"

namespace phongdiff::app {

namespace fs = std::filesystem;
using scene::InputError;

scene::Shading parseShading(const std::string& s) {
  if (s == "gouraud") return scene::Shading::Gouraud;
  if (s == "phong") return scene::Shading::Phong;
  if (s == "flat") return scene::Shading::Flat;
  throw InputError("--shader: expected gouraud, phong or flat, got '" + shortText(s) + "'");
}

const char* shadingName(scene::Shading s) {
  switch (s) {
    case scene::Shading::Gouraud:
      return "gouraud";
    case scene::Shading::Phong:
      return "phong";
    case scene::Shading::Flat:
      return "flat";
  }
  return "?";
}

scene::Terms parseTerms(const std::string& s) {
  scene::Terms t{false, false, false};
  std::stringstream in(s);
  std::string word;
  while (std::getline(in, word, ',')) {
    if (word == "ambient")
      t.ambient = true;
    else if (word == "diffuse")
      t.diffuse = true;
    else if (word == "specular")
      t.specular = true;
    else if (word == "all")
      t = scene::Terms{};
    else
      throw InputError("--terms: expected a list of ambient, diffuse, specular, got '" +
                       shortText(word) + "'");
  }
  if (!t.ambient && !t.diffuse && !t.specular)
    throw InputError("--terms: expected at least one term");
  return t;
}

scene::Interpolation parseInterpolation(const std::string& s) {
  if (s == "perspective") return scene::Interpolation::Perspective;
  if (s == "affine") return scene::Interpolation::Affine;
  throw InputError("--interp: expected perspective or affine, got '" + shortText(s) + "'");
}

scene::Visibility parseVisibility(const std::string& s) {
  if (s == "zbuffer") return scene::Visibility::ZBuffer;
  if (s == "painter") return scene::Visibility::Painter;
  throw InputError("--visibility: expected zbuffer or painter, got '" + shortText(s) + "'");
}

scene::Planes parsePlanes(const std::string& s) {
  if (s == "llvmpipe") return scene::Planes::Llvmpipe;
  if (s == "precise") return scene::Planes::Precise;
  throw InputError("--planes: expected llvmpipe or precise, got '" + shortText(s) + "'");
}

scene::Coordinates parseCoordinates(const std::string& s) {
  if (s == "world") return scene::Coordinates::World;
  if (s == "eye") return scene::Coordinates::CameraRelative;
  if (s == "lookat") return scene::Coordinates::LookAtRelative;
  throw InputError("--coordinates: expected world, eye or lookat, got '" + shortText(s) + "'");
}

scene::GlslPow parseGlslPow(const std::string& s) {
  if (s == "builtin") return scene::GlslPow::Builtin;
  if (s == "accurate") return scene::GlslPow::Accurate;
  throw InputError("--glsl-pow: expected builtin or accurate, got '" + shortText(s) + "'");
}

std::pair<int, int> parseSize(const std::string& s) {
  const auto x = s.find('x');
  int w = 0, h = 0;
  const auto parse = [](const std::string& part, int& v) {
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    return r.ec == std::errc() && r.ptr == part.data() + part.size();
  };
  constexpr int kMax = scene::limits::kMaxImageSide;
  if (x == std::string::npos || !parse(s.substr(0, x), w) || !parse(s.substr(x + 1), h) || w < 1 ||
      h < 1 || w > kMax || h > kMax)
    throw InputError("--size: expected WxH with 1 <= W, H <= " + std::to_string(kMax) + ", got '" +
                     shortText(s) + "'");
  return {w, h};
}

void checkOutputFile(const std::string& path, std::initializer_list<const char*> extensions) {
  const std::string ext = fs::path(path).extension().string();
  std::string expected;
  bool known = false;
  for (const char* e : extensions) {
    known = known || ext == e;
    expected += (expected.empty() ? "" : " or ") + std::string(e);
  }
  if (!known) throw InputError(path + ": expected an output file ending in " + expected);
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(path + ": output directory " + parent.string() + " is not a directory" +
                     (ec ? " (" + ec.message() + ")" : std::string()));
  if (access(parent.c_str(), W_OK) != 0)
    throw InputError(path + ": output directory " + parent.string() + " is not writable (" +
                     std::strerror(errno) + ")");
}

void checkNotAnInput(const std::string& output, const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    const bool same = fs::exists(output, ec) && fs::exists(input, ec)
                          ? fs::equivalent(output, input, ec)
                          : fs::weakly_canonical(output, ec) == fs::weakly_canonical(input, ec);
    if (same)
      throw InputError(output + ": is also an input of this run (" + input +
                       "); expected a different output file");
  }
}

std::string shortText(const std::string& text) {
  if (text.size() <= 40) return text;
  return text.substr(0, 24) + "...(" + std::to_string(text.size()) + " characters)";
}

}  // namespace phongdiff::app
