#pragma once
// Private to the loader: a position in a scene document (the value, its JSON path
// and the file) with the validated reads that turn every fault into an InputError
// "FILE: /json/path: what was expected".
#include <initializer_list>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace phongdiff::scene::detail {

class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string path, const std::string& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  const nlohmann::json& value() const { return *value_; }
  const std::string& file() const { return *file_; }
  std::string place() const { return path_.empty() ? "/" : path_; }
  [[noreturn]] void fail(const std::string& what) const;

  // An object whose keys are all in `allowed` (unknown keys are typos, so errors).
  void expectObject(std::initializer_list<const char*> allowed) const;
  bool has(const char* key) const;
  JsonNode at(const char* key) const;  // required key
  std::optional<JsonNode> find(const char* key) const;

  std::size_t arraySize() const;  // expects an array
  JsonNode operator[](std::size_t i) const;

  double number() const;  // finite
  double numberAtLeast(double lo, bool inclusive) const;
  // In [lo, hi]; above hi the message gives `why` (the reason for the limit).
  double numberInRange(double lo, double hi, const char* why) const;
  long long integer(long long lo, long long hi) const;
  std::string string() const;
  glm::dvec3 vec3() const;  // [x, y, z]
  // [x, y, z], each within +-limits::kMaxCoordinate.
  glm::dvec3 coordinates() const;
  glm::dvec2 vec2() const;
  glm::dvec3 rgb01() const;                    // [r, g, b], each in [0, 1]
  glm::dvec3 scalarOrTriple(double lo) const;  // s or [a, b, c], each >= lo
  // The same, each also <= hi (`why` the reason for hi).
  glm::dvec3 scalarOrTriple(double lo, double hi, const char* why) const;

 private:
  const nlohmann::json* value_;
  std::string path_;
  const std::string* file_;
};

}  // namespace phongdiff::scene::detail
