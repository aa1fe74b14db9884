#pragma once
// Write a whole file or nothing: temp file in the same directory, then rename.
#include <functional>
#include <string>
#include <vector>

namespace phongdiff::compare {

// Calls fill(temp) with a freshly created, empty temp file in path's directory whose
// name ends in path's extension (so that encoders choosing by name work), then
// renames it over `path`. fill throws to abort. On any failure the temp file is
// removed and an existing `path` is left as it was. Throws scene::InputError
// ("path: cannot write: reason") when the temp file cannot be made or renamed.
void writeAtomic(const std::string& path, const std::function<void(const std::string&)>& fill);

// writeAtomic with the given bytes as content.
void writeFileAtomic(const std::string& path, const std::vector<unsigned char>& bytes);

}  // namespace phongdiff::compare
