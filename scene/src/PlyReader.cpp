// Our own PLY reader: assimp 5.2's corrupted the heap on some fuzzed files. The header
// (PlyHeader.cpp) was checked against the file's size; here the body is walked, every
// read bounds-checked, and the mesh built with the file's own vertex numbering.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/common.hpp>
#include <optional>
#include <vector>

#include "PlyHeader.hpp"
#include "TextLines.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/PolygonTriangulator.hpp"

namespace phongdiff::scene::detail {

namespace {

// Where the mesh's properties are in element 'vertex' and 'face' (-1: absent).
struct Roles {
  int xyz[3] = {-1, -1, -1};
  int rgb[3] = {-1, -1, -1};
  int indices = -1;
};

int find(const PlyElement& e, std::string_view name) {
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].name == name) return static_cast<int>(i);
  return -1;
}

// A colour component in [0, 1]: integers divided by their type's maximum, floats clamped
// as assimp did; nothing when an integer falls outside.
std::optional<double> colour(double v, const PlyScalar& type) {
  if (type.isFloat) return glm::clamp(v, 0.0, 1.0);
  const double max =
      std::ldexp(1.0, static_cast<int>(8 * type.bytes - (type.isSigned ? 1 : 0))) - 1;
  const double c = v / max;
  if (!(c >= 0.0 && c <= 1.0)) return std::nullopt;
  return c;
}

// The values of one element instance, one per property (a list's items in `lists`).
struct Instance {
  std::vector<double> values;
  std::vector<std::vector<double>> lists;
};

class BinaryBody {
 public:
  BinaryBody(std::string_view bytes, std::size_t pos, bool bigEndian, const std::string& path)
      : bytes_(bytes), pos_(pos), bigEndian_(bigEndian), path_(path) {}

  void read(const PlyElement& e, std::uint64_t i, Instance& out) {
    for (std::size_t p = 0; p < e.properties.size(); ++p) {
      const PlyProperty& prop = e.properties[p];
      if (!prop.list) {
        out.values[p] = scalar(prop.item, e, i);
        continue;
      }
      const double count = scalar(prop.count, e, i);
      out.lists[p].clear();
      // Counts were walked by the header check: non-negative integers the file holds.
      for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(count); ++k)
        out.lists[p].push_back(scalar(prop.item, e, i));
    }
  }

 private:
  double scalar(const PlyScalar& type, const PlyElement& e, std::uint64_t i) {
    if (type.bytes > bytes_.size() - std::min(pos_, bytes_.size()))
      throw core::InputError(path_, "byte " + std::to_string(pos_),
                             "element '" + e.name + "' " + std::to_string(i) + ": expected " +
                                 std::to_string(type.bytes) + " more bytes, file ends");
    unsigned char b[8] = {};
    for (std::uint64_t k = 0; k < type.bytes; ++k)
      b[k] = static_cast<unsigned char>(bytes_[pos_ + (bigEndian_ ? type.bytes - 1 - k : k)]);
    pos_ += static_cast<std::size_t>(type.bytes);
    // Assembled little-endian first, then reinterpreted by type.
    std::uint64_t u = 0;
    for (std::uint64_t k = type.bytes; k-- > 0;) u = u << 8 | b[k];
    if (type.isFloat) {
      if (type.bytes == 4) {
        float f = 0;
        const auto u32 = static_cast<std::uint32_t>(u);
        std::memcpy(&f, &u32, sizeof f);
        return f;
      }
      double d = 0;
      std::memcpy(&d, &u, sizeof d);
      return d;
    }
    if (type.isSigned && (u >> (8 * type.bytes - 1)) != 0)
      return static_cast<double>(static_cast<std::int64_t>(u) -
                                 static_cast<std::int64_t>(std::uint64_t(1) << (8 * type.bytes)));
    return static_cast<double>(u);
  }

  std::string_view bytes_;
  std::size_t pos_;
  bool bigEndian_;
  const std::string& path_;
};

class AsciiBody {
 public:
  AsciiBody(std::string_view bytes, std::size_t pos, int firstLine, const std::string& path)
      : lines_(bytes.substr(pos)), firstLine_(firstLine), path_(path) {}

