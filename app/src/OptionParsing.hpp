#pragma once
// Turning command-line words into options; every fault is an InputError naming the option.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::app {

// A user's text quoted in a message: at most 40 characters ("1234...(300 characters)").
std::string shortText(const std::string& text);

// "a, b or c", for messages.
std::string wordList(const std::vector<std::string>& words);

// Turns an option's word into its enum value (CLI11's CheckedTransformer over `words`), so the
// option can hold the enum itself. Anything else, the enum's number included, is refused
// with "expected gouraud, phong or flat, got 'toon'" (CLI11 prefixes the option: exit 2).
template <typename Enum>
CLI::Validator enumTransformer(const scene::EnumWords<Enum>& words) {
  const std::vector<std::string> names = scene::wordsOf(words);
  const CLI::CheckedTransformer toValue(words);
  return CLI::Validator(
      [names, toValue](std::string& text) {
        const std::string given = text;
        const bool known = std::find(names.begin(), names.end(), text) != names.end();
        if (known && toValue(text).empty()) return std::string();
        return "expected " + wordList(names) + ", got '" + shortText(given) + "'";
      },
      "");  // the option's own description lists the words
}

// A number option that is not a tolerance field (those are report::toleranceValueProblem's):
// a finite number in [lo, hi], `range` saying which ("expected a finite number >= 0").
CLI::Validator finiteNumber(double lo, double hi, const std::string& range);

scene::Terms parseTerms(const std::string& s);        // "ambient,diffuse,specular", any subset
std::pair<int, int> parseSize(const std::string& s);  // "WxH"

}  // namespace phongdiff::app
