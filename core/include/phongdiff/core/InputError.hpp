#pragma once
// Bad input: a scene, mesh or option the user must fix. The message is one line,
// "FILE: PLACE: what was expected" (PLACE is a JSON path such as
// /lights/1/intensity or a mesh line such as line 12), and the app maps it to exit code 2.
#include <stdexcept>
#include <string>

namespace phongdiff::core {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& place, const std::string& what)
      : std::runtime_error(file + (place.empty() ? "" : ": " + place) + ": " + what) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace phongdiff::core