  void read(const PlyElement& e, std::uint64_t i, Instance& out) {
    std::string_view line;
    do {
      if (!lines_.next(line))
        throw core::InputError(path_, "line " + std::to_string(firstLine_ + lines_.number()),
                               "element '" + e.name + "' " + std::to_string(i) +
                                   ": expected a line of values, file ends");
    } while (line.find_first_not_of(" \t\r") == std::string_view::npos);
    for (std::size_t p = 0; p < e.properties.size(); ++p) {
      const PlyProperty& prop = e.properties[p];
      if (!prop.list) {
        out.values[p] = number(nextToken(line), e, i, prop);
        continue;
      }
      // The header check parsed every count and found its items on the line.
      const auto count = parseInt(nextToken(line)).value_or(0);
      out.lists[p].clear();
      for (std::int64_t k = 0; k < count; ++k)
        out.lists[p].push_back(number(nextToken(line), e, i, prop));
    }
  }

  std::string place() const { return "line " + std::to_string(firstLine_ + lines_.number() - 1); }

 private:
  double number(std::string_view token, const PlyElement& e, std::uint64_t i,
                const PlyProperty& prop) const {
    const auto v = parseDouble(token);
    if (!v)
      throw core::InputError(path_, place(),
                             "element '" + e.name + "' " + std::to_string(i) +
                                 ": expected a number for '" + prop.name + "', got " +
                                 quoted(token));
    return *v;
  }

  TextLines lines_;
  int firstLine_;
  const std::string& path_;
};

void addVertex(Mesh& mesh, const Roles& r, const PlyElement& e, const Instance& in, std::uint64_t i,
               const std::string& path) {
  const glm::dvec3 p(in.values[r.xyz[0]], in.values[r.xyz[1]], in.values[r.xyz[2]]);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw core::InputError(path, "vertex " + std::to_string(i), "expected a finite position");
  mesh.positions.push_back(p);
  if (r.rgb[0] < 0) return;
  glm::dvec3 c;
  for (int k = 0; k < 3; ++k) {
    const auto v = colour(in.values[r.rgb[k]], e.properties[r.rgb[k]].item);
    if (!v)
      throw core::InputError(path, "vertex " + std::to_string(i),
                             "expected colour '" + e.properties[r.rgb[k]].name +
                                 "' from 0 to its type's maximum, got " +
                                 std::to_string(in.values[r.rgb[k]]));
    c[k] = *v;
  }
  mesh.colors.push_back(c);
}

// An index as written: an integer as one (a cast of a double beyond int64 is undefined).
std::string indexText(double item) {
  if (std::abs(item) < 0x1p62 && item == std::floor(item))
    return std::to_string(static_cast<std::int64_t>(item));
  return std::to_string(item);
}

// The vertex positions are all read by now: 'vertex' is the first element.
void addFace(Mesh& mesh, const std::vector<double>& items, std::uint64_t f, std::uint64_t vertices,
             const std::string& path, PolygonTriangulator& triangulator, ImportSummary& summary) {
  // Points and lines are of no use to a triangle renderer: counted, not drawn.
  if (items.size() < 3) {
    if (items.size() == 2) ++summary.lines;
    if (items.size() == 1) ++summary.points;
    if (items.empty()) ++summary.degenerate;
    return;
  }
  std::vector<unsigned> idx(items.size());
  for (std::size_t k = 0; k < items.size(); ++k) {
    // Negative indices read as 32-bit unsigned, as assimp reported them. A float list
    // item is held to an integer in int64's range before the cast (beyond, undefined).
    const double item = items[k];
    const bool integral = item == std::floor(item) && std::abs(item) < 0x1p62;
    const auto v = integral ? static_cast<std::int64_t>(item) : std::int64_t(-1);
    const std::uint64_t u = v < 0 ? static_cast<std::uint32_t>(v) : static_cast<std::uint64_t>(v);
    if (!integral || u >= vertices)
      throw core::InputError(path, "face " + std::to_string(f),
                             "vertex index " + (integral ? std::to_string(u) : indexText(item)) +
                                 " out of range (expected below the vertex count " +
                                 std::to_string(vertices) + ")");
    idx[k] = static_cast<unsigned>(u);
  }
  triangulator.triangulate(mesh.positions, idx, mesh.triangles, summary);
}

