#pragma once
// Private to the loader: scene JSON text to a document, refusing what nlohmann would
// take silently or could not take safely. Faults are InputError "FILE: PLACE: ...".
#include <string>

#include <nlohmann/json.hpp>

namespace phongdiff::scene::detail {

// Parses `text` (the contents of `file`). Nesting deeper than limits::kMaxJsonDepth is
// refused on the text before parsing (line and column of the bracket too many), a key
// given twice in one object with its JSON path (nlohmann would keep the last).
nlohmann::json parseSceneText(const std::string& text, const std::string& file);

// The same depth limit on a document built in memory, walked without recursion:
// refused with the JSON path of the first value nested too deep.
void checkJsonDepth(const nlohmann::json& doc, const std::string& file);

}  // namespace phongdiff::scene::detail
