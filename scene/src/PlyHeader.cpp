#include "PlyHeader.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "TextLines.hpp"
#include "phongdiff/core/InputError.hpp"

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

std::optional<PlyScalar> scalarType(std::string_view type) {
  const auto bytes = scalarBytes(type);
  if (!bytes) return std::nullopt;
  PlyScalar s;
  s.bytes = *bytes;
  s.isSigned = type == "char" || type == "short" || type == "int" || type == "int8" ||
               type == "int16" || type == "int32";
  s.isFloat = type.find("float") == 0 || type == "double";
  return s;
}

using Property = PlyProperty;
using Element = PlyElement;

// Assimp 5.2 misreads a name that starts with a digit ("268435456face") as a count (a
// runaway allocation, found by MeshMutation), so names are held to identifiers.
bool isName(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string place(int line) {
  return "line " + std::to_string(line);
}

std::string listFault(const Element& e, std::uint64_t instance, std::uint64_t count,
                      const std::string& rest) {
  return "element '" + e.name + "' " + std::to_string(instance) + " has a list of " +
         std::to_string(count) + " items; " + rest;
}

// Assimp reserved a list's items from its count, as a reader might: walk the body so
// that every count is one the file holds. Elements without lists were checked by size.
// Both add to `stripTriangles` the most triangles the lists of 'tristrips' can give (a
// strip of n indices at most n - 2), which the memory budget counts as faces.
void checkBinaryLists(const std::vector<Element>& elements, std::string_view bytes, std::size_t pos,
                      bool bigEndian, const std::string& path, std::uint64_t& stripTriangles) {
  for (const Element& e : elements) {
    const bool anyList = std::any_of(e.properties.begin(), e.properties.end(),
                                     [](const Property& p) { return p.list; });
    if (!anyList) {
      pos += static_cast<std::size_t>(e.count * e.minBytes);
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const Property& p : e.properties) {
        if (!p.list) {
          pos += static_cast<std::size_t>(p.item.bytes);
          continue;
        }
        if (p.count.isFloat)
          throw core::InputError(path, "byte " + std::to_string(pos),
                                 "expected an integer list count type in element '" + e.name + "'");
        if (p.count.bytes > bytes.size() - std::min(pos, bytes.size()))
          throw core::InputError(path, "byte " + std::to_string(pos),
                                 "element '" + e.name + "' " + std::to_string(i) +
                                     ": expected a list count, file ends");
        std::uint64_t count = 0;
        for (std::uint64_t k = 0; k < p.count.bytes; ++k) {
          const auto b =
              static_cast<unsigned char>(bytes[pos + (bigEndian ? k : p.count.bytes - 1 - k)]);
          count = count << 8 | b;
        }
        if (p.count.isSigned && (count >> (8 * p.count.bytes - 1)) != 0)
          throw core::InputError(path, "byte " + std::to_string(pos),
                                 "element '" + e.name + "' " + std::to_string(i) +
                                     " has a negative list count; expected 0 or more");
        pos += static_cast<std::size_t>(p.count.bytes);
        const std::uint64_t left = bytes.size() - std::min(pos, bytes.size());
        if (count * p.item.bytes > left)
          throw core::InputError(path, "byte " + std::to_string(pos - p.count.bytes),
                                 listFault(e, i, count,
                                           "expected at most the " + std::to_string(left) +
                                               " bytes left in the file"));
        pos += static_cast<std::size_t>(count * p.item.bytes);
        if (e.name == "tristrips" && count > 2) stripTriangles += count - 2;
      }
  }
}

// ASCII: one instance per line; a list's count must not exceed the values on its line.
void checkAsciiLists(const std::vector<Element>& elements, std::string_view bytes, std::size_t pos,
                     int firstLine, const std::string& path, std::uint64_t& stripTriangles) {
  TextLines lines(bytes.substr(pos));
  std::string_view line;
  for (const Element& e : elements)
    for (std::uint64_t i = 0; i < e.count; ++i) {
      do {
        if (!lines.next(line)) return;  // short files are the reader's to report
      } while (std::string_view(line).find_first_not_of(" \t\r") == std::string_view::npos);
      const std::string place = "line " + std::to_string(firstLine + lines.number() - 1);
      for (const Property& p : e.properties) {
        const std::string_view token = nextToken(line);
        if (token.empty())
          throw core::InputError(path, place,
                                 "expected " + std::to_string(e.properties.size()) +
                                     " values for element '" + e.name + "' " + std::to_string(i));
        if (!p.list) continue;
        const auto count = parseInt(token);
        const std::uint64_t maxCount =
            p.count.bytes >= 4 ? 0x7fffffffu : (std::uint64_t(1) << (8 * p.count.bytes)) - 1;
        if (!count || *count < 0)
          throw core::InputError(path, place,
                                 "element '" + e.name + "' " + std::to_string(i) +
                                     ": expected a list count, got " + quoted(token));
        const auto n = static_cast<std::uint64_t>(*count);
        if (n > maxCount)
          throw core::InputError(
              path, place,
              listFault(e, i, n,
                        "expected at most " + std::to_string(maxCount) + " for its count type"));
        for (std::uint64_t k = 0; k < n; ++k)
          if (nextToken(line).empty())
            throw core::InputError(
                path, place,
                listFault(e, i, n, "expected its items on the line, found " + std::to_string(k)));
        if (e.name == "tristrips" && n > 2) stripTriangles += n - 2;
      }
    }
}

}  // namespace