// Stanford's 'tristrips': each strip s0 s1 s2 ... gives the triangles (s0 s1 s2),
// (s2 s1 s3), (s2 s3 s4), ...: triangle t is (s[t], s[t+1], s[t+2]) when t is even and
// (s[t+1], s[t], s[t+2]) when odd, so that every one keeps the strip's orientation. An
// index -1 ends a strip and starts the next. Each triangle goes to the triangulator,
// which drops and counts those of zero area or a repeated corner (strips repeat corners
// to turn or to join).
void addStrips(Mesh& mesh, const std::vector<double>& items, std::uint64_t instance,
               std::uint64_t vertices, const std::string& path, PolygonTriangulator& triangulator,
               ImportSummary& summary) {
  std::uint64_t run = 0;  // indices since the strip began
  unsigned corner[3] = {};
  for (const double item : items) {
    if (item == -1.0) {
      run = 0;
      continue;
    }
    if (!(item >= 0.0 && item < static_cast<double>(vertices) && item == std::floor(item)))
      throw core::InputError(path, "tristrips " + std::to_string(instance),
                             "vertex index " + indexText(item) +
                                 " out of range (expected below the vertex count " +
                                 std::to_string(vertices) + ", or -1 to restart the strip)");
    corner[0] = corner[1];
    corner[1] = corner[2];
    corner[2] = static_cast<unsigned>(item);
    if (++run < 3) continue;
    const bool odd = run % 2 == 0;  // triangle t = run - 3
    const unsigned triangle[3] = {corner[odd ? 1 : 0], corner[odd ? 0 : 1], corner[2]};
    triangulator.triangulate(mesh.positions, triangle, mesh.triangles, summary);
  }
}

// The list of vertex indices of a 'face' or 'tristrips' element (-1: none).
int indexList(const PlyElement& e) {
  int indices = find(e, "vertex_indices");
  if (indices < 0) indices = find(e, "vertex_index");
  if (indices >= 0 && !e.properties[indices].list) indices = -1;
  return indices;
}

}  // namespace

Mesh readPlyBody(const PlyLayout& layout, std::string_view bytes, const std::string& path,
                 ImportSummary& summary) {
  const PlyElement& vertex = layout.elements.front();  // checked: 'vertex' comes first
  Roles r;
  for (int k = 0; k < 3; ++k) {
    r.xyz[k] = find(vertex, std::string(1, "xyz"[k]));
    if (r.xyz[k] < 0 || vertex.properties[r.xyz[k]].list)
      throw core::InputError(path, "line " + std::to_string(vertex.line),
                             "expected vertex properties x, y and z");
  }
  const char* const rgb[3] = {"red", "green", "blue"};
  for (int k = 0; k < 3; ++k) r.rgb[k] = find(vertex, rgb[k]);
  bool colored = true;
  for (int k = 0; k < 3; ++k)
    colored = colored && r.rgb[k] >= 0 && !vertex.properties[r.rgb[k]].list;
  if (!colored) r.rgb[0] = r.rgb[1] = r.rgb[2] = -1;

  const bool binary = layout.format != PlyFormat::Ascii;
  BinaryBody bin(bytes, layout.bodyStart, layout.format == PlyFormat::BinaryBigEndian, path);
  AsciiBody text(bytes, layout.bodyStart, layout.bodyLine, path);
  Mesh mesh;
  std::uint64_t faces = 0;
  PolygonTriangulator triangulator;
  for (std::size_t ei = 0; ei < layout.elements.size(); ++ei) {
    const PlyElement& e = layout.elements[ei];
    const bool strips = e.name == "tristrips";
    const int indices = e.name == "face" || strips ? indexList(e) : -1;
    Instance in;
    in.values.resize(e.properties.size());
    in.lists.resize(e.properties.size());
    for (std::uint64_t i = 0; i < e.count; ++i) {
      if (binary)
        bin.read(e, i, in);
      else
        text.read(e, i, in);
      if (ei == 0) addVertex(mesh, r, e, in, i, path);
      if (indices >= 0 && strips)
        addStrips(mesh, in.lists[indices], i, vertex.count, path, triangulator, summary);
      else if (indices >= 0)
        addFace(mesh, in.lists[indices], faces++, vertex.count, path, triangulator, summary);
    }
    if (e.name == "edge") summary.lines += e.count;
  }
  if (!colored) mergeIdenticalPositions(mesh);
  return mesh;
}

}  // namespace phongdiff::scene::detail

namespace phongdiff::scene {

Mesh parsePly(std::string_view bytes, const std::string& file) {
  ImportSummary summary;
  return parsePly(bytes, file, summary);
}

Mesh parsePly(std::string_view bytes, const std::string& file, ImportSummary& summary) {
  return detail::readPlyBody(detail::checkPlyHeader(bytes, file), bytes, file, summary);
}

}  // namespace phongdiff::scene
