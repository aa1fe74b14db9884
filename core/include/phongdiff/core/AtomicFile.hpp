#pragma once
// Writing a whole file or nothing: the bytes go to a temporary file in the same
// directory which is then renamed over the target, so a reader never sees a
// half-written file, and a failure or a SIGINT/SIGTERM (with CleanupOnSignal
// installed) leaves neither the temporary file nor a partial target.
#include <functional>
#include <string>
#include <vector>

namespace phongdiff::core {

// Calls fill(temp) with a freshly created, empty temp file in path's directory whose
// name ends in path's extension (so that encoders choosing by name work), then
// renames it over `path`. fill throws to abort. On any failure the temp file is
// removed and an existing `path` is left as it was. Throws core::InputError
// ("path: cannot write: reason") when the temp file cannot be made or renamed.
void writeAtomic(const std::string& path, const std::function<void(const std::string&)>& fill);

// writeAtomic with the given bytes as content.
void writeFileAtomic(const std::string& path, const std::vector<unsigned char>& bytes);

// Throws core::InputError("path: cannot write: <strerror>") when it cannot.
void writeTextFileAtomic(const std::string& path, const std::string& text);

}  // namespace phongdiff::core
