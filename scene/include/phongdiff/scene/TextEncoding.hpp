#pragma once
// Text files as every text reader takes them (OBJ, OFF, ASCII PLY, ASCII STL, scene JSON):
// UTF-8 with or without a byte-order mark, or UTF-16 little or big endian with one
// (docs/scene.md, "Encodings"). Line ends (LF or CRLF) and a missing final newline are the
// readers' own business; they take all of them.
#include <string>
#include <string_view>

namespace phongdiff::scene {

// True when `bytes` starts with a UTF-16 byte-order mark (FF FE or FE FF).
bool hasUtf16ByteOrderMark(std::string_view bytes);

// `bytes` as UTF-8: a UTF-8 byte-order mark is removed, UTF-16 with its byte-order mark is
// converted (line breaks stay where they were, so line numbers do not change); anything
// else is returned as it is. Throws InputError(file, "byte N", ...) for UTF-16 with an odd
// number of bytes or an unpaired surrogate.
std::string decodeText(std::string bytes, const std::string& file);

// readTextFile(path), then decodeText.
std::string readText(const std::string& path);

}  // namespace phongdiff::scene
