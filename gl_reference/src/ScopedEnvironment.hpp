#pragma once
#include <string>

namespace phongdiff::gl_reference {

// Sets an environment variable for the life of this object (a screen's creation), then
// gives it its earlier value back, or unsets it.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value);
  ~ScopedEnvironment();
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  bool had_ = false;
  std::string before_;
};

}  // namespace phongdiff::gl_reference
