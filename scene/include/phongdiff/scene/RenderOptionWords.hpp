#pragma once
// The words that name the values of the render options (RenderOptions.hpp): one table per
// enum, shared by the command line, explain's text and any other front end, so that a
// value has one name everywhere.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::scene {

// An enum's words, in the order messages and --help list them.
template <typename Enum>
using EnumWords = std::vector<std::pair<std::string, Enum>>;

extern const EnumWords<Shading> kShadingWords;              // gouraud, phong, flat
extern const EnumWords<Interpolation> kInterpolationWords;  // perspective, affine
extern const EnumWords<Visibility> kVisibilityWords;        // zbuffer, painter
extern const EnumWords<Planes> kPlanesWords;                // llvmpipe, precise
extern const EnumWords<Coordinates> kCoordinatesWords;      // world, eye, lookat
extern const EnumWords<GlslPow> kGlslPowWords;              // builtin, accurate

// The word of `value` in `words` ("?" for a value the table lacks: a bug of the table).
template <typename Enum>
const std::string& wordOf(const EnumWords<Enum>& words, Enum value) {
  static const std::string kUnknown = "?";
  for (const auto& [word, v] : words)
    if (v == value) return word;
  return kUnknown;
}

// The value `word` names in `words`, or nullopt.
template <typename Enum>
std::optional<Enum> valueOf(const EnumWords<Enum>& words, std::string_view word) {
  for (const auto& [w, v] : words)
    if (w == word) return v;
  return std::nullopt;
}

// Just the words, in order.
template <typename Enum>
std::vector<std::string> wordsOf(const EnumWords<Enum>& words) {
  std::vector<std::string> out;
  for (const auto& entry : words) out.push_back(entry.first);
  return out;
}

// "gouraud", "phong" or "flat".
const char* shadingName(Shading shading);

// "ambient,diffuse,specular", the terms that are on, in that order.
std::string termsWord(const Terms& terms);

// The terms a comma-separated list names (ambient, diffuse, specular; "all" for every
// one), or nothing when a word (the empty one too) is none of these; `*badWord` is then
// that word. One rule for the command line, suites and Python.
std::optional<Terms> termsNamed(std::string_view list, std::string* badWord = nullptr);

}  // namespace phongdiff::scene
