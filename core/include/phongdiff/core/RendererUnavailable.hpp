#pragma once
// A renderer that cannot run on this machine (no GL context, a driver without what the
// reference needs): not the user's input and not a bug. Maps to exit code 3.
#include <stdexcept>
#include <string>

namespace phongdiff::core {

class RendererUnavailable : public std::runtime_error {
 public:
  explicit RendererUnavailable(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace phongdiff::core
