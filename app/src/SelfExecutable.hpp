#pragma once
// Where the running phongdiff is, for what it starts or finds beside itself.
#include <string>

namespace phongdiff::app {

// The running executable's absolute path (/proc/self/exe); where the system does not
// say, `argv0` made absolute when it holds a '/', else "" (a name found on PATH).
std::string selfExecutable(const std::string& argv0);

}  // namespace phongdiff::app
