#include "OptionParsing.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <system_error>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"

namespace phongdiff::app {

using core::InputError;

std::string wordList(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

// NaN or an infinity would switch what the number limits off without a word (every
// comparison with NaN is false).
CLI::Validator finiteNumber(double lo, double hi, const std::string& range) {
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x) || x < lo ||
            x > hi)
          return "expected a finite number " + range + ", got '" + shortText(text) + "'";
        return {};
      },
      "NUMBER");
}

scene::Terms parseTerms(const std::string& s) {
  std::string bad;
  if (const auto t = scene::termsNamed(s, &bad)) return *t;
  throw InputError("--terms: expected a list of ambient, diffuse, specular, got '" +
                   shortText(bad) + "'");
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

std::string shortText(const std::string& text) {
  if (text.size() <= 40) return text;
  return text.substr(0, 24) + "...(" + std::to_string(text.size()) + " characters)";
}

}  // namespace phongdiff::app
