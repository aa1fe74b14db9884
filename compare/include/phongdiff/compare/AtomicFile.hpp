#pragma once
// Writing a whole file or nothing: the bytes go to a temporary file in the same
// directory which is then renamed over the target, so a reader never sees a
// half-written file, and a failure or a SIGINT/SIGTERM (with CleanupOnSignal
// installed) leaves neither the temporary file nor a partial target.
#include <string>

namespace phongdiff::compare {

// Throws scene::InputError("path: cannot write: <strerror>") when it cannot.
void writeTextFileAtomic(const std::string& path, const std::string& text);

}  // namespace phongdiff::compare
