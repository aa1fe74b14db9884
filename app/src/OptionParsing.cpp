#include "OptionParsing.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"

namespace phongdiff::app {

namespace fs = std::filesystem;
using core::InputError;

const EnumWords<scene::Shading> kShadingWords = {{"gouraud", scene::Shading::Gouraud},
                                                 {"phong", scene::Shading::Phong},
                                                 {"flat", scene::Shading::Flat}};
const EnumWords<scene::Interpolation> kInterpolationWords = {
    {"perspective", scene::Interpolation::Perspective}, {"affine", scene::Interpolation::Affine}};
const EnumWords<scene::Visibility> kVisibilityWords = {{"zbuffer", scene::Visibility::ZBuffer},
                                                       {"painter", scene::Visibility::Painter}};
const EnumWords<scene::Planes> kPlanesWords = {{"llvmpipe", scene::Planes::Llvmpipe},
                                               {"precise", scene::Planes::Precise}};
const EnumWords<scene::Coordinates> kCoordinatesWords = {
    {"world", scene::Coordinates::World},
    {"eye", scene::Coordinates::CameraRelative},
    {"lookat", scene::Coordinates::LookAtRelative}};
const EnumWords<scene::GlslPow> kGlslPowWords = {{"builtin", scene::GlslPow::Builtin},
                                                 {"accurate", scene::GlslPow::Accurate}};

std::string wordList(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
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
