#include "JsonNode.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"

namespace phongdiff::scene::detail {

namespace {

std::string describe(const nlohmann::json& j) {
  if (j.is_null()) return "null (NaN and Inf are written as null)";
  if (j.is_string()) return "the string " + j.dump();
  if (j.is_number_float() && !std::isfinite(j.get<double>())) return "a non-finite number";
  std::string text = j.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(j.type_name()) + " " + text;
}

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

void JsonNode::fail(const std::string& what) const {
  throw core::InputError(file(), place(), what);
}

void JsonNode::expectObject(std::initializer_list<const char*> allowed) const {
  if (!value_->is_object()) fail("expected an object, got " + describe(*value_));
  for (const auto& [key, v] : value_->items()) {
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known = known || key == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!known)
      throw core::InputError(file(), path_ + "/" + key,
                             "unknown key (expected one of: " + list + ")");
  }
}

bool JsonNode::has(const char* key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::at(const char* key) const {
  if (!has(key)) fail(std::string("missing key \"") + key + "\"");
  return JsonNode((*value_)[key], path_ + "/" + key, *file_);
}

std::optional<JsonNode> JsonNode::find(const char* key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

std::size_t JsonNode::arraySize() const {
  if (!value_->is_array()) fail("expected an array, got " + describe(*value_));
  return value_->size();
}

JsonNode JsonNode::operator[](std::size_t i) const {
  return JsonNode((*value_)[i], path_ + "/" + std::to_string(i), *file_);
}

double JsonNode::number() const {
  if (!value_->is_number()) fail("expected a number, got " + describe(*value_));
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("expected a finite number");
  return x;
}

double JsonNode::numberAtLeast(double lo, bool inclusive) const {
  const double x = number();
  if (inclusive ? x < lo : x <= lo)
    fail("expected a number " + std::string(inclusive ? ">= " : "> ") + fmt(lo) + ", got " +
         fmt(x));
  return x;
}

double JsonNode::numberInRange(double lo, double hi, const char* why) const {
  const double x = numberAtLeast(lo, true);
  if (x > hi) fail("expected a number <= " + fmt(hi) + " (" + why + "), got " + fmt(x));
  return x;
}

long long JsonNode::integer(long long lo, long long hi) const {
  if (!value_->is_number_integer())
    fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
         describe(*value_));
  const bool isUnsigned = value_->is_number_unsigned();
  const long long x =
      isUnsigned && value_->get<unsigned long long>() > static_cast<unsigned long long>(hi)
          ? hi + 1
          : value_->get<long long>();
  if (x < lo || x > hi)
    fail("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
         value_->dump());
  return x;
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail("expected a string, got " + describe(*value_));
  return value_->get<std::string>();
}

glm::dvec3 JsonNode::vec3() const {
  if (!value_->is_array() || value_->size() != 3)
    fail("expected an array of 3 numbers, got " + describe(*value_));
  return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
}

glm::dvec3 JsonNode::coordinates() const {
  const glm::dvec3 p = vec3();
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k]) > limits::kMaxCoordinate)
      (*this)[static_cast<std::size_t>(k)].fail(
          "expected a coordinate within +-" + fmt(limits::kMaxCoordinate) +
          " (float renderers square distances), got " + fmt(p[k]));
  return p;
}

glm::dvec2 JsonNode::vec2() const {
  if (!value_->is_array() || value_->size() != 2)
    fail("expected an array of 2 numbers, got " + describe(*value_));
  return {(*this)[0].number(), (*this)[1].number()};
}

glm::dvec3 JsonNode::rgb01() const {
  if (!value_->is_array() || value_->size() != 3)
    fail("expected an RGB array [r, g, b] in [0, 1], got " + describe(*value_));
  glm::dvec3 c;
  for (int k = 0; k < 3; ++k) {
    const JsonNode e = (*this)[static_cast<std::size_t>(k)];
    c[k] = e.number();
    if (c[k] < 0.0 || c[k] > 1.0) e.fail("expected a value in [0, 1], got " + fmt(c[k]));
  }
  return c;
}

glm::dvec3 JsonNode::scalarOrTriple(double lo) const {
  return scalarOrTriple(lo, std::numeric_limits<double>::max(), "");
}

glm::dvec3 JsonNode::scalarOrTriple(double lo, double hi, const char* why) const {
  if (value_->is_number()) return glm::dvec3(numberInRange(lo, hi, why));
  if (!value_->is_array() || value_->size() != 3)
    fail("expected a number or an array of 3 numbers, got " + describe(*value_));
  return {(*this)[0].numberInRange(lo, hi, why), (*this)[1].numberInRange(lo, hi, why),
          (*this)[2].numberInRange(lo, hi, why)};
}

}  // namespace phongdiff::scene::detail
