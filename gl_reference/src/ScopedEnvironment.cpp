#include "ScopedEnvironment.hpp"

#include <cstdlib>

namespace phongdiff::gl_reference {

ScopedEnvironment::ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
  if (const char* old = std::getenv(name)) {
    had_ = true;
    before_ = old;
  }
  setenv(name, value.c_str(), 1);
}

ScopedEnvironment::~ScopedEnvironment() {
  if (had_)
    setenv(name_, before_.c_str(), 1);
  else
    unsetenv(name_);
}

}  // namespace phongdiff::gl_reference