PlyLayout checkPlyHeader(std::string_view bytes, const std::string& path) {
  if (bytes.substr(0, 3) != "ply" || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r'))
    throw core::InputError(path, "line 1", "expected the PLY magic 'ply'");
  const std::size_t end = bytes.substr(0, kMaxHeaderBytes).find("\nend_header");
  if (end == std::string_view::npos)
    throw core::InputError(path, "", "expected a PLY header closed by 'end_header'");
  // Assimp 5.2 also loops forever when anything but blanks and a line end follows it.
  std::size_t bodyStart = end + std::strlen("\nend_header");
  while (bodyStart < bytes.size() &&
         (bytes[bodyStart] == ' ' || bytes[bodyStart] == '\t' || bytes[bodyStart] == '\r'))
    ++bodyStart;
  if (bodyStart >= bytes.size() || bytes[bodyStart] != '\n')
    throw core::InputError(path, "", "expected a line end after 'end_header'");
  ++bodyStart;
  const std::uint64_t bodyBytes = bytes.size() - bodyStart;

  TextLines lines(bytes.substr(0, end + 1));
  std::string_view line;
  lines.next(line);  // "ply"
  bool binary = false;
  bool bigEndian = false;
  bool haveFormat = false;
  std::vector<Element> elements;
  while (lines.next(line)) {
    const std::string_view keyword = nextToken(line);
    if (keyword == "format") {
      const std::string_view format = nextToken(line);
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        throw core::InputError(path, lines.place(),
                               "expected format ascii, binary_little_endian or binary_big_endian");
      binary = format != "ascii";
      bigEndian = format == "binary_big_endian";
      haveFormat = true;
    } else if (keyword == "element") {
      Element e;
      e.name = std::string(nextToken(line));
      const auto count = parseInt(nextToken(line));
      if (!isName(e.name) || !count || *count < 0 || *count > 0xffffffffLL ||
          !nextToken(line).empty())
        throw core::InputError(path, lines.place(),
                               "expected 'element NAME COUNT' with a NAME of letters, digits and _ "
                               "and 0 <= COUNT < 2^32");
      e.count = static_cast<std::uint64_t>(*count);
      e.line = lines.number();
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty())
        throw core::InputError(path, lines.place(), "expected 'element' before 'property'");
      std::string_view type = nextToken(line);
      Property property;
      if (type == "list") {
        // The count comes first; the items may be none.
        type = nextToken(line);
        const auto item = scalarType(nextToken(line));
        if (!scalarType(type) || !item)
          throw core::InputError(path, lines.place(),
                                 "expected 'property list COUNTTYPE ITEMTYPE NAME'");
        property.list = true;
        property.count = *scalarType(type);
        property.item = *item;
      }
      const auto scalar = scalarType(type);
      if (!scalar)
        throw core::InputError(path, lines.place(),
                               "expected a property type (char, uchar, short, ushort, int, uint, "
                               "float, double), got " +
                                   quoted(type));
      property.name = std::string(nextToken(line));
      if (!isName(property.name) || !nextToken(line).empty())
        throw core::InputError(
            path, lines.place(),
            "expected 'property TYPE NAME' with a NAME of letters, digits and _");
      if (!property.list) property.item = *scalar;
      const std::uint64_t size = scalar->bytes;
      elements.back().properties.push_back(property);
      elements.back().minBytes += size;
    }
    // comment, obj_info: nothing to check.
  }
  if (!haveFormat)
    throw core::InputError(path, "line 2", "expected a 'format' line in the PLY header");

  // Assimp 5.2 takes numbers of an unknown first element for sizes (a runaway
  // allocation, found by MeshMutation); it wants the vertices before the faces anyway.
  if (elements.empty() || elements.front().name != "vertex")
    throw core::InputError(path, elements.empty() ? "" : place(elements.front().line),
                           "expected the first element to be 'vertex'");
  PlyLayout layout;
  PlyCounts& counts = layout.counts;
  std::uint64_t need = 0;
  for (const Element& e : elements) {
    if (e.count > 0 && e.properties.empty())
      throw core::InputError(path, place(e.line),
                             "element '" + e.name + "' has no properties; expected at least one");
    const std::uint64_t each = binary ? e.minBytes : 2;
    need += e.count * each;                   // < 2^32 * 2^16 * 8 per element: no overflow
    if (need > bodyBytes + (binary ? 0 : 1))  // ASCII: the last line may lack its newline
      throw core::InputError(path, place(e.line),
                             "element '" + e.name + "' declares " + std::to_string(e.count) +
                                 " instances of at least " + std::to_string(each) +
                                 " bytes each; expected counts that fit the file's " +
                                 std::to_string(bodyBytes) + " bytes after the header");
    if (e.name == "vertex") counts.vertices += e.count;
    if (e.name == "face") counts.faces += e.count;
  }
  std::uint64_t stripTriangles = 0;
  if (binary)
    checkBinaryLists(elements, bytes, bodyStart, bigEndian, path, stripTriangles);
  else
    checkAsciiLists(elements, bytes, bodyStart, lines.number() + 2, path, stripTriangles);
  counts.faces += stripTriangles;
  layout.format = !binary     ? PlyFormat::Ascii
                  : bigEndian ? PlyFormat::BinaryBigEndian
                              : PlyFormat::BinaryLittleEndian;
  layout.elements = std::move(elements);
  layout.bodyStart = bodyStart;
  layout.bodyLine = lines.number() + 2;
  return layout;
}

}  // namespace phongdiff::scene::detail
