#include "PlyHeader.hpp"

#include <optional>
#include <vector>

#include "TextLines.hpp"
#include "phongdiff/scene/InputError.hpp"

namespace phongdiff::scene::detail {

namespace {

// Assimp 5.2 loops forever on a header that never ends; ours stops at this many bytes.
constexpr std::size_t kMaxHeaderBytes = 1 << 16;

std::optional<std::uint64_t> scalarBytes(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return std::nullopt;
}

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t minBytes = 0;  // binary: the smallest instance (lists empty)
  bool hasProperties = false;
  int line = 0;
};

std::string place(int line) {
  return "line " + std::to_string(line);
}

}  // namespace

PlyCounts checkPlyHeader(std::string_view bytes, const std::string& path) {
  if (bytes.substr(0, 3) != "ply" || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r'))
    throw InputError(path, "line 1", "expected the PLY magic 'ply'");
  const std::size_t end = bytes.substr(0, kMaxHeaderBytes).find("\nend_header");
  if (end == std::string_view::npos)
    throw InputError(path, "", "expected a PLY header closed by 'end_header'");
  std::size_t bodyStart = bytes.find('\n', end + 1);
  bodyStart = bodyStart == std::string_view::npos ? bytes.size() : bodyStart + 1;
  const std::uint64_t bodyBytes = bytes.size() - bodyStart;

  TextLines lines(bytes.substr(0, end + 1));
  std::string_view line;
  lines.next(line);  // "ply"
  bool binary = false;
  bool haveFormat = false;
  std::vector<Element> elements;
  while (lines.next(line)) {
    const std::string_view keyword = nextToken(line);
    if (keyword == "format") {
      const std::string_view format = nextToken(line);
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        throw InputError(path, lines.place(),
                         "expected format ascii, binary_little_endian or binary_big_endian");
      binary = format != "ascii";
      haveFormat = true;
    } else if (keyword == "element") {
      Element e;
      e.name = std::string(nextToken(line));
      const auto count = parseInt(nextToken(line));
      if (e.name.empty() || !count || *count < 0 || *count > 0xffffffffLL)
        throw InputError(path, lines.place(),
                         "expected 'element NAME COUNT' with 0 <= COUNT < 2^32");
      e.count = static_cast<std::uint64_t>(*count);
      e.line = lines.number();
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty())
        throw InputError(path, lines.place(), "expected 'element' before 'property'");
      std::string_view type = nextToken(line);
      if (type == "list") {
        // The count comes first; the items may be none.
        type = nextToken(line);
        const auto item = scalarBytes(nextToken(line));
        if (!scalarBytes(type) || !item)
          throw InputError(path, lines.place(), "expected 'property list COUNTTYPE ITEMTYPE NAME'");
      }
      const auto size = scalarBytes(type);
      if (!size)
        throw InputError(path, lines.place(),
                         "expected a property type (char, uchar, short, ushort, int, uint, "
                         "float, double), got " +
                             quoted(type));
      elements.back().minBytes += *size;
      elements.back().hasProperties = true;
    }
    // comment, obj_info: nothing to check.
  }
  if (!haveFormat) throw InputError(path, "line 2", "expected a 'format' line in the PLY header");

  PlyCounts counts;
  std::uint64_t need = 0;
  for (const Element& e : elements) {
    if (e.count > 0 && !e.hasProperties)
      throw InputError(path, place(e.line),
                       "element '" + e.name + "' has no properties; expected at least one");
    const std::uint64_t each = binary ? e.minBytes : 2;
    need += e.count * each;                   // < 2^32 * 2^16 * 8 per element: no overflow
    if (need > bodyBytes + (binary ? 0 : 1))  // ASCII: the last line may lack its newline
      throw InputError(path, place(e.line),
                       "element '" + e.name + "' declares " + std::to_string(e.count) +
                           " instances of at least " + std::to_string(each) +
                           " bytes each; expected counts that fit the file's " +
                           std::to_string(bodyBytes) + " bytes after the header");
    if (e.name == "vertex") counts.vertices += e.count;
    if (e.name == "face") counts.faces += e.count;
  }
  return counts;
}

}  // namespace phongdiff::scene::detail
